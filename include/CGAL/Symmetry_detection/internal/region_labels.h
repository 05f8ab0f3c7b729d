// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_REGION_LABELS_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_REGION_LABELS_H

#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/internal/distinct_positions.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/centroid.h>
#include <CGAL/property_map.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <cmath>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The colour of the k-th symmetry's region (its image: `light`): hues
// around the circle by the golden angle, so that neighbours in the list
// differ.
inline CGAL::IO::Color region_color(std::size_t k, bool light)
{
  const double hue = std::fmod(0.61803398875 * static_cast<double>(k), 1.) * 6.;
  const double s = light ? 0.35 : 0.85, v = light ? 1. : 0.85;
  const int sector = static_cast<int>(hue) % 6;
  const double f = hue - std::floor(hue);
  const double p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  const double rgb[6][3] = {{v, t, p}, {q, v, p}, {p, v, t}, {p, q, v}, {t, p, v}, {v, p, q}};
  auto byte = [](double x) { return static_cast<unsigned char>(std::lround(255. * x)); };
  return CGAL::IO::Color(byte(rgb[sector][0]), byte(rgb[sector][1]), byte(rgb[sector][2]));
}

// Which symmetry colours each element (face or point) of the input: the
// first whose region holds it, else the first whose image does (`light`),
// else none (-1). The image of a region element is the element nearest to
// its image, which `nearest(k, e)` returns for symmetry k and region element
// e (both as indices 0..n-1).
struct Region_labels
{
  std::vector<std::int32_t> symmetry;
  std::vector<char> light;
  std::vector<std::vector<std::size_t> > regions; // each symmetry's, as indices

  template <class Nearest>
  void label(std::size_t n, const Nearest& nearest)
  {
    symmetry.assign(n, -1);
    light.assign(n, 0);
    for(std::size_t k = 0; k < regions.size(); ++k)
      for(std::size_t e : regions[k])
        if(symmetry[e] < 0)
          symmetry[e] = static_cast<std::int32_t>(k);
    const std::vector<std::int32_t> in_region = symmetry;
    for(std::size_t k = 0; k < regions.size(); ++k)
      for(std::size_t e : regions[k]) {
        const std::size_t g = nearest(k, e);
        if(in_region[g] < 0 && symmetry[g] < 0) {
          symmetry[g] = static_cast<std::int32_t>(k);
          light[g] = 1;
        }
      }
  }

  CGAL::IO::Color color(std::size_t e) const
  {
    return symmetry[e] < 0 ? CGAL::IO::Color(180, 180, 180)
                           : region_color(static_cast<std::size_t>(symmetry[e]), light[e] != 0);
  }
};

// A mesh's copy as a Surface_mesh of the symmetries' points (whose writers
// and AABB tree take it whatever the input's graph and point map), its faces
// labelled: the image of a region face is the face nearest to the image of
// its centroid.
template <class GeomTraits>
struct Labelled_mesh
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Mesh;
  Mesh mesh;
  Region_labels labels;

  template <class PolygonMesh, class VertexPointMap, class FaceDescriptor>
  Labelled_mesh(const PolygonMesh& input, const VertexPointMap& vpm,
                const std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries)
  {
    static_assert(std::is_same<typename boost::graph_traits<PolygonMesh>::face_descriptor, FaceDescriptor>::value,
                  "the symmetries must be those of this mesh type");
    auto face_of = get(CGAL::dynamic_face_property_t<typename Mesh::Face_index>(), input);
    CGAL::copy_face_graph(input, mesh,
                          CGAL::parameters::vertex_point_map(vpm).face_to_face_output_iterator(
                              boost::make_function_output_iterator(
                                  [&](const auto& pair) { put(face_of, pair.first, pair.second); })));
    for(const auto& s : symmetries) {
      labels.regions.emplace_back();
      for(const FaceDescriptor& f : s.region())
        labels.regions.back().push_back(static_cast<std::size_t>(get(face_of, f)));
    }
    typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
    typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive> > Tree;
    const Tree tree(faces(mesh).first, faces(mesh).second, mesh);
    labels.label(num_faces(mesh), [&](std::size_t k, std::size_t e) {
      const Point_3 image = symmetries[k].transformation().transform(centroid(e));
      return static_cast<std::size_t>(tree.closest_point_and_primitive(image).second);
    });
  }

  Point_3 centroid(std::size_t e) const
  {
    const auto h = mesh.halfedge(typename Mesh::Face_index(static_cast<typename Mesh::size_type>(e)));
    return CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                          mesh.point(mesh.target(mesh.next(h))));
  }
};

// A point set's points, labelled: the image of a region point is the point
// nearest to its image.
template <class GeomTraits>
struct Labelled_points
{
  typedef typename GeomTraits::Point_3 Point_3;
  std::vector<Point_3> points;
  Region_labels labels;

  template <class PointRange, class PointMap, class Index>
  Labelled_points(const PointRange& input, const PointMap& point_map,
                  const std::vector<Symmetry<GeomTraits, Index> >& symmetries)
  {
    for(const auto& x : input) {
      const auto& p = get(point_map, x);
      points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    // (an element of a region is its position in the range, or a Point_set_3::Index of it)
    for(const auto& s : symmetries) {
      labels.regions.emplace_back();
      for(const Index& e : s.region())
        labels.regions.back().push_back(static_cast<std::size_t>(e));
    }
    typedef CGAL::Search_traits_3<GeomTraits> Base_traits;
    typedef typename CGAL::Pointer_property_map<Point_3>::const_type Position_map;
    typedef CGAL::Search_traits_adapter<std::size_t, Position_map, Base_traits> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    if(points.empty())
      return;
    const Position_map position(points.data());
    // (the first of the points at each position: see distinct_positions())
    const std::vector<std::size_t> ids = distinct_positions(points.size(), [&](std::size_t i) {
      return Eigen::Vector3d(CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                             CGAL::to_double(points[i].z()));
    });
    const typename Search::Tree tree(ids.begin(), ids.end(), typename Search::Splitter(), Traits(position));
    labels.label(points.size(), [&](std::size_t k, std::size_t e) {
      const Search search(tree, symmetries[k].transformation().transform(points[e]), 1, 0, true,
                          typename Search::Distance(position));
      return search.begin()->first;
    });
  }
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_REGION_LABELS_H
