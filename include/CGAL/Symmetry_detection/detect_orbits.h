// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H
#define CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H

#include <CGAL/Symmetry_detection/Orbit.h>
#include <CGAL/Symmetry_detection/Orbit_ransac.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/internal/orbit_lattice.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>
#include <CGAL/Symmetry_detection/internal/progress.h>

#include <CGAL/Default.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

// The orbits among `symmetries`, by decreasing votes, as detect_orbits()
// documents it; `statistics` are those of their detection.
// Once `progress` says the work is cancelled (asked before each search and
// each fit), no orbit.
template <class OrbitRansac, class LieAlgebraMap, class Metric>
std::vector<Orbit_record> find_orbits(const std::vector<Symmetry_record>& symmetries,
                                      const Detection_statistics& statistics, const LieAlgebraMap& lie,
                                      const Metric& metric, unsigned int seed, Progress& progress)
{
  static_assert(LieAlgebraMap::is_orbit_linear,
                "detect_orbits: the LieAlgebraMap must be linear along orbits (the powers of a transformation on a "
                "line through the origin: Sim3_log_map, not Euler_angle_map)");
  Orbit_fitter<LieAlgebraMap> fitter(symmetries, statistics.normalization, statistics.scale, statistics.tolerance, lie);
  if(fitter.candidates().empty())
    return std::vector<Orbit_record>();
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(statistics.kernel_size > 0,
      "detect_orbits: the symmetries have no detection (no kernel size: use those of detect_symmetries())");
  const double sigma = statistics.kernel_size;
  // one RANSAC per kind of symmetry: a translation is near every line of
  // rotations at a small coefficient (a tiny rotation about a far axis), so
  // kinds must not mix; only translations make lattices (k = 2, 3)
  std::vector<Orbit_record> orbits;
  // (rotations and screws go together: a rotation refined on a coarse mesh
  // may slide a little along its axis, and the fit decides which it is)
  const Symmetry_kind kinds[] = {Symmetry_kind::rotation, Symmetry_kind::translation, Symmetry_kind::similarity};
  for(std::size_t k = 0; k < 3; ++k) {
    const Symmetry_kind kind = kinds[k];
    if(!progress(k / 3.))
      return std::vector<Orbit_record>();
    std::vector<std::size_t> group;
    typedef OrbitRansac Ransac;
    std::vector<typename Ransac::Log_vector> logs;
    std::vector<double> weights;
    for(std::size_t i = 0; i < fitter.candidates().size(); ++i)
      if(orbit_group(symmetries[fitter.candidates()[i]].kind) == kind) {
        group.push_back(i);
        logs.push_back(fitter.logs()[i]);
        weights.push_back(fitter.weights()[i]);
      }
    const Ransac ransac(metric, 9. * sigma * sigma, kind == Symmetry_kind::translation ? 3 : 1, seed);
    std::vector<typename Ransac::Subspace> subspaces;
    ransac.detect(logs, weights, std::back_inserter(subspaces));
    for(auto& subspace : subspaces) {
      if(!progress((k + 0.5) / 3.))
        return std::vector<Orbit_record>();
      for(std::size_t& i : subspace.inliers)
        i = group[i];
      Orbit_record orbit;
      if(fitter.fit(subspace.basis, subspace.inliers, subspace.coefficients, metric, 9. * sigma * sigma, orbit))
        orbits.push_back(std::move(orbit));
    }
  }
  if(!progress.report(1.))
    return std::vector<Orbit_record>();
  std::stable_sort(orbits.begin(), orbits.end(),
                   [](const Orbit_record& a, const Orbit_record& b) { return a.votes > b.votes; });
  return orbits;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

finds the orbits among the symmetries of one detection: sets of symmetries that are the
powers, or integer combinations, of one to three commuting generators
(Shi et al. 2016, Sec. 5.2 and 6.6).

The orientation-preserving symmetries are mapped to the transformation
domain, in the normalised coordinates of the detection (`Detection_statistics::normalization`), where
an orbit is a linear subspace; `Orbit_ransac` partitions them into subspaces,
one kind of symmetry at a time (rotations and screws, translations,
similarities: a translation is close to any line of rotations at a small
coefficient, as a tiny rotation about a far axis, so kinds must not mix),
with inliers within three kernel sizes (`Detection_statistics::kernel_size`, the
clustering's automatic calibration), each symmetry weighted by its votes.
Each subspace is then fitted with a lattice:
- a line of rotations about one axis: the order \f$ n \f$ is the smallest
  (up to 90) for which every member's angle is a multiple of
  \f$ 2\pi / n \f$ (within 1.5 degrees, or 15% of the step), at least a
  third of the distinct multiples being present; then the generator is the
  rotation by \f$ 2\pi / n \f$ about the least-squares axis. With no such
  \f$ n \f$ and at least three members, the orbit is continuous (a surface
  of revolution);
- a line of translations, screws or similarities: the fundamental step is
  the longest one of which every member is an integer multiple (within 12%
  of the step; at least two distinct multiples), refined by least squares;
  three or more members with no lattice make a continuous orbit; the order
  (instances) is \f$ \alpha / \beta \f$ of the least-squares line
  \f$ a = \alpha - \beta m \f$ through the members' multiples \f$ m \f$
  and region areas \f$ a \f$ (\f$ G^m \f$ maps all but \f$ m \f$ of the
  \f$ n \f$ instances), at least one more than the largest multiple; for
  similarities (a spiral), whose instances' areas grow by
  \f$ q = w^2 \f$ per step, the median over the members of the \f$ n \f$
  for which \f$ G^m \f$ maps \f$ (q^{n-m} - 1) / (q^n - 1) \f$ of the
  area (\f$ q^m \f$ times that when it shrinks), at least one more than
  the largest multiple;
- a plane or space of translations: the shortest independent members span
  the lattice (Gauss-reduced, refined by least squares), and the members
  that are integer combinations of them are kept (at least k + 1); the
  order is the product of the instances along each generator, found as for
  a line from the members that step along that generator alone.

The powers of a discrete generator then also claim the symmetries that are
off the line only because the logarithm wraps at \f$ \pi \f$ (a helix of
copies). A single rotation of order 2 is no orbit.

\tparam OrbitRansac a model of `OrbitRansac` whose metric is that of `parameters::metric`; `CGAL::Default`
(the default) is `Orbit_ransac<Symmetry_traits_3<>, Metric>`
\tparam GeomTraits the kernel of the symmetries
\tparam FaceDescriptor the elements of their regions
\tparam OutputIterator an output iterator accepting `Orbit<GeomTraits>`

\param symmetries the output of one `detect_symmetries()` (and possibly `find_symmetry_group()`), in its order
\param out where the orbits go, by decreasing votes; `Orbit::members()` index `symmetries`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{random_seed}
  \cgalParamDescription{seed of the RANSAC hypotheses (used only when they are too many to try all)}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{parameters::lie_algebra_map}
  \cgalParamDescription{the domain the orbits are linear subspaces of}
  \cgalParamType{a model of `LieAlgebraMap` whose `is_orbit_linear` is `true` (checked at compile time)}
  \cgalParamDefault{`Sim3_log_map<>`}
\cgalParamNEnd
\cgalParamNBegin{parameters::metric}
  \cgalParamDescription{the distance of the RANSAC and of the fit}
  \cgalParamType{a model of `AdjointInvariantMetric`}
  \cgalParamDefault{`Adjoint_invariant_metric<>(1\, 1\, 1\, 0.02)`}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1] before each kind's search and each fit (at most every 20 ms) and at the end; returning `false` cancels: no orbit is written\, within one search of one kind (the RANSAC of `OrbitRansac`)}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre the symmetries come from one detection (they share its `Symmetry::detection()`).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class OrbitRansac = CGAL::Default, class GeomTraits, class FaceDescriptor, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator detect_orbits(const std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries, OutputIterator out,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  if(symmetries.empty())
    return out;
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  for(const auto& s : symmetries)
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(
        internal::Symmetry_access::detection(s) == internal::Symmetry_access::detection(symmetries.front()),
        "detect_orbits: the symmetries come from different detections");
  typedef internal::Pluggable<NamedParameters> Pluggable;
  typedef typename CGAL::Default::Get<OrbitRansac, Orbit_ransac<Symmetry_traits_3<>, typename Pluggable::Metric> >::type
      Ransac;
  internal::Progress progress = internal::Progress::of(np);
  std::vector<internal::Orbit_record> orbits =
      internal::find_orbits<Ransac>(internal::records_of(symmetries), symmetries.front().detection(),
                                    Pluggable::lie_algebra_map(np), Pluggable::metric(np), seed, progress);
  for(internal::Orbit_record& o : orbits)
    *out++ = Orbit<GeomTraits>(std::move(o));
  return out;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H
