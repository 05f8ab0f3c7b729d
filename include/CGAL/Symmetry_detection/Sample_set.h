// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SAMPLE_SET_H
#define CGAL_SYMMETRY_DETECTION_SAMPLE_SET_H

#include <Eigen/Core>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief A surface sample with its local frame: the output of `sample_surface()`.

`(d_max, d_min, normal)` is a direct orthonormal frame, defined up to the
signs of `d_max` and `d_min` (both choices are tried when pairing).
Curvatures are signed, with `k_max >= k_min`, as in CGAL's Monge form
\f$ z = (k_{max} x^2 + k_{min} y^2)/2 \f$ along `normal`, which agrees with the
orientation of the face the sample lies on: a sphere of radius \f$ r \f$
with outward normals has \f$ k = -1/r \f$.
*/
struct Sample
{
  Eigen::Vector3d point;  ///< position
  Eigen::Vector3d normal; ///< unit normal of the fitted jet, oriented as the face
  Eigen::Vector3d d_max;  ///< unit direction of maximal curvature
  Eigen::Vector3d d_min;  ///< unit direction of minimal curvature
  double k_max = 0;       ///< maximal principal curvature
  double k_min = 0;       ///< minimal principal curvature
  std::size_t face = 0;   ///< index of the face (or point) the sample comes from
  /// What fixes the frame of a sample at a corner of sharp edges, where flat
  /// parts meet (see `sample_surface()`): `d_max` is then one of the edges,
  /// projected normal to `normal`, which the corner's sharp edges fix
  /// (oriented as its faces), and the curvatures are 0. Corner samples pair with corner
  /// samples only, and these are their signature.
  struct Corner
  {
    std::size_t sharp_edges = 0; ///< sharp edges at the corner; 0 for a sample of the smooth surface
    double edge_angle = 0;       ///< angle between the edge and `normal` (radians)
    double cone_angle = 0;       ///< sum of the angles of the faces at the corner (radians)
  };
  Corner corner; ///< the corner's signature, if the sample is at one
  /// whether the sample is at a corner of sharp edges
  bool is_corner() const { return corner.sharp_edges > 0; }
};

/*!
\ingroup PkgSymmetryDetectionRef

\brief The samples kept after pruning, and what is known of the input's size.
*/
struct Sample_set
{
  std::vector<Sample> samples;     ///< kept samples, in drawing order, then the corner samples
  std::size_t corners = 0;         ///< corner samples (the last ones of `samples`)
  std::size_t drawn = 0;           ///< samples drawn before pruning
  std::size_t pruned_umbilic = 0;  ///< pruned because \f$ |k_{min}/k_{max}| \f$ exceeded the umbilic ratio
  std::size_t pruned_flat = 0;     ///< pruned because both curvatures are negligible
  std::size_t pruned_degenerate = 0; ///< pruned because the jet fit was ill conditioned or non-finite
  double area = 0;                 ///< total surface area
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); ///< area centroid of the surface
  /// RMS distance of the surface to its centroid: the input's length scale,
  /// invariant under rigid motions and proportional to a uniform scaling.
  double scale = 0;
  /// What the jet fits measured of the input's noise, and the neighbourhood
  /// they used to withstand it (see `sample_surface()`).
  struct Noise
  {
    /// RMS distance of the surface to smooth quadrics fitted on the smallest
    /// neighbourhoods (input units): the noise level, or the tessellation's
    /// deviation on a clean mesh; 0 for points that fill a volume rather than
    /// lie near a surface (their spread is no noise)
    double level = 0;
    /// median standard error that the noise gives the fitted curvatures (1 / input units)
    double curvature_error = 0;
    /// nearest support points in each jet fit
    std::size_t number_of_neighbors = 0;
  };
  Noise noise; ///< the input's noise
  /// a denser sampling of the surface, drawn like the samples (the support of the jet
  /// fits), kept to measure how well a transformation maps patches onto the surface;
  /// each position once
  std::vector<Eigen::Vector3d> support;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SAMPLE_SET_H
