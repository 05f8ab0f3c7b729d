// Setting the parameters of the detection: CGAL's named parameters
// (number_of_samples, random_seed) and the package's own, which take the
// pack they extend as their last argument. Rigid motions only, no
// reflections, and regions of at least 10% of the area, on more samples.
//
//   detection_parameters [mesh.off]   (default: CGAL's data set, meshes/fandisk.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/detect_symmetries.h>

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
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(symmetries),
                                                         SD::parameters::statistics(&stats, np));
  std::size_t reflections = 0;
  for(const auto& s : symmetries)
    reflections += s.plane() ? 1 : 0;
  std::cout << what << ": " << stats.samples << " samples, " << stats.transformations << " votes, "
            << symmetries.size() << " symmetries (" << reflections << " through a plane), "
            << stats.timings_ms[0] + stats.timings_ms[1] + stats.timings_ms[2] + stats.timings_ms[3] << " ms\n";
}

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  detect(mesh, "defaults", CGAL::parameters::default_values());
  detect(mesh, "rigid, no reflections, regions of 10%, 4000 samples",
         SD::parameters::rigid_only(true,
             SD::parameters::reflections(false,
                 SD::parameters::minimum_area_ratio(0.1,
                     CGAL::parameters::number_of_samples(4000).random_seed(7)))));
  return 0;
}
