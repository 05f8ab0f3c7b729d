// The regions of the symmetries, written to a coloured PLY file that
// MeshLab opens: each symmetry's region in its colour, its image in a
// lighter shade, and a per-face integer property `symmetry` (-1 where none).
//
//   write_regions [mesh.off [out.ply]]   (default: CGAL's data set, meshes/fandisk.off; regions.ply)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/write_regions_PLY.h>

#include <cstdint>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/fandisk.off");
  const std::string out = argc > 2 ? argv[2] : "regions.ply";
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(file, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << file << std::endl;
    return 1;
  }
  std::vector<SD::Symmetry<K, Mesh::Face_index> > symmetries;
  SD::detect_symmetries(mesh, std::back_inserter(symmetries));

  std::ofstream os(out, std::ios::binary);
  if(!SD::write_regions_PLY(os, mesh, symmetries) || !os.flush()) {
    std::cerr << "cannot write " << out << std::endl;
    return 1;
  }
  os.close();
  std::cout << symmetries.size() << " symmetries; their regions written to " << out << "\n";

  // read back: the property `symmetry` of each face
  // (the stream reader of a Surface_mesh reads its properties too)
  Mesh back;
  std::ifstream is(out, std::ios::binary);
  CGAL::IO::set_binary_mode(is);
  if(!CGAL::IO::read_PLY(is, back)) {
    std::cerr << "cannot read " << out << " back" << std::endl;
    return 1;
  }
  const auto which = back.property_map<Mesh::Face_index, std::int32_t>("f:symmetry");
  if(!which.second) {
    std::cerr << out << " has no property `symmetry`" << std::endl;
    return 1;
  }
  std::vector<std::size_t> faces_of(symmetries.size(), 0);
  for(Mesh::Face_index f : back.faces())
    if(which.first[f] >= 0)
      ++faces_of[static_cast<std::size_t>(which.first[f])];
  // (a Surface_mesh is written and read back in its order of faces)
  if(!symmetries.empty())
    for(Mesh::Face_index f : symmetries.front().region())
      if(which.first[f] != 0) {
        std::cerr << "a face of the first region was not written as such" << std::endl;
        return 1;
      }
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    std::cout << "symmetry " << k << " (" << SD::to_string(symmetries[k].kind()) << "): " << faces_of[k]
              << " faces of its region or image\n";
  return 0;
}
