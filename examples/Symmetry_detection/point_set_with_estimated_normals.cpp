// The symmetries of a point set without normals: normals estimated by jet
// fitting (those of the file, if any, are replaced) and oriented, then a
// CGAL::Point_set_3 goes in as it is (its own point and normal maps), and
// the regions come back as its indices.
//
//   point_set_with_estimated_normals [points.xyz]
//   (default: the vertices of CGAL's meshes/turbine.off, a surface of revolution with blades)

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/jet_estimate_normals.h>

#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/orient_normals.h>

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Point_set_3<K::Point_3> Point_set;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : CGAL::data_file_path("meshes/turbine.off");
  Point_set points;
  if(!CGAL::IO::read_point_set(file, points) || points.empty()) {
    std::cerr << "cannot read points from " << file << std::endl;
    return 1;
  }
  // unoriented normals from 18 neighbours, then oriented per connected part
  points.add_normal_map();
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(points, 18);
  points.remove(SD::orient_normals_per_component<CGAL::Parallel_if_available_tag>(points, 18), points.end());
  points.collect_garbage();

  std::vector<SD::Symmetry<K, Point_set::Index> > symmetries;
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(points, std::back_inserter(symmetries));

  std::cout << points.size() << " points, " << symmetries.size() << " symmetries\n";
  for(const auto& s : symmetries) {
    std::cout << SD::to_string(s.kind()) << " on " << s.region().size() << " points (" << 100 * s.area_ratio()
              << "%), RMS error " << s.rms_error();
    if(const auto axis = s.axis())
      std::cout << ", " << s.angle() * 180 / CGAL_PI << " degrees about " << *axis;
    if(const auto plane = s.plane())
      std::cout << ", plane " << *plane;
    std::cout << "\n";
  }
  return 0;
}
