// End-to-end wall time per stage (default settings, all threads) against
// the floor of what any method must do with the input (parse it from OFF
// text, build its AABB tree, 5,000 jet fits of 18 neighbours): on a CGAL
// mesh refined by sqrt(3) subdivision to about 10k, 100k and 1M faces, and
// on a smooth wavy height field of 100k, 1M and 2M faces (a continuum of
// near-symmetries); and the orbit stage: Orbit_ransac (k <= 3) on 10k, 50k
// and 100k raw votes of a ring of 8 copies, and detect_orbits() on the
// symmetries detected there.
// Usage: benchmark_pipeline [mesh.off]
#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>

#include "results.h" // the tests' view of the results
#include "scenes.h" // the tests' procedural meshes
#include "wavy_height_field.h"
#include "test_util.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/jet_estimate_normals.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using sd_test::Mesh;
namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;

static double since(std::chrono::steady_clock::time_point t)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t).count();
}

// The floor, in ms: parsing the mesh from OFF text, building its AABB tree
// (with the distance-query accelerator) and 5,000 jet fits of 18 neighbours
// (jet_estimate_normals on 5,000 of its vertices).
static double floor_ms(const Mesh& m)
{
  std::stringstream text;
  CGAL::IO::write_OFF(text, m);
  const auto t0 = std::chrono::steady_clock::now();
  Mesh read;
  CGAL::IO::read_OFF(text, read);
  typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
  CGAL::AABB_tree<CGAL::AABB_traits<sd_test::K, Primitive> > tree(faces(read).first, faces(read).second, read);
  tree.accelerate_distance_queries();
  std::vector<std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> > points;
  const std::size_t stride = (std::max<std::size_t>)(1, num_vertices(read) / 5000);
  for(std::size_t k = 0; k < num_vertices(read); k += stride)
    points.emplace_back(read.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(k))), sd_test::K::Vector_3(0, 0, 0));
  CGAL::jet_estimate_normals<CGAL::Sequential_tag>(
      points, 18, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> >())
                      .normal_map(CGAL::Second_of_pair_property_map<std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> >()));
  return since(t0);
}

// one row: each stage in ms and the total as a multiple of the floor
static void row(const std::string& name, const Mesh& m)
{
  const double floor_time = floor_ms(m);
  std::vector<sd_test::Symmetry> found;
  SD::Detection_statistics stats;
  const auto t0 = std::chrono::steady_clock::now();
  SD::detect_symmetries<Par>(m, std::back_inserter(found), SD::parameters::statistics(&stats));
  const double detection = since(t0);
  const auto t1 = std::chrono::steady_clock::now();
  const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(m, found, stats);
  const double group_ms = since(t1), total = detection + group_ms;
  std::printf("%-24s %9zu %8zu %9zu %7.0f %7.0f %7.0f %7.0f %7.0f %7.0f %8.0f %6.1f %6zu %-5s\n", name.c_str(),
              static_cast<std::size_t>(num_faces(m)), stats.samples, stats.transformations, floor_time,
              stats.timings_ms[0], stats.timings_ms[1], stats.timings_ms[2], stats.timings_ms[3], group_ms, total,
              floor_time > 0 ? total / floor_time : 0., found.size(), group.name().c_str());
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/fandisk.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || is_empty(input)) {
    std::fprintf(stderr, "benchmark_pipeline: cannot read %s\n", path.c_str());
    return 1;
  }
  std::printf("%-24s %9s %8s %9s %7s %7s %7s %7s %7s %7s %8s %6s %6s %-5s\n", "mesh", "faces", "samples", "votes",
              "floor", "sample", "pair", "cluster", "extract", "group", "total", "ratio", "found", "group");
  for(int level = 0; level <= 2; ++level) {
    Mesh m = input;
    if(level > 0)
      CGAL::Subdivision_method_3::Sqrt3_subdivision(m, CGAL::parameters::number_of_iterations(2 * level));
    row(path.substr(path.find_last_of('/') + 1) + (level ? " sqrt3^" + std::to_string(2 * level) : ""), m);
  }
  for(int n : {224, 707, 1000})
    row("wavy " + std::to_string(n) + "x" + std::to_string(n), wavy_height_field(n));

  // orbit stage
  sd_test::Random rnd(48);
  const Eigen::Vector3d axis(0, 0, 1), c(0, 0, 0);
  const Mesh ring = sd_test::copies(sd_test::blob(49, 96, 48), sd_test::powers(sd_test::screw(axis, c, M_PI / 4, 0), 8,
                                                                               sd_test::rigid(rnd.rotation(), Eigen::Vector3d(4, 0, 0))));
  std::vector<sd_test::Symmetry> symmetries;
  SD::Detection_statistics stats;
  SD::detect_symmetries<Par>(ring, std::back_inserter(symmetries), SD::parameters::statistics(&stats));
  const SD::Transformation_cloud cloud = SD::pair_samples<Par>(SD::sample_surface<Par>(ring));
  std::vector<SD::Orbit_ransac<>::Log_vector> direct;
  for(const SD::Transformation& t : cloud.transformations)
    if(!t.mirrored)
      direct.push_back(t.log);
  const SD::Adjoint_invariant_metric<> metric(1, 1, SD::parameters::defaults::clustering_gamma, SD::parameters::defaults::clustering_epsilon);
  std::printf("\n%-34s %9s %12s %10s %8s\n", "orbit stage", "points", "hypotheses", "subspaces", "ms");
  for(std::size_t n : {10000, 50000, 100000}) {
    std::vector<SD::Orbit_ransac<>::Log_vector> points;
    for(std::size_t k = 0; k < n && !direct.empty(); ++k)
      points.push_back(direct[(k * 7919) % direct.size()]);
    const SD::Orbit_ransac<> ransac(metric, 9. * stats.kernel_size * stats.kernel_size, 1, 0, 200);
    std::vector<SD::Orbit_ransac<>::Subspace> subspaces;
    const auto t0 = std::chrono::steady_clock::now();
    // the best line only (the full partition of raw votes would be one subspace per noise vote)
    std::vector<bool> active;
    std::size_t best = 0;
    for(std::size_t h = 0; h < 200; ++h) {
      SD::Orbit_ransac<>::Orbit_basis basis(7, 1);
      basis.col(0) = points[(h * 104729) % points.size()];
      best = std::max(best, ransac.inliers(points, std::vector<double>(), active, basis).inliers.size());
    }
    std::printf("%-34s %9zu %12d %10zu %8.0f\n", "Orbit_ransac on raw votes, k = 1", points.size(), 200, best,
                since(t0));
  }
  std::vector<sd_test::Orbit> orbits;
  const auto t1 = std::chrono::steady_clock::now();
  SD::detect_orbits(symmetries, std::back_inserter(orbits));
  std::printf("%-34s %9zu %12s %10zu %8.2f\n", "detect_orbits on the symmetries", symmetries.size(), "all",
              orbits.size(), since(t1));
  return 0;
}
