// Similarities between copies of different sizes: three copies of a blob at
// scales drawn log-uniformly in [1/r, r] (so ratios up to r^2), randomly
// turned, for r = 1.25, 2 and 4; a true similarity is found when a detected
// symmetry is within 1% of the diagonal (mean point error over the source
// copy) and its scale (or inverse) within 2%.
// Usage: benchmark_scales [trials per range (6)]
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "results.h" // the tests' view of the results
#include "ground_truth.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;

namespace {

struct Tally
{
  int truths = 0, top3 = 0, anywhere = 0;
  std::vector<double> ms;
};

// the rank of the first detected symmetry matching T (-1 if none)
int rank_of(const std::vector<sd_test::Symmetry>& found, const Eigen::Matrix4d& T, const std::vector<Eigen::Vector3d>& source,
            double diagonal)
{
  const double w = std::cbrt(T.topLeftCorner<3, 3>().determinant());
  for(std::size_t k = 0; k < found.size(); ++k) {
    const bool scale_ok = std::abs(found[k].scale() - w) < 0.02 * w || std::abs(found[k].scale() - 1. / w) < 0.02 / w;
    if(scale_ok && sd_test::point_error(found[k].matrix(), T, source) < 0.01 * diagonal)
      return static_cast<int>(k);
  }
  return -1;
}

Tally run_range(double r, int trials)
{
  Tally tally;
  sd_test::Random draw(77);
  for(int trial = 0; trial < trials; ++trial) {
    std::vector<Eigen::Matrix4d> placements = sd_test::random_placements(44 + trial, 3);
    std::vector<double> scales;
    for(Eigen::Matrix4d& P : placements) {
      scales.push_back(std::exp(draw.uniform(-std::log(r), std::log(r))));
      P.topLeftCorner<3, 3>() *= scales.back();
      P.topRightCorner<3, 1>() *= r; // copies apart at any size
    }
    const sd_test::Mesh shape = sd_test::blob(41 + trial);
    const sd_test::Mesh mesh = sd_test::copies(shape, placements);
    const double diagonal = sd_test::diagonal(mesh);
    std::vector<sd_test::Symmetry> found;
    const auto t0 = std::chrono::steady_clock::now();
    SD::detect_symmetries<Par>(mesh, std::back_inserter(found), CGAL::parameters::random_seed(trial));
    tally.ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    for(int a = 0; a < 3; ++a)
      for(int b = a + 1; b < 3; ++b) {
        const int rank = rank_of(found, placements[b] * placements[a].inverse(),
                                 sd_test::points_of(sd_test::transformed(shape, placements[a])), diagonal);
        ++tally.truths;
        tally.top3 += rank >= 0 && rank < 3 ? 1 : 0;
        tally.anywhere += rank >= 0 ? 1 : 0;
        std::printf("  r %.2f trial %d: ratio %.3f %s\n", r, trial, scales[b] / scales[a],
                    rank < 0 ? "missed" : rank < 3 ? "found (top 3)" : "found (below top 3)");
      }
    std::fflush(stdout);
  }
  return tally;
}

} // namespace

int main(int argc, char** argv)
{
  const int trials = argc > 1 ? std::max(1, std::atoi(argv[1])) : 6;
  std::vector<std::pair<double, Tally> > rows;
  for(double r : {1.25, 2., 4.})
    rows.emplace_back(r, run_range(r, trials));
  std::printf("\n%-14s %8s %10s %10s %12s\n", "scales in", "truths", "top 3", "anywhere", "median ms");
  for(auto& row : rows) {
    std::vector<double>& ms = row.second.ms;
    std::sort(ms.begin(), ms.end());
    std::printf("[1/%.2f, %.2f] %8d %10d %10d %12.0f\n", row.first, row.first, row.second.truths, row.second.top3,
                row.second.anywhere, ms[ms.size() / 2]);
  }
  return 0;
}
