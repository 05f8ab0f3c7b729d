// Point groups of real meshes: for each mesh of CGAL's data set given (or a
// default list), the brute-force group of the test code (mirror planes and
// rotation axes, independent of the package) against what
// detect_symmetries() and find_symmetry_group() find: the group's name, the
// brute-force planes and axes recovered, the group's elements that the
// brute force confirms, and the wall time.
// Usage: benchmark_groups [DATA_DIR [mesh.off ...]]
#include <CGAL/Symmetry_detection/find_symmetry_group.h>

#include "results.h" // the tests' view of the results
#include "brute_force_group.h"

#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;

int main(int argc, char** argv)
{
  const std::string dir = argc > 1 ? argv[1] : std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes";
  std::vector<std::string> files(argv + (argc > 1 ? 2 : argc), argv + argc);
  if(files.empty())
    files = {"cube-meshed.off", "cheese-box.off", "octahedron.off", "star.off", "icosahedron.off", "pinion.off",
             "beam.off", "cross.off", "torus_quad.off", "fandisk-box.off", "ellipe0.003.off", "knot.off",
             "knot1.off", "eight.off", "knot2.off", "open_cube.off", "mushroom.off", "handle.off",
             "corner_poly.off", "double-torus-example.off", "triceratops.off", "cow.off", "camel.off", "homer.off",
             "anchor.off", "rotor.off", "boeing.off", "plane.off", "quad.off", "triangle.off", "corner.off",
             "corner_with_hole.off", "corner_tris_with_hole.off", "corner_with_sharp_edge.off", "triangular_hole.off",
             "hedra_open.off", "patch-01.off", "patch-13.off", "holes.off", "blade.off", "tetrahedron.off",
             "pyramid.off", "bunny00.off", "elephant.off", "fandisk.off"};
  std::printf("%-26s %7s %-32s %-8s %8s %8s %9s %9s\n", "mesh", "faces", "brute force: planes, axes, inv", "found",
              "planes", "axes", "confirmed", "wall ms");
  for(const std::string& file : files) {
    sd_test::Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(dir + "/" + file, mesh) || mesh.is_empty()) {
      std::printf("%-26s cannot read\n", file.c_str());
      continue;
    }
    CGAL::Polygon_mesh_processing::triangulate_faces(mesh);
    const sd_test::Brute_force_group_finder finder(mesh);
    const sd_test::Brute_force_group truth = finder.find();
    std::string axes;
    for(const auto& a : truth.axes)
      axes += (axes.empty() ? "" : " ") + std::to_string(a.second);
    const std::string bf = std::to_string(truth.planes.size()) + "; " + (axes.empty() ? "-" : axes) + "; " +
                           (truth.inversion ? "i" : "-");

    const auto t0 = std::chrono::steady_clock::now();
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(mesh, std::back_inserter(found), SD::parameters::statistics(&stats));
    const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(mesh, found, stats);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();

    // read from the elements' matrices, as the test does
    auto in_group = [&](const Eigen::Matrix3d& Q) {
      for(const sd_test::Symmetry_group::Element& e : group.elements())
        if((e.matrix().topLeftCorner<3, 3>() - Q).norm() < 0.05 || (e.matrix().topLeftCorner<3, 3>() - Q.transpose()).norm() < 0.05)
          return true;
      return false;
    };
    std::size_t planes = 0, rotations = 0, confirmed = 0;
    for(const Eigen::Vector3d& n : truth.planes)
      planes += in_group(Eigen::Matrix3d::Identity() - 2 * n * n.transpose()) ? 1 : 0;
    for(const auto& a : truth.axes)
      rotations += in_group(Eigen::AngleAxisd(2 * M_PI / a.second, a.first).toRotationMatrix()) ? 1 : 0;
    for(const sd_test::Symmetry_group::Element& e : group.elements())
      confirmed += finder.holds(e.matrix()) ? 1 : 0;
    std::printf("%-26s %7zu %-32s %-8s %4zu/%-3zu %4zu/%-3zu %4zu/%-4zu %9.0f\n", file.c_str(), std::size_t(mesh.number_of_faces()),
                bf.c_str(), group.name().c_str(), planes, truth.planes.size(), rotations, truth.axes.size(), confirmed,
                group.elements().size(), ms);
    std::fflush(stdout);
  }
}
