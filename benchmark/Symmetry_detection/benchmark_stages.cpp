// Wall time of the detection stages. Table 1: sampling (area-uniform samples
// + Monge jet fits + pruning) for 1k to 10k samples on a CGAL mesh and on
// procedural tori of 10k to 1M faces. Table 2: sampling, pairing and mean
// shift on three copies of an asymmetric blob, 1k to 5k samples.
// Usage: benchmark_stages [mesh.off]
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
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
    std::fprintf(stderr, "benchmark_stages: cannot read %s\n", path.c_str());
    return 1;
  }
  std::printf("%-22s %9s %8s %8s %8s %10s\n", "mesh", "faces", "drawn", "kept", "pruned", "ms");
  for(std::size_t n : {1000, 2000, 5000, 10000})
    row<CGAL::Sequential_tag>("input (1 thread)", input, n);
  for(std::size_t n : {1000, 2000, 5000, 10000})
    row<CGAL::Parallel_if_available_tag>("input (all threads)", input, n);
  for(int nu : {100, 320, 1000})
    row<CGAL::Parallel_if_available_tag>("torus (all threads)", sd_test::torus(2., 0.6, nu, nu / 2), 5000);

  // stages on three copies of a blob (all threads; SIM(3) and rigid-only)
  std::vector<Eigen::Matrix4d> placements;
  for(int k = 0; k < 3; ++k)
    placements.push_back(Eigen::Matrix4d::Identity());
  placements[1].topLeftCorner<3, 3>() = Eigen::AngleAxisd(1., Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  placements[1].topRightCorner<3, 1>() = Eigen::Vector3d(4, 0, 0);
  placements[2].topLeftCorner<3, 3>() = Eigen::AngleAxisd(2., Eigen::Vector3d(-1, 0, 2).normalized()).toRotationMatrix();
  placements[2].topRightCorner<3, 1>() = Eigen::Vector3d(0, 5, 1);
  const Mesh scene = sd_test::copies(sd_test::blob(1), placements);
  typedef CGAL::Parallel_if_available_tag Par;
  std::printf("\n%-10s %6s %7s %8s %9s %11s %10s %11s\n", "mode", "drawn", "kept", "votes", "clusters",
              "sample ms", "pair ms", "cluster ms");
  for(int rigid = 1; rigid >= 0; --rigid)
    for(std::size_t n : {1000, 2000, 5000}) {
      auto t0 = std::chrono::steady_clock::now();
      const SD::Sample_set samples = SD::sample_surface<Par>(scene, SD::parameters::number_of_samples(n));
      auto t1 = std::chrono::steady_clock::now();
      const SD::Transformation_cloud cloud = SD::pair_samples<Par>(samples, SD::parameters::rigid_only(rigid == 1));
      auto t2 = std::chrono::steady_clock::now();
      const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Par>(cloud);
      auto t3 = std::chrono::steady_clock::now();
      auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
      std::printf("%-10s %6zu %7zu %8zu %9zu %11.1f %10.1f %11.1f\n", rigid ? "rigid" : "SIM(3)", n,
                  samples.samples.size(), cloud.transformations.size(), clusters.size(), ms(t0, t1), ms(t1, t2),
                  ms(t2, t3));
    }
  return 0;
}
