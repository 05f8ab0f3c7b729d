// The paper's Sec. 5.2 and Fig. 5: which space separates the votes of three
// random rigid copies of a model better, judged without any clustering.
// Each vote is assigned to a ground-truth symmetry T_b T_a^-1 (or its
// inverse) by the geometry alone (vote_assignment.h); each truth's votes
// are then a cluster, and its radial distribution is measured about the
// truth's image in each space. A cluster votes for the space whose
// distribution peaks higher (then: whose plateau is more compact).
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_COPIES_EXPERIMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_COPIES_EXPERIMENT_H

#include "models.h"
#include "output.h"
#include "radial_distribution.h"
#include "vote_assignment.h"
#include "voting_spaces.h"

#include <algorithm>
#include <string>
#include <vector>

namespace reproduction {

// The votes of three copies of the model at the placements, assigned to
// the truths T_b T_a^-1 (a < b).
inline Assigned_votes copies_votes(const Model& model, const std::vector<Eigen::Matrix4d>& placements, unsigned seed)
{
  std::vector<Eigen::Matrix4d> truth;
  for(std::size_t a = 0; a < placements.size(); ++a)
    for(std::size_t b = a + 1; b < placements.size(); ++b)
      truth.push_back(placements[b] * placements[a].inverse());
  std::vector<std::vector<Eigen::Vector3d> > parts;
  for(const Eigen::Matrix4d& P : placements)
    parts.push_back(model.transformed(P).positions());
  return assigned_votes(copies(model, placements), parts, truth, seed);
}

// Each vote in a space, both ways round (a vote and its inverse are one symmetry).
struct Mapped_votes
{
  std::vector<Vector7> direct, inverse;
};

template <class Space>
Mapped_votes mapped_votes(const Space& space, const Assigned_votes& v)
{
  Mapped_votes out;
  for(const Eigen::Matrix4d& T : v.votes) {
    out.direct.push_back(space.log(T));
    out.inverse.push_back(space.log(Eigen::Matrix4d(T.inverse())));
  }
  return out;
}

// The radial distribution of truth i's votes about its image, r in `unit`s.
template <class Space>
Radial_distribution truth_distribution(const Space& space, const Assigned_votes& v, const Mapped_votes& m, int i,
                                       double unit)
{
  const Vector7 c = space.log(v.truth[i]);
  std::vector<std::pair<double, bool> > d;
  for(std::size_t k = 0; k < v.votes.size(); ++k)
    d.emplace_back((std::min)(space.distance(c, m.direct[k]), space.distance(c, m.inverse[k])) / unit,
                   v.label[k] == i);
  return radial_distribution(d);
}

struct Copies_tally
{
  std::size_t clusters = 0, lie_wins = 0, r7_wins = 0, ties = 0, votes = 0, assigned = 0;
  std::vector<double> lie_peaks, r7_peaks;
};

inline double median(std::vector<double> x)
{
  if(x.empty())
    return 0;
  std::nth_element(x.begin(), x.begin() + x.size() / 2, x.end());
  return x[x.size() / 2];
}

// Sec. 5.2 on `scenes` random scenes of the model.
inline Copies_tally tally_scenes(const Model& model, int scenes)
{
  Copies_tally tally;
  for(int s = 0; s < scenes; ++s) {
    const Assigned_votes v = copies_votes(model, sd_test::random_placements(1000 + s, 3), 1000 + s);
    tally.votes += v.votes.size();
    tally.assigned += v.assigned;
    const Lie_algebra_space lie = lie_algebra_space();
    const R7_space r7 = r7_space();
    const Mapped_votes lie_votes = mapped_votes(lie, v), r7_votes = mapped_votes(r7, v);
    for(int i = 0; i < static_cast<int>(v.truth.size()); ++i) {
      if(std::count(v.label.begin(), v.label.end(), i) == 0)
        continue;
      const Radial_distribution a = truth_distribution(lie, v, lie_votes, i, 1.);
      const Radial_distribution b = truth_distribution(r7, v, r7_votes, i, 1.);
      ++tally.clusters;
      const int w = better(a, b);
      (w > 0 ? tally.lie_wins : w < 0 ? tally.r7_wins : tally.ties) += 1;
      tally.lie_peaks.push_back(a.peak);
      tally.r7_peaks.push_back(b.peak);
    }
  }
  return tally;
}

// Fig. 5: one cluster of one scene of `model` in three placements (as
// given, then turned and moved by up to 20 diagonals of the model), in
// both spaces; r in units of each space's mean distance between votes in
// the first placement. Writes the plot to `svg`; returns the peaks' table.
inline std::string placements_figure(const Model& model, const std::string& svg)
{
  const std::vector<Eigen::Matrix4d> placements = sd_test::random_placements(1000, 3);
  sd_test::Random rnd(5);
  const Eigen::Matrix4d moves[3] = {Eigen::Matrix4d::Identity(), random_motion(rnd, 20), random_motion(rnd, 20)};
  Plot plot{"Fig. 5: radial distribution of one cluster, 3 placements (" + model.name + ")",
            "r (mean distance between votes, first placement)", "tau(r)", true, false, {}};
  Table table({"space", "placement", "peak of tau", "r_max / r_min"});
  const char* dash[3] = {"", "6,3", "2,2"};
  double units[2] = {0, 0};
  for(int p = 0; p < 3; ++p) {
    std::vector<Eigen::Matrix4d> moved;
    for(const Eigen::Matrix4d& P : placements)
      moved.push_back(moves[p] * P);
    const Assigned_votes v = copies_votes(model, moved, 1000);
    int space_index = 0;
    for_each_space([&](const auto& space) {
      const Mapped_votes m = mapped_votes(space, v);
      if(p == 0)
        units[space_index] = mean_distance(space, m.direct, 7);
      const Radial_distribution d = truth_distribution(space, v, m, 0, units[space_index]);
      Series s{space.name + ", placement " + std::to_string(p + 1), space.color, {}, dash[p], false};
      // (from a thousandth of the unit: the votes nearer are exact copies' and corners')
      for(std::size_t k = 0; k < d.curve.size(); k += (std::max<std::size_t>)(1, d.curve.size() / 400))
        if(d.curve[k].first >= 1e-3)
          s.points.push_back(d.curve[k]);
      plot.series.push_back(s);
      table.add({space.name, std::to_string(p + 1), number(d.peak), number(d.compactness())});
      ++space_index;
    });
  }
  if(!write_svg(plot, svg))
    throw std::runtime_error("cannot write " + svg);
  return table.markdown();
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_COPIES_EXPERIMENT_H
