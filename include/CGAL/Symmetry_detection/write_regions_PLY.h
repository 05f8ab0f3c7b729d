// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H
#define CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H

#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/sample_surface.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/centroid.h>
#include <CGAL/property_map.h>

#include <boost/iterator/function_output_iterator.hpp>
#include <boost/graph/graph_traits.hpp>

#include <cmath>
#include <cstdint>
#include <iostream>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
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

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

writes the triangle mesh `mesh` as a binary PLY file to `os`, each face
coloured by the first of `symmetries` whose region holds it, and the faces
its transformation maps that region onto (its image) in a lighter shade of
the same colour; the other faces are grey. Each face also carries the
integer property `symmetry`: the index in `symmetries` of the symmetry whose
region (or, if none, image) holds it, or \f$ -1 \f$. MeshLab and CGAL's
readers open it (`CGAL::IO::read_PLY()` from a stream in binary mode into a
`Surface_mesh` gives the properties `f:color` and `f:symmetry`).

The image of a region is found with an AABB tree of `mesh`: the face
nearest to the image of each region face's centroid.

\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles
\tparam GeomTraits, FaceDescriptor those of the symmetries: `detect_symmetries()` on `mesh`

\param os the output stream, opened in binary mode
\param mesh the input of `detect_symmetries()`
\param symmetries its output (or a part of it), in its order
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{vertex_point_map}
  \cgalParamDescription{the points of `mesh`}
  \cgalParamType{a readable property map whose value type is `GeomTraits::Point_3`}
  \cgalParamDefault{`get(CGAL::vertex_point\, mesh)`}
\cgalParamNEnd
\cgalNamedParamsEnd

\returns whether the writing succeeded
*/
template <class PolygonMesh, class GeomTraits, class FaceDescriptor,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
bool write_regions_PLY(std::ostream& os, const PolygonMesh& mesh,
                       const std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Surface_mesh<Point_3> Out_mesh;
  typedef typename boost::graph_traits<PolygonMesh>::face_descriptor face_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  static_assert(std::is_same<face_descriptor, FaceDescriptor>::value,
                "write_regions_PLY: the symmetries must be those of this mesh type");
  // a Surface_mesh copy, whose PLY writer writes its face properties
  Out_mesh out;
  auto face_of = get(CGAL::dynamic_face_property_t<typename Out_mesh::Face_index>(), mesh);
  CGAL::copy_face_graph(mesh, out,
                        CGAL::parameters::vertex_point_map(vpm).face_to_face_output_iterator(
                            boost::make_function_output_iterator([&](const auto& pair) { put(face_of, pair.first, pair.second); })));
  auto color = out.template add_property_map<typename Out_mesh::Face_index, CGAL::IO::Color>(
                      "f:color", CGAL::IO::Color(180, 180, 180)).first;
  auto index = out.template add_property_map<typename Out_mesh::Face_index, std::int32_t>("f:symmetry", -1).first;
  std::vector<char> in_region(num_faces(out), 0);

  typedef CGAL::AABB_face_graph_triangle_primitive<Out_mesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<GeomTraits, Primitive> > Tree;
  const Tree tree(faces(out).first, faces(out).second, out);
  auto centroid = [&](typename Out_mesh::Face_index f) {
    const auto h = out.halfedge(f);
    return CGAL::centroid(out.point(out.source(h)), out.point(out.target(h)), out.point(out.target(out.next(h))));
  };
  // regions first (the first symmetry that holds a face colours it), then images
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    for(const FaceDescriptor& f : symmetries[k].region()) {
      const auto g = get(face_of, f);
      if(in_region[g])
        continue;
      in_region[g] = 1;
      put(color, g, internal::region_color(k, false));
      put(index, g, static_cast<std::int32_t>(k));
    }
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    const typename GeomTraits::Aff_transformation_3 A = symmetries[k].transformation();
    for(const FaceDescriptor& f : symmetries[k].region()) {
      const auto g = tree.closest_point_and_primitive(A.transform(centroid(get(face_of, f)))).second;
      if(in_region[g] || get(index, g) >= 0)
        continue;
      put(color, g, internal::region_color(k, true));
      put(index, g, static_cast<std::int32_t>(k));
    }
  }
  CGAL::IO::set_binary_mode(os); // (a stream's mode, not use_binary_mode, decides)
  return CGAL::IO::write_PLY(os, out);
}

