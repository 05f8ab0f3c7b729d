// Recall and precision against noise: procedural scenes with exact ground
// truth (three rigid copies, a ring of 8, a mirror pair, an 18-tooth gear)
// with isotropic Gaussian vertex noise of 0, 0.25, 0.5, 1 and 2 mean edge
// lengths; a truth is found within 1% of the diagonal (mean point error).
// `+group`: the recall once find_symmetry_group() has added the elements of
// the input's point group that no vote found, as the program reports them,
// and the group's name.
// Usage: benchmark_noise [scene [noise]]   (scene: copies ring mirror gear)
#include <CGAL/Symmetry_detection/find_symmetry_group.h>

#include "ground_truth.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;

int main(int argc, char** argv)
{
  const std::string only = argc > 1 ? argv[1] : "";
  std::vector<double> levels = {0, 0.25, 0.5, 1, 2};
  if(argc > 2)
    levels = {std::atof(argv[2])};
  const std::pair<std::string, sd_test::Scene> scenes[] = {
      {"copies", sd_test::copies_scene(sd_test::blob(41), sd_test::random_placements(42, 3))},
      {"ring", sd_test::ring_scene(48, 8)},
      {"mirror", sd_test::mirror_scene(46)},
      {"gear", sd_test::gear_scene(18)}};
  std::printf("%-8s %6s %7s %7s %10s %9s %6s %8s %10s %9s  %-30s %7s %s\n", "scene", "noise", "faces", "truths", "recall",
              "precision", "found", "samples", "neighbors", "total ms", "sample/pair/cluster/extract ms", "+group",
              "group");
  for(const auto& named : scenes) {
    if(!only.empty() && only != named.first)
      continue;
    for(double level : levels) {
      const sd_test::Scene scene = named.second.with_noise(level, 7);
      std::vector<SD::Symmetry> found;
      SD::Detection_statistics stats;
      const auto t0 = std::chrono::steady_clock::now();
      SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(found), CGAL::parameters::default_values(), &stats);
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::vector<Eigen::Matrix4d> matrices;
      for(const SD::Symmetry& s : found)
        matrices.push_back(s.matrix);
      const sd_test::Score score = sd_test::score(matrices, scene);
      const std::size_t detected = found.size();
      const SD::Symmetry_group group = SD::find_symmetry_group<Par>(scene.mesh, found, stats);
      for(std::size_t k = detected; k < found.size(); ++k)
        matrices.push_back(found[k].matrix);
      const sd_test::Score completed = sd_test::score(matrices, scene);
      char stages[64];
      std::snprintf(stages, sizeof stages, "%.0f/%.0f/%.0f/%.0f", stats.timings_ms[0], stats.timings_ms[1],
                    stats.timings_ms[2], stats.timings_ms[3]);
      std::printf("%-8s %6.2f %7zu %7zu %4zu (%3.0f%%) %8.0f%% %6zu %8zu %10zu %9.0f  %-30s %6.0f%% %s\n",
                  named.first.c_str(), level, static_cast<std::size_t>(num_faces(scene.mesh)), score.truths, score.found,
                  100 * score.recall(), 100 * score.precision(), detected, stats.samples, stats.number_of_neighbors,
                  ms, stages, 100 * completed.recall(), group.name.c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}
