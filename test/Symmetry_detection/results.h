// The tests' view of the package's results: the public types on the tests'
// kernel and mesh, and their geometry as Eigen vectors for the checks.
#ifndef CGAL_SYMMETRY_DETECTION_TEST_RESULTS_H
#define CGAL_SYMMETRY_DETECTION_TEST_RESULTS_H

#include "scenes.h"

#include <CGAL/Symmetry_detection/Orbit.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/Symmetry_group.h>

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace sd_test {

typedef CGAL::Symmetry_detection::Symmetry<K, Mesh::Face_index> Symmetry; // on a mesh
typedef CGAL::Symmetry_detection::Symmetry<K, std::size_t> Point_symmetry; // on a vector of points
typedef CGAL::Symmetry_detection::Orbit<K> Orbit;
typedef CGAL::Symmetry_detection::Symmetry_group<K> Symmetry_group;

// the symmetries detect_symmetries() gives on an input: a mesh, or a vector of points
template <class Input>
struct Symmetry_of
{
  typedef Symmetry type;
};
template <class Point, class Allocator>
struct Symmetry_of<std::vector<Point, Allocator> >
{
  typedef Point_symmetry type;
};

inline Eigen::Vector3d eigen(const K::Vector_3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d eigen(const K::Point_3& p) { return Eigen::Vector3d(p.x(), p.y(), p.z()); }

// (each asks for what the symmetry or orbit has: a plane, an axis)
template <class S>
Eigen::Vector3d plane_normal(const S& s)
{
  return eigen(s.plane()->orthogonal_vector()).normalized();
}
template <class S>
Eigen::Vector3d plane_point(const S& s)
{
  return eigen(s.plane()->projection(CGAL::ORIGIN));
}
template <class S>
Eigen::Vector3d axis_direction(const S& s)
{
  return eigen(s.axis()->to_vector()).normalized();
}
template <class S>
Eigen::Vector3d axis_point(const S& s)
{
  return eigen(s.axis()->point());
}
inline Eigen::Vector3d step(const Orbit& o) { return eigen(o.step()); }

// the region as positions in the input's order of faces (points)
template <class S>
std::vector<std::size_t> region_indices(const S& s)
{
  return std::vector<std::size_t>(s.region().begin(), s.region().end());
}

} // namespace sd_test

#endif // CGAL_SYMMETRY_DETECTION_TEST_RESULTS_H