/*!
\ingroup PkgSymmetryDetectionRef

writes a point set with oriented normals as a binary PLY file to `os`:
its points and normals, each point coloured as `write_regions_PLY()` for a
mesh colours faces (the first symmetry whose region holds it; its image, the
point nearest to the image of a region point, lighter), with the integer
property `symmetry`. `CGAL::IO::read_PLY()` reads it into a
`CGAL::Point_set_3` (`red`, `green`, `blue`, `symmetry`).

\tparam PointRange a model of `ConstRange`, the input of `detect_symmetries()`
\tparam GeomTraits, Index those of the symmetries

\param os the output stream, opened in binary mode
\param points the input of `detect_symmetries()`
\param symmetries its output (or a part of it), in its order
\param np `point_map` and `normal_map`, as for `detect_symmetries()`

\returns whether the writing succeeded
*/
template <class PointRange, class GeomTraits, class Index,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
bool write_regions_PLY(std::ostream& os, const PointRange& points,
                       const std::vector<Symmetry<GeomTraits, Index> >& symmetries,
                       const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef CGAL::Point_set_3<Point_3, Vector_3> Out_set;
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> Helper;
  const auto point_map = Helper::get_const_point_map(points, np);
  const auto normal_map = Helper::get_normal_map(points, np);
  Out_set out(true);
  for(const auto& x : points) {
    const auto& p = get(point_map, x);
    const auto& n = get(normal_map, x);
    out.insert(Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())),
               Vector_3(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())));
  }
  auto red = out.template add_property_map<unsigned char>("red", 180).first;
  auto green = out.template add_property_map<unsigned char>("green", 180).first;
  auto blue = out.template add_property_map<unsigned char>("blue", 180).first;
  auto index = out.template add_property_map<std::int32_t>("symmetry", -1).first;
  const std::vector<typename Out_set::Index> element(out.begin(), out.end());
  // (an element of a region is its position in the range, or a Point_set_3::Index of it)
  auto position = [&](const Index& e) { return static_cast<std::size_t>(e); };
  std::vector<char> in_region(out.size(), 0);
  auto paint = [&](std::size_t i, std::size_t k, bool light) {
    const CGAL::IO::Color c = internal::region_color(k, light);
    put(red, element[i], c.red());
    put(green, element[i], c.green());
    put(blue, element[i], c.blue());
    put(index, element[i], static_cast<std::int32_t>(k));
  };
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    for(const Index& e : symmetries[k].region()) {
      const std::size_t i = position(e);
      if(!in_region[i]) {
        in_region[i] = 1;
        paint(i, k, false);
      }
    }
  typedef CGAL::Search_traits_3<GeomTraits> Base_traits;
  typedef CGAL::Search_traits_adapter<typename Out_set::Index, typename Out_set::Point_map, Base_traits> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typename Search::Tree tree(out.begin(), out.end(), typename Search::Splitter(), Traits(out.point_map()));
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    const typename GeomTraits::Aff_transformation_3 A = symmetries[k].transformation();
    for(const Index& e : symmetries[k].region()) {
      const Search search(tree, A.transform(out.point(element[position(e)])), 1, 0, true,
                          typename Search::Distance(out.point_map()));
      const std::size_t i = static_cast<std::size_t>(search.begin()->first);
      if(!in_region[i] && get(index, element[i]) < 0)
        paint(i, k, true);
    }
  }
  CGAL::IO::set_binary_mode(os); // (a stream's mode, not use_binary_mode, decides)
  return CGAL::IO::write_PLY(os, out);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H
