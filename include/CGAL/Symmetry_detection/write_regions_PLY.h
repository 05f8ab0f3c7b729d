// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H
#define CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H

#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/region_labels.h>

#include <CGAL/IO/Color.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh/IO/PLY.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstdint>
#include <iostream>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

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
  typedef typename internal::Labelled_mesh<GeomTraits>::Mesh Out_mesh;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  // a Surface_mesh copy, whose PLY writer writes its face properties
  internal::Labelled_mesh<GeomTraits> labelled(mesh, vpm, symmetries);
  Out_mesh& out = labelled.mesh;
  auto color = out.template add_property_map<typename Out_mesh::Face_index, CGAL::IO::Color>("f:color").first;
  auto index = out.template add_property_map<typename Out_mesh::Face_index, std::int32_t>("f:symmetry", -1).first;
  for(typename Out_mesh::Face_index f : faces(out)) {
    put(color, f, labelled.labels.color(f));
    put(index, f, labelled.labels.symmetry[f]);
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
  const auto normal_map = Helper::get_normal_map(points, np);
  const internal::Labelled_points<GeomTraits> labelled(points, Helper::get_const_point_map(points, np), symmetries);
  Out_set out(true);
  std::size_t i = 0;
  for(const auto& x : points) {
    const auto& n = get(normal_map, x);
    out.insert(labelled.points[i++], Vector_3(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z())));
  }
  auto red = out.template add_property_map<unsigned char>("red", 180).first;
  auto green = out.template add_property_map<unsigned char>("green", 180).first;
  auto blue = out.template add_property_map<unsigned char>("blue", 180).first;
  auto index = out.template add_property_map<std::int32_t>("symmetry", -1).first;
  i = 0;
  for(typename Out_set::Index e : out) {
    const CGAL::IO::Color c = labelled.labels.color(i);
    put(red, e, c.red());
    put(green, e, c.green());
    put(blue, e, c.blue());
    put(index, e, labelled.labels.symmetry[i++]);
  }
  CGAL::IO::set_binary_mode(os); // (a stream's mode, not use_binary_mode, decides)
  return CGAL::IO::write_PLY(os, out);
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_WRITE_REGIONS_PLY_H
