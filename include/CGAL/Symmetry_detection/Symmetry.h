// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SYMMETRY_H
#define CGAL_SYMMETRY_DETECTION_SYMMETRY_H

#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Symmetry_kind.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/internal/symmetry_record.h>

#include <Eigen/Core>

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {
struct Symmetry_access;

// What a symmetry made by no detection (default-constructed) remembers:
// one shared set of empty statistics.
inline const std::shared_ptr<const Detection_statistics>& no_detection()
{
  static const std::shared_ptr<const Detection_statistics> none = std::make_shared<const Detection_statistics>();
  return none;
}
} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

\brief A detected symmetry: a transformation that maps a region of the input
onto another part of it, in the input's own units and the kernel's types.

Objects of this class are made by `detect_symmetries()` and
`find_symmetry_group()`; each remembers what its detection measured
(`detection()`), which `detect_orbits()` reads.

\tparam GeomTraits a model of `Kernel`: the kernel of the input's points
\tparam FaceDescriptor what a region is made of: the face descriptor of a
mesh, `CGAL::Point_set_3::Index` for a `CGAL::Point_set_3`, and
`std::size_t` (positions in the range) for another point range
*/
template <class GeomTraits, class FaceDescriptor>
class Symmetry
{
public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;        ///< the kernel
  typedef FaceDescriptor Face_descriptor; ///< an element of a region (a face, or a point)
  typedef typename GeomTraits::Point_3 Point_3;   ///< point type
  typedef typename GeomTraits::Vector_3 Vector_3; ///< vector type
  typedef typename GeomTraits::Plane_3 Plane_3;   ///< plane type
  typedef typename GeomTraits::Line_3 Line_3;     ///< line type
  typedef typename GeomTraits::Aff_transformation_3 Aff_transformation_3; ///< transformation type
  typedef Eigen::Matrix4d Matrix_4;               ///< a homogeneous 4x4 matrix (acting on column vectors)
  typedef Eigen::Matrix<double, 7, 1> Log_vector; ///< a point \f$ (\omega, u, s) \f$ of the Lie algebra sim(3)
  /// @}

  /// \name Transformation
  /// @{

  /// its kind
  Symmetry_kind kind() const { return m_record.kind; }
  /// the transformation: a point \f$ p \f$ of the region maps to \f$ q = A(p) \f$ on the surface
  Aff_transformation_3 transformation() const { return Traits::to_aff_transformation(m_record.matrix); }
  /// the transformation as a 4x4 matrix acting on homogeneous points: \f$ q = A\,[p; 1] \f$
  const Matrix_4& matrix() const { return m_record.matrix; }
  /// the log-vector \f$ (\omega, u, s) \f$ of `matrix()` (`Sim3_log_map`), in the input's units; for an
  /// orientation-reversing symmetry, that of `reference_reflection() * matrix()`
  const Log_vector& log_vector() const { return m_record.log; }
  /// the reflection whose product with an orientation-reversing `matrix()` is the one `log_vector()` is taken of
  /// (the mirror of the detection's mirrored copy, `Transformation_cloud::mirror`)
  const Matrix_4& reference_reflection() const { return detection().reference_reflection; }
  /// its uniform scale (1 for a rigid motion)
  double scale() const { return m_record.scale; }
  /// the rotation angle in radians, in \f$ [0, \pi] \f$ (0 for translations and reflections)
  double angle() const { return m_record.angle; }
  /// the mirror plane of a reflection or glide reflection
  std::optional<Plane_3> plane() const
  {
    if(!m_record.has_plane)
      return std::nullopt;
    return Plane_3(Traits::to_point(m_record.plane_point), Traits::to_vector(m_record.plane_normal));
  }
  /// the axis of a rotation, screw, rotoreflection (or similarity with a rotation), oriented by its unit direction
  std::optional<Line_3> axis() const
  {
    if(!m_record.has_axis)
      return std::nullopt;
    return Line_3(Traits::to_point(m_record.axis_point), Traits::to_vector(m_record.axis_direction));
  }
  /// translations: the vector; screws and glide reflections: the translation along the axis or the
  /// plane; the null vector otherwise
  Vector_3 translation() const
  {
    return Traits::to_vector(m_record.kind == Symmetry_kind::point_reflection ? Eigen::Vector3d::Zero()
                                                                              : m_record.vector);
  }
  /// the centre of a point reflection
  std::optional<Point_3> center() const
  {
    if(m_record.kind != Symmetry_kind::point_reflection)
      return std::nullopt;
    return Traits::to_point(m_record.vector);
  }
  /// @}

  /// \name Support
  /// @{

  /// votes of its cluster (both orientations; 0 if `is_composed()`)
  std::size_t votes() const { return m_record.votes; }
  /// the faces (points) where it holds: those it maps onto the surface within the detection's tolerance
  const std::vector<Face_descriptor>& region() const { return m_region; }
  /// the area of the region (of the points' disks, for a point set)
  double region_area() const { return m_record.region_area; }
  /// the region's area over the total area
  double area_ratio() const { return m_record.area_rel; }
  /// RMS distance from the mapped region to the surface, in the input's units (to the denoised
  /// surface where the noise sets the tolerance, \ref SD_noise)
  double rms_error() const { return m_record.rms_error; }
  /// `rms_error()` over the diagonal of the input's bounding box
  double rms_error_ratio() const { return m_record.rms_error_rel; }
  /// whether a product of other symmetries found it, not the votes (`detect_symmetries()`, through
  /// the parts they share; `find_symmetry_group()`, also from a principal axis of the inertia)
  bool is_composed() const { return m_record.composed; }
  /// what its detection measured (`detect_symmetries()`'s statistics)
  const Detection_statistics& detection() const { return *m_detection; }
  /// @}

private:
  typedef Symmetry_traits_3<GeomTraits> Traits;
  friend struct internal::Symmetry_access;

  internal::Symmetry_record m_record;
  std::vector<Face_descriptor> m_region;
  std::shared_ptr<const Detection_statistics> m_detection = internal::no_detection();
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// What the stages read of, and write into, a public Symmetry.
struct Symmetry_access
{
  template <class K, class F>
  static const Symmetry_record& record(const Symmetry<K, F>& s)
  {
    return s.m_record;
  }
  template <class K, class F>
  static const std::shared_ptr<const Detection_statistics>& detection(const Symmetry<K, F>& s)
  {
    return s.m_detection;
  }
  // `element(i)` is the descriptor of the i-th face (point) of the input
  template <class K, class F, class ElementOf>
  static Symmetry<K, F> make(Symmetry_record&& record, const ElementOf& element,
                             const std::shared_ptr<const Detection_statistics>& detection)
  {
    Symmetry<K, F> s;
    s.m_region.reserve(record.region_faces.size());
    for(std::size_t i : record.region_faces)
      s.m_region.push_back(element(i));
    s.m_record = std::move(record);
    s.m_record.region_faces = std::vector<std::size_t>(); // (the descriptors stand for them)
    s.m_detection = detection;
    return s;
  }
};

// The records of `symmetries`, in their order.
template <class K, class F>
std::vector<Symmetry_record> records_of(const std::vector<Symmetry<K, F> >& symmetries)
{
  std::vector<Symmetry_record> records;
  records.reserve(symmetries.size());
  for(const Symmetry<K, F>& s : symmetries)
    records.push_back(Symmetry_access::record(s));
  return records;
}

} // namespace internal
/// \endcond

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SYMMETRY_H
