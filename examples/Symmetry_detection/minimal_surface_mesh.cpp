// The symmetries of a triangle mesh, in the mesh's own types: each is an
// affine transformation of the kernel, with the faces where it holds.
//
//   minimal_surface_mesh [mesh.off]   (default: CGAL's data set, meshes/pinion.off)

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

  std::cout << symmetries.size() << " symmetries of " << file << ", by votes:\n";
  for(const auto& s : symmetries) {
    std::cout << SD::to_string(s.kind()) << " on " << s.region().size() << " faces (" << 100 * s.area_ratio()
              << "% of the area)";
    if(const auto axis = s.axis())
      std::cout << ", by " << s.angle() * 180 / CGAL_PI << " degrees about the line " << *axis;
    if(const auto plane = s.plane())
      std::cout << ", through the plane " << *plane;
    std::cout << "\n";
  }
  if(symmetries.empty())
    return 0;
  // the transformation maps a point of the region onto the surface
  const auto& s = symmetries.front();
  const auto h = halfedge(s.region().front(), mesh);
  const K::Point_3 p = mesh.point(target(h, mesh));
  std::cout << "the first maps " << p << " to " << s.transformation().transform(p) << "\n";
  return 0;
}
