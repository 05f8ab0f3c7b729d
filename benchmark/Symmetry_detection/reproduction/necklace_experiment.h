// The paper's Sec. 5.3 and Fig. 7: a necklace of identical links, whose
// symmetries (one per pair of links) are known; the votes are clustered by
// mean shift in each space for a range of kernel sizes, in three placements
// of the necklace. For each true symmetry G the nearest mode S (by the
// space's distance) is taken, and E(G) is the mean distance between S x and
// G x over the source link's vertices, over the necklace's diagonal; the
// sum over all G measures how well the modes found match the truth, and a
// G with E(G) > 1% counts as missed. Then the package's own detection
// (detect_symmetries(), default settings) counts the distinct symmetries
// it finds in each placement.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_NECKLACE_EXPERIMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_NECKLACE_EXPERIMENT_H

#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "models.h"
#include "output.h"
#include "results.h" // the tests' view of the results
#include "voting_spaces.h"

#include <chrono>
#include <limits>
#include <string>
#include <vector>

namespace reproduction {

struct Necklace_point
{
  double kernel_size = 0; // in units of the least distance between two truths
  double error = 0;       // sum of E(G) over the truths
  std::size_t missed = 0; // truths with E(G) > 1%
  std::size_t modes = 0;
};

// sum of E(G) and the misses for the modes `clusters` of the votes in `space`
template <class Space>
Necklace_point match_truth(const Space& space, const sd_test::Scene& scene,
                           const std::vector<CGAL::Symmetry_detection::Cluster>& clusters)
{
  Necklace_point out;
  out.modes = clusters.size();
  const double diagonal = sd_test::diagonal(scene.mesh);
  for(const sd_test::Truth& t : scene.truth) {
    const Vector7 g = space.log(t.matrix);
    double nearest = std::numeric_limits<double>::infinity();
    const CGAL::Symmetry_detection::Cluster* best = nullptr;
    for(const CGAL::Symmetry_detection::Cluster& c : clusters) {
      const double d = space.metric.inverse_aware_distance(g, c.center);
      if(d < nearest) {
        nearest = d;
        best = &c;
      }
    }
    // (no mode at all: the error of the identity)
    const Eigen::Matrix4d S = best ? Eigen::Matrix4d(space.map.exp(best->center)) : Eigen::Matrix4d::Identity();
    const double E = sd_test::point_error(S, t.matrix, t.source) / diagonal;
    out.error += E;
    out.missed += E > 0.01 ? 1 : 0;
  }
  return out;
}

// the least distance between two truths in the space (either way round)
template <class Space>
double truth_spacing(const Space& space, const sd_test::Scene& scene)
{
  std::vector<Vector7> g;
  for(const sd_test::Truth& t : scene.truth)
    g.push_back(space.log(t.matrix));
  double least = std::numeric_limits<double>::infinity();
  for(std::size_t a = 0; a < g.size(); ++a)
    for(std::size_t b = a + 1; b < g.size(); ++b)
      least = (std::min)(least, space.metric.inverse_aware_distance(g[a], g[b]));
  return std::sqrt(least);
}

// Fig. 7 for a necklace of `links` links sampled at `n_samples`, clustered
// from `n_seeds` mean-shift seeds at the kernel-size ratios given; writes
// the plot to `svg`.
inline std::string necklace_figure(int links, std::size_t n_samples, std::size_t n_seeds, const std::vector<double>& ratios,
                                   int placements, const std::string& svg)
{
  namespace SD = CGAL::Symmetry_detection;
  const sd_test::Scene base = sd_test::necklace_scene(7, links);
  sd_test::Random rnd(11);
  const double reach = 3 * sd_test::diagonal(base.mesh);
  Plot plot{"Fig. 7: necklace of " + std::to_string(links) + " links, summed error against kernel size",
            "kernel size (least distance between two true symmetries)", "sum of E(G)", true, true, {}};
  const char* dash[3] = {"", "6,3", "2,2"};
  Table table({"space", "placement", "votes", "best kernel ratio", "modes there", "sum of E(G) there",
               "missed there (of " + std::to_string(base.truth.size()) + ")", "fewest missed at any size"});
  Table found({"placement", "distinct symmetries found by detect_symmetries() (of " + std::to_string(base.truth.size()) +
                                ")", "with inverses", "symmetries listed", "wall time"});
  for(int p = 0; p < placements; ++p) {
    const Eigen::Matrix4d F = p == 0 ? Eigen::Matrix4d::Identity() : random_motion(rnd, reach);
    const sd_test::Scene scene = base.transformed_by(F);
    Model input;
    input.mesh = scene.mesh;
    SD::Sample_set samples;
    const SD::Transformation_cloud cloud = votes_of(input, 7, samples, n_samples);
    for_each_space([&](const auto& space) {
      const SD::Transformation_cloud mapped = space.mapped(cloud);
      const double unit = truth_spacing(space, scene);
      Series series{space.name + ", placement " + std::to_string(p + 1), space.color, {}, dash[p % 3], false};
      Necklace_point best;
      best.error = std::numeric_limits<double>::infinity();
      double best_ratio = 0;
      std::size_t fewest_missed = scene.truth.size();
      for(double ratio : ratios) {
        SD::Detection_statistics stats;
        const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Par>(
            mapped, SD::parameters::kernel_size_ratio(ratio, SD::parameters::number_of_seeds(n_seeds, SD::parameters::metric(space.metric,
                        SD::parameters::statistics(&stats, CGAL::parameters::random_seed(7))))));
        Necklace_point point = match_truth(space, scene, clusters);
        point.kernel_size = stats.kernel_size / unit;
        series.points.emplace_back(point.kernel_size, point.error);
        fewest_missed = (std::min)(fewest_missed, point.missed);
        if(point.error < best.error) {
          best = point;
          best_ratio = ratio;
        }
      }
      plot.series.push_back(series);
      table.add({space.name, std::to_string(p + 1), std::to_string(cloud.transformations.size()), number(best_ratio),
                 std::to_string(best.modes), number(best.error), std::to_string(best.missed),
                 std::to_string(fewest_missed)});
    });
    std::vector<sd_test::Symmetry> symmetries;
    const auto t0 = std::chrono::steady_clock::now();
    SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(symmetries));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<Eigen::Matrix4d> matrices;
    for(const sd_test::Symmetry& s : symmetries)
      matrices.push_back(s.matrix());
    const sd_test::Score score = sd_test::score(matrices, scene);
    found.add({std::to_string(p + 1), std::to_string(score.found) + " (" + percent(score.recall()) + ")",
               std::to_string(2 * score.found) + " of " + std::to_string(2 * score.truths),
               std::to_string(symmetries.size()), number(seconds) + " s"});
  }
  if(!write_svg(plot, svg))
    throw std::runtime_error("cannot write " + svg);
  return table.markdown() + "\n" + found.markdown();
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_NECKLACE_EXPERIMENT_H
