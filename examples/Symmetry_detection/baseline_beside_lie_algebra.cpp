// The paper's comparison, through one entry point: the Lie-algebra space
// (Sim3_log_map, Adjoint_invariant_metric with the paper's epsilon, 1e-6)
// beside the R^7 baseline of Mitra et al. 2006 (Euler angles and
// translation, Weighted_euclidean_metric), with the votes in the input's own
// coordinates so that the invariance comes from the space and the metric
// alone. Each runs on the input as given and moved 50 times its size away
// and turned. For rigid motions (the paper's setting) the Lie-algebra space
// finds the same symmetries in both placements and the R^7 baseline does
// not. With similarities it does not either: the log-vector of a similarity
// of log-scale s, seen from a frame moved by t, changes its translation part
// by -s t, which the metric, invariant for rigid motions only, does not
// absorb (the mean distance between votes, and with it the kernel size,
// grows). The default, normalised votes, makes every space invariant.
//
//   baseline_beside_lie_algebra [mesh.off]   (default: CGAL's data set, meshes/pinion.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/Euler_angle_map.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include <cmath>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

template <class NamedParameters>
void detect(const Mesh& mesh, const std::string& what, const NamedParameters& np)
{
  std::vector<SD::Symmetry<K, Mesh::Face_index> > symmetries;
  SD::Detection_statistics stats;
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(
      mesh, std::back_inserter(symmetries),
      SD::parameters::normalize_input(false, SD::parameters::statistics(&stats, np.random_seed(1))));
  std::size_t global = 0, votes = 0;
  for(const auto& s : symmetries) {
    global += s.area_ratio() > 0.85 ? 1 : 0;
    votes += s.votes();
  }
  std::cout << what << ": " << stats.clusters << " modes, " << symmetries.size() << " symmetries (" << global
            << " of the whole shape), " << votes << " of " << stats.transformations << " votes in them\n";
}

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/pinion.off");
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  // the input moved 50 times its size away and turned
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double size = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                CGAL::square(box.zmax() - box.zmin()));
  const double c = std::cos(0.7), s = std::sin(0.7);
  Mesh moved = mesh;
  CGAL::Polygon_mesh_processing::transform(K::Aff_transformation_3(c, -s, 0, 50 * size, s, c, 0, 0, 0, 0, 1, 0), moved);

  const auto lie_algebra = SD::parameters::lie_algebra_map(SD::Sim3_log_map<>(),
                               SD::parameters::metric(SD::Adjoint_invariant_metric<>(1, 1, 1, 1e-6)));
  const auto baseline = SD::parameters::lie_algebra_map(SD::Euler_angle_map<>(),
                            SD::parameters::metric(SD::Weighted_euclidean_metric<>()));
  detect(mesh, "Lie algebra, rigid motions,  as given", SD::parameters::rigid_only(true, lie_algebra));
  detect(moved, "Lie algebra, rigid motions,  moved   ", SD::parameters::rigid_only(true, lie_algebra));
  detect(mesh, "R^7,         rigid motions,  as given", SD::parameters::rigid_only(true, baseline));
  detect(moved, "R^7,         rigid motions,  moved   ", SD::parameters::rigid_only(true, baseline));
  detect(mesh, "Lie algebra, similarities,   as given", lie_algebra);
  detect(moved, "Lie algebra, similarities,   moved   ", lie_algebra);
  return 0;
}
