// Recall and precision against noise: procedural scenes with exact ground
// truth (three rigid copies, a ring of 8, a mirror pair, an 18-tooth gear)
// with isotropic Gaussian vertex noise of 0, 0.25, 0.5, 1 and 2 mean edge
// lengths; a truth is found within 1% of the diagonal (mean point error).
// `+group`: the recall once find_symmetry_group() has added the elements of
// the input's point group that no vote found, as the program reports them,
// and the group's name. `scan`: the recall and precision on the scene's
// vertices as a point set without normals, as the program takes a scan:
// normals from jet fits on 18 neighbours, oriented per component
// (orient_normals_per_component()), and its wall time with them.
// Usage: benchmark_noise [scene [noise]]   (scene: copies ring mirror gear)
#include <CGAL/Symmetry_detection/find_symmetry_group.h>
#include <CGAL/Symmetry_detection/orient_normals.h>

#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include "results.h" // the tests' view of the results
#include "ground_truth.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;

namespace {

// The scene's vertices without normals, estimated and oriented as the
// program does it, detected as a point set: the score and the wall time.
sd_test::Score score_as_scan(const sd_test::Scene& scene, double& ms)
{
  typedef std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> Point_with_normal;
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  std::vector<Point_with_normal> points;
  for(auto v : vertices(scene.mesh))
    points.emplace_back(scene.mesh.point(v), CGAL::NULL_VECTOR);
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::jet_estimate_normals<Par>(points, 18, np);
  points.erase(SD::orient_normals_per_component<Par>(points, 18, np), points.end());
  std::vector<sd_test::Point_symmetry> found;
  SD::detect_symmetries<Par>(points, std::back_inserter(found), np);
  ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::vector<Eigen::Matrix4d> matrices;
  for(const sd_test::Point_symmetry& s : found)
    matrices.push_back(s.matrix());
  return sd_test::score(matrices, scene);
}

} // namespace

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
  std::printf("%-8s %6s %7s %7s %10s %9s %6s %8s %10s %9s  %-30s %7s %-6s %10s %9s %8s\n", "scene", "noise", "faces",
              "truths", "recall", "precision", "found", "samples", "neighbors", "total ms", "sample/pair/cluster/extract ms",
              "+group", "group", "scan rec.", "scan prec", "scan ms");
  for(const auto& named : scenes) {
    if(!only.empty() && only != named.first)
      continue;
    for(double level : levels) {
      const sd_test::Scene scene = named.second.with_noise(level, 7);
      std::vector<sd_test::Symmetry> found;
      SD::Detection_statistics stats;
      const auto t0 = std::chrono::steady_clock::now();
      SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(found), SD::parameters::statistics(&stats));
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      std::vector<Eigen::Matrix4d> matrices;
      for(const sd_test::Symmetry& s : found)
        matrices.push_back(s.matrix());
      const sd_test::Score score = sd_test::score(matrices, scene);
      const std::size_t detected = found.size();
      // (the group may also make detected symmetries exact: all are scored again)
      const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(scene.mesh, found, stats);
      matrices.clear();
      for(const sd_test::Symmetry& s : found)
        matrices.push_back(s.matrix());
      const sd_test::Score completed = sd_test::score(matrices, scene);
      double scan_ms = 0;
      const sd_test::Score scan = score_as_scan(scene, scan_ms);
      char stages[64];
      std::snprintf(stages, sizeof stages, "%.0f/%.0f/%.0f/%.0f", stats.timings_ms[0], stats.timings_ms[1],
                    stats.timings_ms[2], stats.timings_ms[3]);
      std::printf("%-8s %6.2f %7zu %7zu %4zu (%3.0f%%) %8.0f%% %6zu %8zu %10zu %9.0f  %-30s %6.0f%% %-6s %9.0f%% %8.0f%% %8.0f\n",
                  named.first.c_str(), level, static_cast<std::size_t>(num_faces(scene.mesh)), score.truths, score.found,
                  100 * score.recall(), 100 * score.precision(), detected, stats.samples, stats.number_of_neighbors,
                  ms, stages, 100 * completed.recall(), group.name().c_str(), 100 * scan.recall(), 100 * scan.precision(),
                  scan_ms);
      std::fflush(stdout);
    }
  }
  return 0;
}
