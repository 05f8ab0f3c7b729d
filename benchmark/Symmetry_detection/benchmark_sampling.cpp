// Wall time of the sampling stage (area-uniform samples + Monge jet fits +
// pruning) for 1k to 10k samples, on a CGAL mesh and on procedural tori of
// 10k to 1M faces. Prints a table. Usage: benchmark_sampling [mesh.off]
#include <CGAL/Symmetry_detection/sample_surface.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace SD = CGAL::Symmetry_detection;

static Mesh torus(int nu, int nv)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v(nu * nv);
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double a = 2 * M_PI * i / nu, b = 2 * M_PI * j / nv;
      v[i * nv + j] = m.add_vertex({(2 + 0.6 * std::cos(b)) * std::cos(a), (2 + 0.6 * std::cos(b)) * std::sin(a),
                                    0.6 * std::sin(b)});
    }
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const int i1 = (i + 1) % nu, j1 = (j + 1) % nv;
      m.add_face(v[i * nv + j], v[i1 * nv + j], v[i1 * nv + j1]);
      m.add_face(v[i * nv + j], v[i1 * nv + j1], v[i * nv + j1]);
    }
  return m;
}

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
    row<CGAL::Parallel_if_available_tag>("torus (all threads)", torus(nu, nu / 2), 5000);
  return 0;
}
