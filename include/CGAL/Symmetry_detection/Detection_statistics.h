// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_DETECTION_STATISTICS_H
#define CGAL_SYMMETRY_DETECTION_DETECTION_STATISTICS_H

#include <Eigen/Core>

#include <cstddef>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief What `detect_symmetries()` measured on the way, for reports.
*/
struct Detection_statistics
{
  std::size_t samples = 0;         ///< samples kept after pruning, corner samples included
  std::size_t corner_samples = 0;  ///< samples at corners of sharp edges (`Sample_set::corners`)
  std::size_t pairs = 0;           ///< frame alignments tried
  /// of those, the alignments left untried by `parameters::maximum_number_of_votes` (`Transformation_cloud::pairs_thinned`)
  std::size_t pairs_thinned = 0;
  std::size_t transformations = 0; ///< votes in the cloud
  std::size_t clusters = 0;        ///< modes found by mean shift
  double kernel_size = 0;          ///< mean-shift \f$ \sigma \f$ (normalised units)
  double scale = 0;                ///< the input's invariant length scale
  double noise_level = 0;          ///< the input's noise level (`Sample_set::Noise::level`, input units)
  std::size_t number_of_neighbors = 0; ///< points in each jet fit (`Sample_set::Noise::number_of_neighbors`)
  double tolerance = 0;            ///< distance to the surface within which a point counts as mapped (input units)
  /// whether the noise accounts for much of the tolerance (`parameters::noise_tolerance_factor`): the
  /// extraction and the group stage then measure on the denoised surface, and true symmetries share an error floor
  bool noise_sets_tolerance = false;
  double bbox_diagonal = 0;        ///< diagonal of the input's bounding box
  double timings_ms[4] = {0, 0, 0, 0}; ///< sampling, pairing, clustering, extraction
  /// the reference reflection of the mirrored copy (`Transformation_cloud::mirror`): the
  /// `Symmetry::log_vector()` of an orientation-reversing symmetry is that of `reference_reflection * matrix`
  Eigen::Matrix4d reference_reflection = Eigen::Matrix4d::Identity();
  /// the similarity to the normalised coordinates the votes live in
  /// (`Transformation_cloud::normalization`): centroid at the origin, invariant scale 1
  Eigen::Matrix4d normalization = Eigen::Matrix4d::Identity();
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_DETECTION_STATISTICS_H
