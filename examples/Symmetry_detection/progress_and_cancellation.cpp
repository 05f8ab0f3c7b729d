// Progress and cancellation through CGAL's `callback` named parameter: it is
// called with the progress in [0, 1] throughout the stages, and returning
// false cancels the detection (which then writes nothing). Here a time
// budget of 100 ms, then a run to the end.
//
//   progress_and_cancellation [mesh.off]   (default: CGAL's data set, meshes/fandisk.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include <chrono>
#include <functional>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef std::chrono::steady_clock Clock;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  std::vector<SD::Symmetry<K, Mesh::Face_index> > symmetries;

  // (the callback may be called from the threads of a parallel stage, one at a time)
  const Clock::time_point start = Clock::now();
  double reached = 0;
  const std::function<bool(double)> within_budget = [&](double progress) {
    reached = progress;
    return Clock::now() - start < std::chrono::milliseconds(100);
  };
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(symmetries),
                                                         CGAL::parameters::callback(within_budget));
  const double ms = std::chrono::duration<double, std::milli>(Clock::now() - start).count();
  std::cout << "with a budget of 100 ms: stopped at " << 100 * reached << "% after " << ms << " ms, "
            << symmetries.size() << " symmetries\n";

  int shown = -1;
  const std::function<bool(double)> report = [&](double progress) {
    const int percent = static_cast<int>(100 * progress);
    if(percent / 10 != shown / 10)
      std::cout << percent << "% " << std::flush;
    shown = percent;
    return true;
  };
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(symmetries),
                                                         CGAL::parameters::callback(report));
  std::cout << "\nto the end: " << symmetries.size() << " symmetries\n";
  return 0;
}
