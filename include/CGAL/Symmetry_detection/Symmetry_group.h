// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H
#define CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H

#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/internal/group_record.h>

#include <Eigen/Core>

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief The point group of a whole input: its global isometries, closed
under composition (`find_symmetry_group()`), in the kernel's types.

A default-constructed group is `C1`, the group of the identity alone.

\tparam GeomTraits a model of `Kernel`: the kernel of the symmetries' input
*/
template <class GeomTraits>
class Symmetry_group
{
  typedef Symmetry_traits_3<GeomTraits> Traits;

public:
  /// \name Types
  /// @{
  typedef GeomTraits Geom_traits;                                         ///< the kernel
  typedef typename GeomTraits::Point_3 Point_3;                           ///< point type
  typedef typename GeomTraits::Aff_transformation_3 Aff_transformation_3; ///< transformation type
  typedef Eigen::Matrix4d Matrix_4; ///< a homogeneous 4x4 matrix (acting on column vectors)

  /// \brief An element of the group other than the identity.
  class Element
  {
  public:
    /// \cond SKIP_IN_MANUAL
    explicit Element(const internal::Group_record::Element& e) : m_element(e) {}
    /// \endcond
    /// the isometry \f$ x \mapsto c + Q (x - c) \f$ about `Symmetry_group::center()`, in the input's units
    Aff_transformation_3 transformation() const { return Traits::to_aff_transformation(m_element.matrix); }
    /// the same isometry as a 4x4 matrix acting on homogeneous points
    const Matrix_4& matrix() const { return m_element.matrix; }
    /// index of the symmetry that is this element (or its inverse), into the list given to `find_symmetry_group()`
    std::size_t symmetry() const { return m_element.symmetry; }
    /// whether the element is the inverse of that symmetry
    bool is_inverse() const { return m_element.inverse; }

  private:
    internal::Group_record::Element m_element;
  };
  /// @}

  /// \cond SKIP_IN_MANUAL
  Symmetry_group() : Symmetry_group(internal::Group_record()) {}
  explicit Symmetry_group(internal::Group_record record) : m_record(std::move(record))
  {
    for(const internal::Group_record::Element& e : m_record.elements)
      m_elements.emplace_back(e);
  }
  /// \endcond

  /// the Schoenflies symbol: `C1` (no symmetry), `Cs`, `Ci`, `Cn`, `Cnv`, `Cnh`, `S2n`, `Dn`, `Dnh`, `Dnd`,
  /// `T`, `Td`, `Th`, `O`, `Oh`, `I`, `Ih`; for a continuous group `Cinf`, `Cinfv`, `Cinfh`, `Dinf` or `Dinfh`
  const std::string& name() const { return m_record.name; }
  /// the number of elements, the identity included (of the finite part found, if `is_continuous()`)
  std::size_t order() const { return m_record.order; }
  /// whether the principal axis holds for every angle (a surface of revolution)
  bool is_continuous() const { return m_record.continuous; }
  /// the point every element fixes (`C1`: the area centroid, or the origin if nothing was detected)
  Point_3 center() const { return Traits::to_point(m_record.center); }
  /// indices of the symmetries that generate the group, into the list given to `find_symmetry_group()`
  const std::vector<std::size_t>& generators() const { return m_record.generators; }
  /// every element but the identity (if `is_continuous()`, those among the symmetries)
  const std::vector<Element>& elements() const { return m_elements; }

private:
  internal::Group_record m_record;
  std::vector<Element> m_elements;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SYMMETRY_GROUP_H
