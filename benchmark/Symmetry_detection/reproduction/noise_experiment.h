// The paper's Fig. 13: recall against Gaussian vertex noise, with the
// default jet neighbourhood and a larger one. The paper's point is that a
// larger neighbourhood rescues the frames; the package already enlarges its
// neighbourhood with the measured noise (sample_surface()), so "default"
// here is that adaptive choice from 32 points, and "large" starts it from 96.
// Scenes with exact truth: three rigid copies, a ring of 8, a mirror pair,
// the 18-tooth gear (for the paper's corrugated teapot);
// noise in mean edge lengths; a truth is found within 1% of the diagonal.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_NOISE_EXPERIMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_NOISE_EXPERIMENT_H

#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "models.h"
#include "output.h"
#include "results.h" // the tests' view of the results

#include <string>
#include <utility>
#include <vector>

namespace reproduction {

// the recall of detect_symmetries() with the jet fits starting from `neighbors` points
inline double noisy_recall(const sd_test::Scene& scene, std::size_t neighbors)
{
  namespace SD = CGAL::Symmetry_detection;
  std::vector<sd_test::Symmetry> found;
  SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(found), SD::parameters::number_of_neighbors(neighbors));
  std::vector<Eigen::Matrix4d> matrices;
  for(const sd_test::Symmetry& s : found)
    matrices.push_back(s.matrix());
  return sd_test::score(matrices, scene).recall();
}

// Fig. 13 at the noise levels given (mean edge lengths), on the scenes
// given (0 to 3: the copies, the ring, the mirror pair, the gear); writes
// the plot to `svg`.
inline std::string noise_figure(const std::vector<double>& levels, const std::vector<int>& scene_indices,
                                const std::string& svg)
{
  const std::pair<std::string, sd_test::Scene> scenes[] = {
      {"3 copies", sd_test::copies_scene(sd_test::blob(41), sd_test::random_placements(42, 3))},
      {"ring of 8", sd_test::ring_scene(48, 8)},
      {"mirror pair", sd_test::mirror_scene(46)},
      {"18-tooth gear", sd_test::gear_scene(18)}};
  const char* colors[4] = {"#1f5fa8", "#2e8b57", "#c0392b", "#8e44ad"};
  const std::size_t neighborhoods[2] = {CGAL::Symmetry_detection::parameters::defaults::number_of_neighbors, 96};
  Plot plot{"Fig. 13: recall against vertex noise", "noise (mean edge lengths)", "recall", false, false, {}};
  std::vector<std::string> header = {"scene", "jet fits from"};
  for(double level : levels)
    header.push_back("noise " + number(level));
  Table table(header);
  for(int s : scene_indices)
    for(int n = 0; n < 2; ++n) {
      Series series{scenes[s].first + (n ? ", 96 points" : ", 32 points"), colors[s], {}, n ? "6,3" : "", false};
      std::vector<std::string> row = {scenes[s].first, std::to_string(neighborhoods[n]) + " points"};
      for(double level : levels) {
        const double recall = noisy_recall(scenes[s].second.with_noise(level, 7), neighborhoods[n]);
        series.points.emplace_back(level, recall);
        row.push_back(percent(recall));
      }
      plot.series.push_back(series);
      table.add(row);
    }
  if(!write_svg(plot, svg))
    throw std::runtime_error("cannot write " + svg);
  return table.markdown();
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_NOISE_EXPERIMENT_H
