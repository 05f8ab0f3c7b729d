// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H
#define CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H

#include <CGAL/Symmetry_detection/Orbit.h>
#include <CGAL/Symmetry_detection/Orbit_ransac.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/internal/orbit_lattice.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <algorithm>
#include <iterator>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

finds the orbits among detected symmetries: sets of symmetries that are the
powers, or integer combinations, of one to three commuting generators
(Shi et al. 2016, Sec. 5.2 and 6.6).

The orientation-preserving symmetries are mapped to the transformation
domain, in the normalised coordinates of the detection (`statistics`), where
an orbit is a linear subspace; `Orbit_ransac` partitions them into subspaces,
one kind of symmetry at a time (rotations and screws, translations,
similarities: a translation is close to any line of rotations at a small
coefficient, as a tiny rotation about a far axis, so kinds must not mix),
with inliers within three kernel sizes (`statistics.kernel_size`, the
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
  \f$ n \f$ instances), at least one more than the largest multiple;
- a plane or space of translations: the shortest independent members span
  the lattice (Gauss-reduced, refined by least squares), and the members
  that are integer combinations of them are kept (at least k + 1); the
  order is the product of the instances along each generator, found as for
  a line from the members that step along that generator alone.

The powers of a discrete generator then also claim the symmetries that are
off the line only because the logarithm wraps at \f$ \pi \f$ (a helix of
copies). A single rotation of order 2 is no orbit.

\tparam OutputIterator an output iterator accepting `Orbit`

\param symmetries the output of `detect_symmetries()`, in its order
\param statistics what `detect_symmetries()` measured (its normalisation and kernel size)
\param out where the orbits go, by decreasing votes; `Orbit::members` index `symmetries`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParam{`random_seed`, seed of the RANSAC hypotheses (used only when they are too many to try all), `unsigned int`, 0}
\cgalNamedParamsEnd

\pre if there are symmetries, `statistics` are those of their detection (a
positive kernel size).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class OutputIterator, class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator find_orbits(const std::vector<Symmetry>& symmetries, const Detection_statistics& statistics,
                           OutputIterator out, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  internal::Orbit_fitter fitter(symmetries, statistics.normalization, statistics.tolerance);
  if(fitter.candidates().empty())
    return out;
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(statistics.kernel_size > 0,
      "find_orbits: the statistics have no kernel size (use those of detect_symmetries())");
  const double sigma = statistics.kernel_size;
  const Adjoint_invariant_metric<> metric(1., 1., parameters::defaults::clustering_gamma, parameters::defaults::clustering_epsilon);
  // one RANSAC per kind of symmetry: a translation is near every line of
  // rotations at a small coefficient (a tiny rotation about a far axis), so
  // kinds must not mix; only translations make lattices (k = 2, 3)
  std::vector<Orbit> orbits;
  // (rotations and screws go together: a rotation refined on a coarse mesh
  // may slide a little along its axis, and the fit decides which it is)
  const Symmetry_kind kinds[] = {Symmetry_kind::rotation, Symmetry_kind::translation, Symmetry_kind::similarity};
  for(Symmetry_kind kind : kinds) {
    std::vector<std::size_t> group;
    std::vector<typename Orbit_ransac<>::Log_vector> logs;
    std::vector<double> weights;
    for(std::size_t i = 0; i < fitter.candidates().size(); ++i)
      if(internal::orbit_group(symmetries[fitter.candidates()[i]].kind) == kind) {
        group.push_back(i);
        logs.push_back(fitter.logs()[i]);
        weights.push_back(fitter.weights()[i]);
      }
    const Orbit_ransac<> ransac(metric, 9. * sigma * sigma, kind == Symmetry_kind::translation ? 3 : 1, seed);
    std::vector<Orbit_ransac<>::Subspace> subspaces;
    ransac.detect(logs, weights, std::back_inserter(subspaces));
    for(auto& subspace : subspaces) {
      for(std::size_t& i : subspace.inliers)
        i = group[i];
      Orbit orbit;
      if(fitter.fit(subspace.basis, subspace.inliers, subspace.coefficients, metric, 9. * sigma * sigma, orbit))
        orbits.push_back(std::move(orbit));
    }
  }
  std::stable_sort(orbits.begin(), orbits.end(), [](const Orbit& a, const Orbit& b) { return a.votes > b.votes; });
  for(Orbit& o : orbits)
    *out++ = std::move(o);
  return out;
}

/*!
\ingroup PkgSymmetryDetectionRef

detects the orbits of the triangle mesh `mesh`, or of a point set with
oriented normals (a range, with `point_map` and `normal_map` in `np`):
`detect_symmetries()`, then `find_orbits()` on its result.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles, or a point range
\tparam OutputIterator an output iterator accepting `Orbit`

\param mesh the input (mesh or points)
\param out where the orbits go
\param np the named parameters of `detect_symmetries()` and `find_orbits()`
\param symmetries if not null, receives the symmetries that `Orbit::members` index
\param statistics if not null, receives what `detect_symmetries()` measured

\pre the preconditions of `detect_symmetries()`.
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh, class OutputIterator,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
OutputIterator detect_orbits(const PolygonMesh& mesh, OutputIterator out,
                             const NamedParameters& np = CGAL::parameters::default_values(),
                             std::vector<Symmetry>* symmetries = nullptr, Detection_statistics* statistics = nullptr)
{
  std::vector<Symmetry> found;
  Detection_statistics stats;
  detect_symmetries<ConcurrencyTag>(mesh, std::back_inserter(found), np, &stats);
  out = find_orbits(found, stats, out, np);
  if(symmetries)
    *symmetries = std::move(found);
  if(statistics)
    *statistics = stats;
  return out;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_DETECT_ORBITS_H
