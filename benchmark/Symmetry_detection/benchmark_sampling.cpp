// Wall time of the sampling stage (area-uniform samples + Monge jet fits +
// pruning) for 1k to 10k samples, on a CGAL mesh and on procedural tori of
// 10k to 1M faces. Prints a table. Usage: benchmark_sampling [mesh.off]
#include <CGAL/Symmetry_detection/sample_surface.h>

#include "scenes.h" // the tests' procedural meshes

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cstdio>
#include <string>

using sd_test::Mesh;
namespace SD = CGAL::Symmetry_detection;

template <class Tag>
static void row(const char* name, const Mesh& m, std::size_t n)
{
  const auto t0 = std::chrono::steady_clock::now();
  const SD::Sample_set set = SD::sample_surface<Tag>(m, SD::parameters::number_of_samples(n));
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%-22s %9zu %8zu %8zu %8zu %10.1f\n", name, static_cast<std::size_t>(num_faces(m)), n,
              set.samples.size(), set.pruned_flat + set.pruned_umbilic + set.pruned_degenerate, ms);
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/fandisk.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || is_empty(input)) {
    std::fprintf(stderr, "benchmark_sampling: cannot read %s\n", path.c_str());
    return 1;
  }
  std::printf("%-22s %9s %8s %8s %8s %10s\n", "mesh", "faces", "drawn", "kept", "pruned", "ms");
  for(std::size_t n : {1000, 2000, 5000, 10000})
    row<CGAL::Sequential_tag>("input (1 thread)", input, n);
  for(std::size_t n : {1000, 2000, 5000, 10000})
    row<CGAL::Parallel_if_available_tag>("input (all threads)", input, n);
  for(int nu : {100, 320, 1000})
    row<CGAL::Parallel_if_available_tag>("torus (all threads)", sd_test::torus(2., 0.6, nu, nu / 2), 5000);
  return 0;
}
