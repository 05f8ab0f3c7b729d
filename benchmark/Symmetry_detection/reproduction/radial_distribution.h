// The radial spatial distribution of a cluster (the paper's Sec. 5.2, after
// Wang and Suter 2009): tau(r) = |f(c, r) & C| / |f(c, r) | C|, where C is the
// cluster's votes and f(c, r) the votes within r of its centre c. A cluster
// well apart from the other votes reaches a plateau tau = 1 from r_min to
// r_max; one that overlaps others peaks lower, and its peak measures how well
// it is separated.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_RADIAL_DISTRIBUTION_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_RADIAL_DISTRIBUTION_H

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace reproduction {

struct Radial_distribution
{
  std::vector<std::pair<double, double> > curve; // (r, tau(r)) at every distance where it changes
  double peak = 0;  // the largest tau
  double r_min = 0; // the first r where tau is at its peak
  double r_max = 0; // the first r beyond it where tau falls below the peak (the largest distance if never)
  double compactness() const { return r_min > 0 ? r_max / r_min : 1.; }
};

// From each vote's distance to the centre and whether it is in the cluster.
inline Radial_distribution radial_distribution(std::vector<std::pair<double, bool> > votes)
{
  std::sort(votes.begin(), votes.end());
  std::size_t members = 0;
  for(const auto& v : votes)
    members += v.second ? 1 : 0;
  Radial_distribution out;
  if(members == 0)
    return out;
  std::size_t inside = 0, within = 0;
  bool on_peak = false;
  for(std::size_t k = 0; k < votes.size();) {
    const double r = votes[k].first;
    for(; k < votes.size() && votes[k].first == r; ++k) { // ties enter together
      ++within;
      inside += votes[k].second ? 1 : 0;
    }
    const double tau = double(inside) / double(within + members - inside);
    out.curve.emplace_back(r, tau);
    if(tau > out.peak) {
      out.peak = tau;
      out.r_min = r;
      on_peak = true;
    } else if(on_peak && tau < out.peak) {
      out.r_max = r;
      on_peak = false;
    }
  }
  if(on_peak)
    out.r_max = votes.back().first;
  return out;
}

// Which of two distributions of one cluster is the better: the higher peak,
// then (within 1e-3) the more compact plateau. 1: the first, -1: the second, 0: a tie.
inline int better(const Radial_distribution& a, const Radial_distribution& b)
{
  if(a.peak > b.peak + 1e-3)
    return 1;
  if(b.peak > a.peak + 1e-3)
    return -1;
  return a.compactness() > b.compactness() ? 1 : b.compactness() > a.compactness() ? -1 : 0;
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_RADIAL_DISTRIBUTION_H
