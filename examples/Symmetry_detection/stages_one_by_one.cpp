// The stages of detect_symmetries(), called one by one: sampling with local
// frames, pairing into votes, clustering by mean shift. A mode of the votes
// is a point of the Lie algebra, in the normalised coordinates of the votes:
// the map's exp and the cloud's normalisation give it back in the input's
// coordinates (detect_symmetries() then extracts its region and refines it).
//
//   stages_one_by_one [mesh.off]   (default: CGAL's data set, meshes/fandisk.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  typedef CGAL::Parallel_if_available_tag Tag;

  // 1. samples with a frame and principal curvatures (umbilic and flat ones pruned)
  const SD::Sample_set samples = SD::sample_surface<Tag>(mesh, CGAL::parameters::number_of_samples(2000));
  std::cout << samples.samples.size() << " samples (" << samples.corners << " at corners of sharp edges), scale "
            << samples.scale << ", noise level " << samples.noise.level << "\n";

  // 2. the votes: a transformation for each pair of samples that agree
  const SD::Transformation_cloud cloud = SD::pair_samples<Tag>(samples);
  std::cout << cloud.transformations.size() << " votes of " << cloud.pairs_tested << " frame alignments\n";

  // 3. their modes
  SD::Detection_statistics stats;
  const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Tag>(cloud, SD::parameters::statistics(&stats));
  std::cout << clusters.size() << " modes, kernel size " << stats.kernel_size << "\n";

  const SD::Sim3_log_map<> lie;
  const Eigen::Matrix4d N = cloud.normalization, N_inv = N.inverse();
  for(std::size_t k = 0; k < (std::min<std::size_t>)(5, clusters.size()); ++k) {
    const SD::Cluster& c = clusters[k];
    // a mirrored mode is a proper transformation of the mirrored copy
    const Eigen::Matrix4d A = lie.exp(c.center);
    const Eigen::Matrix4d T = N_inv * (c.mirrored ? Eigen::Matrix4d(N * cloud.mirror * N_inv * A) : A) * N;
    std::cout << "mode " << k << ": " << c.members.size() << " votes, " << (c.mirrored ? "mirrored, " : "")
              << "transformation\n" << T << "\n";
  }
  return 0;
}
