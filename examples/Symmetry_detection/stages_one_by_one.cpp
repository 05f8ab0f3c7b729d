// The stages of detect_symmetries(), called one by one: sampling with local
// frames, pairing into votes, clustering by mean shift, and the extraction
// of the modes' symmetries. A mode of the votes is a point of the Lie
// algebra, in the normalised coordinates of the votes: the map's exp and the
// cloud's normalisation give it back in the input's coordinates; the
// extraction grows its region and refines it. With the same named parameters
// throughout, the stages give what detect_symmetries() gives. Their outputs
// also make a picture: write_report_SVG() draws the regions, the voting
// space and the sizes of its modes.
//
//   stages_one_by_one [mesh.off [report.svg]]   (default: CGAL's data set, meshes/fandisk.off; report.svg)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/extract_symmetries.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/write_report_SVG.h>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const std::string report = argc > 2 ? argv[2] : "report.svg";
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

  // 4. the symmetries of the modes, with their regions
  typedef SD::Symmetry<K, boost::graph_traits<Mesh>::face_descriptor> Symmetry;
  std::vector<Symmetry> symmetries;
  SD::extract_symmetries<Tag>(mesh, samples, cloud, clusters, std::back_inserter(symmetries));
  std::cout << symmetries.size() << " symmetries\n";
  for(const Symmetry& s : symmetries)
    std::cout << "  " << SD::to_string(s.kind()) << ", " << s.votes() << " votes, on " << 100 * s.area_ratio()
              << "% of the area\n";

  // 5. a report of them: the mesh in three views with the regions, planes and
  // axes; the votes, by the symmetry of their mode; the modes' sizes
  std::ofstream svg(report);
  if(!SD::write_report_SVG(svg, mesh, symmetries, cloud, clusters) || !svg.flush()) {
    std::cerr << "cannot write " << report << std::endl;
    return 1;
  }
  std::cout << "report written to " << report << "\n";

  // the same as the whole pipeline
  std::vector<Symmetry> at_once;
  SD::detect_symmetries<Tag>(mesh, std::back_inserter(at_once));
  bool same = at_once.size() == symmetries.size();
  for(std::size_t k = 0; same && k < symmetries.size(); ++k)
    same = at_once[k].votes() == symmetries[k].votes() && at_once[k].region() == symmetries[k].region();
  std::cout << "detect_symmetries() gives " << (same ? "the same" : "other") << " symmetries\n";
  return same ? 0 : 1;
}
