// The orbits of a gear: its rotations are the powers of one generator, the
// rotation by 2 pi / n about its axis, and n counts its teeth.
//
//   gear_orbits [mesh.off]   (default: CGAL's data set, meshes/pinion.off)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/pinion.off");
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  std::vector<SD::Symmetry<K, Mesh::Face_index> > symmetries;
  SD::detect_symmetries(mesh, std::back_inserter(symmetries));

  // the orbits among them; their members index `symmetries`
  std::vector<SD::Orbit<K> > orbits;
  SD::detect_orbits(symmetries, std::back_inserter(orbits));
  for(const SD::Orbit<K>& o : orbits) {
    std::cout << SD::to_string(o.kind()) << " orbit";
    if(o.is_continuous())
      std::cout << ", continuous";
    else
      std::cout << " of order " << o.order();
    if(const auto axis = o.axis())
      std::cout << " about " << *axis << ", step " << o.angle() * 180 / CGAL_PI << " degrees";
    std::cout << "; members:";
    for(std::size_t m : o.members())
      std::cout << " " << SD::to_string(symmetries[m].kind()) << " by " << symmetries[m].angle() * 180 / CGAL_PI;
    std::cout << "\n";
  }
  if(orbits.empty())
    std::cout << "no orbit among the " << symmetries.size() << " symmetries\n";
  return 0;
}
