// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_ORBIT_RANSAC_H
#define CGAL_SYMMETRY_DETECTION_ORBIT_RANSAC_H

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>
#include <CGAL/Symmetry_detection/internal/random.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <Eigen/Core>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief RANSAC for k-orbits (k = 1, 2, 3) in a set of log-vectors (Shi et al. 2016, Sec. 5.2).

A k-orbit is the set of powers, or integer combinations, of k commuting
transformations; in the transformation domain it lies on the k-dimensional
linear subspace spanned by their log-vectors. A hypothesis is the span of k
of the points whose generators commute; its inliers are the points within
`threshold` of it, culled first by the bound on the rotation and scale parts.
The distance is the metric's, to the nearest point of the subspace; eq. 13
also minimises it over the translation of the frame (`optimise_frame`),
which makes it invariant for points given in any frame, but is ill-conditioned
for noisy translations (a translation with a rotation of 1e-4 rad then only
counts along that rotation's axis). For points in normalised coordinates
(centred and scaled, as the votes of `pair_samples()` are), the rotation
invariance of the metric is what matters and the plain distance is used. The best hypothesis
(largest total weight of inliers; a higher dimension only when it gains at
least two inliers over the best lower one) is refined by least squares and
its inliers removed; this repeats until no point is left, so the result is a
partition of the points and needs no count of orbits. Whether a subspace is a
discrete orbit (a lattice along it), a continuous one or no orbit at all is
decided afterwards (`detect_orbits()`).

When the number of possible hypotheses is at most `maximum_hypotheses`, all are
tried (the result is then independent of the seed).

\tparam Traits a model of `SymmetryTraits`
\tparam MetricType a model of `AdjointInvariantMetric`

\cgalModels `OrbitRansac`
*/
template <class Traits = Symmetry_traits_3<>, class MetricType = Adjoint_invariant_metric<Traits> >
class Orbit_ransac
{
public:
  /// the metric
  typedef MetricType Metric;
  /// `Traits::Log_vector`
  typedef typename Traits::Log_vector Log_vector;
  /// `Traits::Orbit_basis`
  typedef typename Traits::Orbit_basis Orbit_basis;

  /// \brief A detected subspace.
  struct Subspace
  {
    Orbit_basis basis;                        ///< 7 x k, its columns span the subspace
    std::vector<std::size_t> inliers;         ///< indices of its points
    std::vector<Eigen::VectorXd> coefficients; ///< for each inlier, the coefficients of its projection
    double weight = 0;                        ///< total weight of the inliers
  };

  /*!
  \param metric the distance (squared units)
  \param threshold inlier distance, in the metric's squared units (for example
         \f$ 9\sigma^2 \f$ with \f$ \sigma \f$ the mean-shift kernel size)
  \param maximum_dimension largest k tried (1 to 3)
  \param seed seed of the random hypotheses
  \param maximum_hypotheses per dimension and extraction
  \param optimise_frame whether the point-to-subspace distance is also minimised over
         the translation of the frame (eq. 13; see `distance()`)
  \pre `threshold` is positive and finite, `maximum_dimension` in [1, 3], `maximum_hypotheses` > 0.
  \throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
  precondition failure in a debug build (see \ref SD_invalid_input).
  */
  Orbit_ransac(const Metric& metric, double threshold, int maximum_dimension = 3, unsigned int seed = 0,
               std::size_t maximum_hypotheses = 5000, bool optimise_frame = false)
    : m_metric(metric), m_threshold(threshold), m_maximum_dimension(maximum_dimension), m_seed(seed),
      m_maximum_hypotheses(maximum_hypotheses), m_optimise_frame(optimise_frame)
  {
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(threshold > 0 && std::isfinite(threshold),
        "Orbit_ransac: the threshold must be positive and finite");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(maximum_dimension >= 1 && maximum_dimension <= 3,
        "Orbit_ransac: the maximum dimension must be 1, 2 or 3");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(maximum_hypotheses > 0,
        "Orbit_ransac: maximum_hypotheses must be positive");
  }

  /// the inlier threshold
  double threshold() const { return m_threshold; }

  /*!
  detects subspaces one after another in `points` (weights: `weights`, all 1
  when empty) and writes them to `out`, best first.
  \pre `weights` is empty or of the size of `points`.
  \throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
  precondition failure in a debug build (see \ref SD_invalid_input).
  */
  template <class OutputIterator>
  OutputIterator detect(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                        OutputIterator out) const
  {
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(weights.empty() || weights.size() == points.size(),
        "Orbit_ransac: one weight per point");
    std::vector<bool> active(points.size(), true);
    for(std::size_t k = 0; k < points.size(); ++k)
      active[k] = points[k].allFinite() && points[k].squaredNorm() > 0;
    internal::Random_generator rng(m_seed);
    for(;;) {
      Subspace best;
      for(int k = 1; k <= m_maximum_dimension; ++k) {
        Subspace s = best_of_dimension(points, weights, active, k, rng);
        if(s.inliers.empty())
          continue;
        if(best.inliers.empty() || (s.inliers.size() >= best.inliers.size() + 2 && s.weight > best.weight))
          best = std::move(s);
      }
      if(best.inliers.empty())
        break;
      best = refined(points, weights, active, best);
      for(std::size_t i : best.inliers)
        active[i] = false;
      *out++ = best;
    }
    return out;
  }

  /*!
  returns the points of `points` (among those with `active` true, or all when
  `active` is empty) within the threshold of the span of `basis`, with their
  coefficients and total weight.
  */
  Subspace inliers(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                   const std::vector<bool>& active, const Orbit_basis& basis) const
  {
    Subspace s;
    s.basis = basis;
    // rotation and scale parts of the basis, for the cull: |Ad_F d| keeps |omega| and s
    const Eigen::Index k = basis.cols();
    Eigen::MatrixXd B(4, k);
    B.topRows(3) = std::sqrt(m_metric.alpha()) * basis.topRows(3);
    B.row(3) = std::sqrt(m_metric.gamma()) * basis.row(6);
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(B, Eigen::ComputeThinU | Eigen::ComputeThinV);
    for(std::size_t i = 0; i < points.size(); ++i) {
      if(!active.empty() && !active[i])
        continue;
      Eigen::Vector4d b;
      b << std::sqrt(m_metric.alpha()) * points[i].template head<3>(), std::sqrt(m_metric.gamma()) * points[i][6];
      const Eigen::VectorXd r = svd.solve(b);
      if((B * r - b).squaredNorm() > m_threshold)
        continue;
      Eigen::VectorXd coefficients;
      const double d = distance(points[i], basis, coefficients);
      if(!(d <= m_threshold))
        continue;
      s.inliers.push_back(i);
      s.coefficients.push_back(coefficients);
      s.weight += weights.empty() ? 1. : weights[i];
    }
    return s;
  }

  /*!
  returns the distance from `p` to the span of `basis` and, in `coefficients`,
  those of its nearest point. With `optimise_frame`, the metric's
  `orbit_distance()` (eq. 13, minimised over the frame translation too);
  otherwise \f$ \min_r |p - G r| \f$ in the metric, from the weighted least-squares
  \f$ r \f$ refined by a golden-section search per coefficient.
  */
  double distance(const Log_vector& p, const Orbit_basis& basis, Eigen::VectorXd& coefficients) const
  {
    if(m_optimise_frame) {
      const Orbit_projection projection = m_metric.orbit_distance(p, basis);
      coefficients = projection.coefficients;
      return projection.distance;
    }
    Log_vector w;
    w << m_metric.alpha(), m_metric.alpha(), m_metric.alpha(), m_metric.beta(), m_metric.beta(), m_metric.beta(),
        m_metric.gamma();
    const Log_vector sw = w.cwiseSqrt();
    const Eigen::MatrixXd WB = sw.asDiagonal() * basis;
    coefficients = WB.jacobiSvd(Eigen::ComputeThinU | Eigen::ComputeThinV).solve(Log_vector(sw.cwiseProduct(p)));
    double best = m_metric.norm(p - basis * coefficients);
    for(int pass = 0; pass < 2; ++pass)
      for(Eigen::Index j = 0; j < basis.cols(); ++j) {
        const double r0 = coefficients[j], half = 0.25 * std::abs(r0) + 1e-3;
        auto f = [&](double r) {
          Eigen::VectorXd c = coefficients;
          c[j] = r;
          return m_metric.norm(p - basis * c);
        };
        double a = r0 - half, b = r0 + half;
        const double phi = 0.5 * (std::sqrt(5.) - 1.);
        double x1 = b - phi * (b - a), x2 = a + phi * (b - a), f1 = f(x1), f2 = f(x2);
        for(int it = 0; it < 40; ++it) {
          if(f1 < f2) {
            b = x2; x2 = x1; f2 = f1; x1 = b - phi * (b - a); f1 = f(x1);
          } else {
            a = x1; x1 = x2; f1 = f2; x2 = a + phi * (b - a); f2 = f(x2);
          }
        }
        const double r = 0.5 * (a + b), fr = f(r);
        if(fr < best) {
          best = fr;
          coefficients[j] = r;
        }
      }
    return best;
  }

private:
  // whether the generators of the columns commute: each part of their Lie
  // bracket is small against the products it is made of (a plain relative
  // bound would let a small rotation pass with any translation)
  static bool commute(const Orbit_basis& basis)
  {
    for(Eigen::Index a = 0; a < basis.cols(); ++a)
      for(Eigen::Index b = a + 1; b < basis.cols(); ++b) {
        // rotations and scales below 1e-3 are noise of translations
        auto part = [&](Eigen::Index c, int i) {
          internal::Vector3 v = basis.col(c).template segment<3>(i);
          return v.norm() < 1e-3 ? internal::Vector3(internal::Vector3::Zero()) : v;
        };
        const internal::Vector3 wa = part(a, 0), wb = part(b, 0), ua = part(a, 3), ub = part(b, 3);
        const double sa = std::abs(basis(6, a)) < 1e-3 ? 0. : basis(6, a), sb = std::abs(basis(6, b)) < 1e-3 ? 0. : basis(6, b);
        // [X, Y] = (wa x wb, wa x ub - wb x ua + sa ub - sb ua, 0)
        const double rotation = wa.cross(wb).norm(), rotation_scale = wa.norm() * wb.norm();
        const double translation = (wa.cross(ub) - wb.cross(ua) + sa * ub - sb * ua).norm();
        const double translation_scale = (wa.norm() + std::abs(sa)) * ub.norm() + (wb.norm() + std::abs(sb)) * ua.norm();
        if(rotation > 0.05 * rotation_scale || translation > 0.05 * translation_scale)
          return false;
      }
    return true;
  }

  // rank-k and commuting, else not a hypothesis
  static bool valid(const Orbit_basis& basis)
  {
    if(basis.cols() == 1)
      return true;
    Orbit_basis unit = basis;
    for(Eigen::Index c = 0; c < unit.cols(); ++c)
      unit.col(c).normalize();
    Eigen::JacobiSVD<Eigen::MatrixXd> svd(unit);
    return svd.singularValues()(unit.cols() - 1) > 0.1 && commute(basis);
  }

  Subspace best_of_dimension(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                             const std::vector<bool>& active, int k, internal::Random_generator& rng) const
  {
    std::vector<std::size_t> ids;
    for(std::size_t i = 0; i < points.size(); ++i)
      if(active[i])
        ids.push_back(i);
    Subspace best;
    if(ids.size() < static_cast<std::size_t>(k))
      return best;
    auto consider = [&](const std::vector<std::size_t>& chosen) {
      Orbit_basis basis(7, k);
      for(int c = 0; c < k; ++c)
        basis.col(c) = points[chosen[c]];
      if(!valid(basis))
        return;
      Subspace s = inliers(points, weights, active, basis);
      if(s.inliers.size() < static_cast<std::size_t>(k))
        return;
      if(s.weight > best.weight || (s.weight == best.weight && s.inliers.size() > best.inliers.size()))
        best = std::move(s);
    };
    // all k-subsets when there are few, else random ones
    double combinations = 1;
    for(int c = 0; c < k; ++c)
      combinations *= static_cast<double>(ids.size() - c) / (c + 1);
    std::vector<std::size_t> chosen(k);
    if(combinations <= static_cast<double>(m_maximum_hypotheses)) {
      std::vector<std::size_t> index(k);
      for(int c = 0; c < k; ++c)
        index[c] = c;
      for(;;) {
        for(int c = 0; c < k; ++c)
          chosen[c] = ids[index[c]];
        consider(chosen);
        int c = k - 1;
        while(c >= 0 && index[c] == ids.size() - k + c)
          --c;
        if(c < 0)
          break;
        ++index[c];
        for(int d = c + 1; d < k; ++d)
          index[d] = index[d - 1] + 1;
      }
    } else {
      for(std::size_t h = 0; h < m_maximum_hypotheses; ++h) {
        for(int c = 0; c < k; ++c)
          chosen[c] = ids[rng.index(ids.size())];
        consider(chosen);
      }
    }
    return best;
  }

  // least squares: the basis that best explains the inliers' projections,
  // then the inliers again (a few rounds)
  Subspace refined(const std::vector<Log_vector>& points, const std::vector<double>& weights,
                   const std::vector<bool>& active, Subspace s) const
  {
    for(int round = 0; round < 3; ++round) {
      const Eigen::Index k = s.basis.cols();
      Eigen::MatrixXd P(7, s.inliers.size()), R(k, s.inliers.size());
      for(std::size_t i = 0; i < s.inliers.size(); ++i) {
        P.col(i) = points[s.inliers[i]];
        R.col(i) = s.coefficients[i];
      }
      const Eigen::MatrixXd RRt = R * R.transpose();
      if(std::abs(RRt.determinant()) < 1e-12)
        break;
      const Orbit_basis basis = P * R.transpose() * RRt.inverse();
      if(!basis.allFinite() || !valid(basis))
        break;
      Subspace next = inliers(points, weights, active, basis);
      if(next.inliers.size() < s.inliers.size())
        break;
      s = std::move(next);
    }
    return s;
  }

  Metric m_metric;
  double m_threshold;
  int m_maximum_dimension;
  unsigned int m_seed;
  std::size_t m_maximum_hypotheses;
  bool m_optimise_frame;
};

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_ORBIT_RANSAC_H
