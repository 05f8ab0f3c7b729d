// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_LATTICE_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_LATTICE_H

// Lattice fitting of the subspaces found by Orbit_ransac: discrete or
// continuous, fundamental generator, order, kind (see find_orbits()).

#include <CGAL/Symmetry_detection/internal/orbit_record.h>
#include <CGAL/Symmetry_detection/internal/symmetry_record.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <set>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// the RANSAC group of a kind: rotations and screws go together (a rotation
// refined on a coarse mesh may slide a little along its axis; the fit decides)
inline Symmetry_kind orbit_group(Symmetry_kind k) { return k == Symmetry_kind::screw ? Symmetry_kind::rotation : k; }

template <class LieAlgebraMap>
class Orbit_fitter
{
public:
  // the orientation-preserving symmetries are the candidates, mapped by `lie`
  // in the frame N of the votes; `length` is the input's scale, `band` the
  // extraction's tolerance (input units; 0 for 1% of the scale)
  Orbit_fitter(const std::vector<Symmetry_record>& symmetries, const Eigen::Matrix4d& normalization, double length,
               double band = 0, const LieAlgebraMap& lie = LieAlgebraMap())
    : m_symmetries(symmetries), m_N(normalization), m_N_inv(normalization.inverse()), m_length(length), m_lie(lie)
  {
    // Accidental partial symmetries are no orbit members: they have few votes
    // (under a fifth of the strongest symmetry's) or an error spread over the
    // extraction's tolerance band (1% of the scale, more under noise; uniform
    // errors give an RMS near half of it, true symmetries much less)
    std::size_t strongest = 0;
    for(const Symmetry_record& s : symmetries)
      strongest = (std::max)(strongest, s.votes);
    if(!(band > 0))
      band = 0.01 * length;
    for(std::size_t i = 0; i < symmetries.size(); ++i) {
      if(symmetries[i].matrix.topLeftCorner<3, 3>().determinant() <= 0 || 5 * symmetries[i].votes < strongest ||
         symmetries[i].rms_error > 0.35 * band)
        continue;
      const Vector7 l = m_lie.log(Matrix4(m_N * symmetries[i].matrix * m_N_inv));
      if(!l.allFinite())
        continue;
      m_candidates.push_back(i);
      m_logs.push_back(l);
      m_weights.push_back(static_cast<double>((std::max<std::size_t>)(1, symmetries[i].votes)));
    }
    m_claimed.assign(m_candidates.size(), false);
  }

  const std::vector<std::size_t>& candidates() const { return m_candidates; }
  const std::vector<Vector7>& logs() const { return m_logs; }
  const std::vector<double>& weights() const { return m_weights; }

  // fits a lattice to a subspace (inliers index the candidates); false if it is no orbit
  template <class Metric, class Basis>
  bool fit(const Basis& basis, const std::vector<std::size_t>& inliers, const std::vector<Eigen::VectorXd>& coefficients,
           const Metric& metric, double threshold, Orbit_record& orbit)
  {
    std::vector<std::size_t> free;
    std::vector<double> c;
    for(std::size_t k = 0; k < inliers.size(); ++k)
      if(!m_claimed[inliers[k]]) {
        free.push_back(inliers[k]);
        c.push_back(coefficients[k].size() > 0 ? coefficients[k][0] : 0.);
      }
    if(free.empty())
      return false;
    const bool ok = basis.cols() == 1 ? fit_line(Vector7(basis.col(0)), free, c, metric, threshold, orbit)
                                      : fit_lattice(static_cast<int>(basis.cols()), free, orbit);
    if(!ok)
      return false;
    orbit.votes = 0;
    for(std::size_t& m : orbit.members) {
      m_claimed[m] = true;
      m = m_candidates[m];
      orbit.votes += m_symmetries[m].votes;
    }
    return true;
  }

private:
  double scale() const { return 1. / m_N(0, 0); }

  Matrix4 to_input(const Vector7& g) const { return m_N_inv * m_lie.exp(g) * m_N; }

  void set_generators(const std::vector<Vector7>& generators, Orbit_record& orbit) const
  {
    orbit.generators.clear();
    orbit.generator_logs.clear();
    for(const Vector7& g : generators) {
      orbit.generators.push_back(to_input(g));
      orbit.generator_logs.push_back(sim3_log(orbit.generators.back()));
    }
    Symmetry_record s;
    s.matrix = orbit.generators.front();
    classify(s, m_length, Vector3(m_N_inv.topRightCorner<3, 1>()));
    orbit.angle = s.angle;
    orbit.step = s.vector;
    if(s.has_axis) {
      orbit.axis_point = s.axis_point;
      orbit.axis_direction = s.axis_direction;
    }
  }

  // the powers of g also claim the free candidates that match them (the log
  // wraps at pi, so G^m is not on the line for large m)
  template <class Metric>
  void extend(const Vector7& g, int max_power, const Metric& metric, double threshold, Orbit_record& orbit) const
  {
    const Matrix4 G = m_lie.exp(g);
    std::vector<Vector7> powers;
    Matrix4 P = Matrix4::Identity();
    for(int m = 1; m <= max_power; ++m) {
      P = P * G;
      powers.push_back(m_lie.log(P));
    }
    const Symmetry_kind kind = orbit_group(m_symmetries[m_candidates[orbit.members.front()]].kind);
    for(std::size_t j = 0; j < m_candidates.size(); ++j) {
      if(m_claimed[j] || orbit_group(m_symmetries[m_candidates[j]].kind) != kind || std::find(orbit.members.begin(), orbit.members.end(), j) != orbit.members.end())
        continue;
      for(int m = 1; m <= max_power; ++m)
        if(metric.inverse_aware_distance(powers[m - 1], m_logs[j]) <= threshold) {
          orbit.members.push_back(j);
          orbit.coefficients.push_back(std::vector<int>(1, m));
          break;
        }
    }
  }

  // Fits a 1-D lattice to the free members, of coefficients c along e: a
  // rotational orbit (discrete or continuous), or a translational, helical
  // or scaling one; false if it is no orbit.
  template <class Metric>
  bool fit_line(Vector7 e, const std::vector<std::size_t>& members, const std::vector<double>& c, const Metric& metric,
                double threshold, Orbit_record& orbit) const
  {
    std::size_t top = 0;
    for(std::size_t k = 1; k < members.size(); ++k)
      if(m_weights[members[k]] > m_weights[members[top]])
        top = k;
    const Symmetry_kind kind = line_kind(e, members, top);
    orbit.dimension = 1;
    orbit.members.clear();
    orbit.coefficients.clear();
    if(e.dot(m_logs[members[top]]) * c[top] < 0) // orient e like its coefficients
      e = -e;
    std::vector<double> a(members.size());
    for(std::size_t k = 0; k < members.size(); ++k)
      a[k] = std::abs(c[k]);
    return kind == Symmetry_kind::rotation ? fit_rotational_line(e, members, c, a, metric, threshold, orbit)
                                           : fit_linear_line(kind, e, members, c, a, metric, threshold, orbit);
  }

  // the kind of the line's heaviest member; a rotation or screw is helical
  // when the line's translation along the axis, over its smallest member's
  // angle, is over 3% of the scale (a rotation refined on a coarse mesh may
  // slide by less and be classified a screw)
  Symmetry_kind line_kind(const Vector7& e, const std::vector<std::size_t>& members, std::size_t top) const
  {
    const Symmetry_kind kind = m_symmetries[m_candidates[members[top]]].kind;
    if(kind != Symmetry_kind::rotation && kind != Symmetry_kind::screw)
      return kind;
    double smallest = CGAL_PI;
    for(std::size_t k = 0; k < members.size(); ++k)
      smallest = (std::min)(smallest, m_logs[members[k]].head<3>().norm());
    const double turn = e.head<3>().norm();
    const double pitch = turn > 0 ? std::abs(e.head<3>().dot(e.segment<3>(3))) / (turn * turn) : 0.;
    return pitch * smallest > 0.03 ? Symmetry_kind::screw : Symmetry_kind::rotation;
  }

  template <class Metric>
  bool fit_rotational_line(const Vector7& e, const std::vector<std::size_t>& members, const std::vector<double>& c,
                           const std::vector<double>& a, const Metric& metric, double threshold, Orbit_record& orbit) const
  {
    orbit.kind = Orbit_kind::rotational;
    std::vector<int> multiple;
    const int order = rotation_order(members, multiple);
    const bool discrete = order >= 2;
    if(discrete && order == 2)
      return false; // a single half-turn is a symmetry, not a pattern
    if(!discrete && members.size() < 3)
      return false;
    Vector7 g = discrete ? fitted_generator(e, a, multiple) : e;
    // a pure rotation: no translation along the axis, no scale
    const Vector3 w = g.head<3>().normalized();
    g.segment<3>(3) -= w.dot(g.segment<3>(3)) * w;
    g[6] = 0;
    g *= (discrete ? 2. * CGAL_PI / order : 1.) / g.head<3>().norm();
    orbit.continuous = !discrete;
    orbit.order = discrete ? order : 0;
    add_members(members, c, multiple, discrete, orbit);
    if(discrete)
      extend(g, order - 1, metric, threshold, orbit);
    set_generators(std::vector<Vector7>(1, g), orbit);
    return true;
  }

  template <class Metric>
  bool fit_linear_line(Symmetry_kind kind, const Vector7& e, const std::vector<std::size_t>& members,
                       const std::vector<double>& c, const std::vector<double>& a, const Metric& metric,
                       double threshold, Orbit_record& orbit) const
  {
    orbit.kind = kind == Symmetry_kind::translation ? Orbit_kind::translational
                 : kind == Symmetry_kind::screw     ? Orbit_kind::helical
                                                    : Orbit_kind::scaling;
    std::vector<int> multiple;
    const double step = line_step(members, a, multiple);
    const bool discrete = step > 0;
    if(!discrete && members.size() < 3)
      return false;
    Vector7 g;
    if(discrete)
      g = fitted_generator(e, a, multiple);
    else if(e.head<3>().norm() > 1e-2)
      g = e / e.head<3>().norm(); // unit angle
    else
      g = e / (e.segment<3>(3).norm() * scale()); // unit length in the input's units
    orbit.continuous = !discrete;
    const int largest = add_members(members, c, multiple, discrete, orbit);
    std::size_t order = 0;
    if(discrete) {
      extend(g, largest + 2, metric, threshold, orbit);
      std::vector<std::pair<int, double> > areas;
      std::vector<double> scales;
      for(std::size_t k = 0; k < orbit.members.size(); ++k) {
        const Symmetry_record& s = m_symmetries[m_candidates[orbit.members[k]]];
        areas.emplace_back(std::abs(orbit.coefficients[k][0]), s.area_rel);
        scales.push_back(s.scale);
      }
      order = kind == Symmetry_kind::similarity ? scaling_instances(areas, scales) : instances(areas);
    }
    orbit.order = order;
    set_generators(std::vector<Vector7>(1, g), orbit);
    return true;
  }

  double total_weight(const std::vector<std::size_t>& members) const
  {
    double total = 0;
    for(std::size_t k = 0; k < members.size(); ++k)
      total += m_weights[members[k]];
    return total;
  }

  // the smallest order n explaining most of the members' weight by their
  // angles, multiples of 2 pi / n (outliers leave the orbit), with a third
  // of its distinct rotations present; 0 if none up to 90. `multiple`
  // receives each member's multiple of the step (0 for an outlier).
  int rotation_order(const std::vector<std::size_t>& members, std::vector<int>& multiple) const
  {
    std::vector<double> theta(members.size());
    for(std::size_t k = 0; k < members.size(); ++k)
      theta[k] = m_logs[members[k]].head<3>().norm();
    const double total = total_weight(members);
    multiple.assign(members.size(), 0);
    for(int n = 2; n <= 90; ++n) {
      const double step = 2. * CGAL_PI / n, tolerance = (std::min)(1.5 * CGAL_PI / 180., 0.15 * step);
      double explained = 0;
      std::set<int> distinct;
      for(std::size_t k = 0; k < members.size(); ++k) {
        multiple[k] = static_cast<int>(std::lround(theta[k] / step));
        if(multiple[k] >= 1 && std::abs(theta[k] - multiple[k] * step) <= tolerance) {
          explained += m_weights[members[k]];
          distinct.insert(multiple[k]);
        } else
          multiple[k] = 0;
      }
      if(explained >= 0.8 * total && 3 * distinct.size() >= static_cast<std::size_t>(n / 2))
        return n;
    }
    return 0;
  }

  // the longest step of which most of the members' weight are multiples (of
  // coefficients a), 0 if none; `multiple` receives each member's multiple
  // of it (0 for an outlier)
  double line_step(const std::vector<std::size_t>& members, const std::vector<double>& a,
                   std::vector<int>& multiple) const
  {
    const double total = total_weight(members);
    multiple.assign(members.size(), 0);
    double step = 0;
    for(std::size_t base = 0; base < members.size(); ++base)
      for(int m = 1; m <= 4; ++m) {
        const double s = a[base] / m;
        if(!(s > step))
          continue;
        double explained = 0;
        std::set<int> distinct;
        std::vector<int> n(members.size(), 0);
        for(std::size_t k = 0; k < members.size(); ++k) {
          n[k] = static_cast<int>(std::lround(a[k] / s));
          if(n[k] >= 1 && std::abs(a[k] / s - n[k]) <= 0.12) {
            explained += m_weights[members[k]];
            distinct.insert(n[k]);
          } else
            n[k] = 0;
        }
        if(explained >= 0.8 * total && distinct.size() >= 2) {
          step = s;
          multiple = n;
        }
      }
    return step;
  }

  // the generator along e whose multiples fit the coefficients a best (least squares)
  static Vector7 fitted_generator(const Vector7& e, const std::vector<double>& a, const std::vector<int>& multiple)
  {
    double num = 0, den = 0;
    for(std::size_t k = 0; k < a.size(); ++k) {
      num += a[k] * multiple[k];
      den += double(multiple[k]) * multiple[k];
    }
    return (num / den) * e;
  }

  // the members (all, or those of a multiple for a discrete orbit, with
  // their signed multiple as coefficient) join the orbit; returns the
  // largest multiple
  int add_members(const std::vector<std::size_t>& members, const std::vector<double>& c,
                  const std::vector<int>& multiple, bool discrete, Orbit_record& orbit) const
  {
    int largest = 0;
    for(std::size_t k = 0; k < members.size(); ++k) {
      if(discrete && multiple[k] == 0)
        continue;
      orbit.members.push_back(members[k]);
      if(discrete) {
        orbit.coefficients.push_back(std::vector<int>(1, c[k] < 0 ? -multiple[k] : multiple[k]));
        largest = (std::max)(largest, multiple[k]);
      }
    }
    return largest;
  }

  // The instances of a discrete 1-D pattern, as a person counts them, from
  // the (multiple m, area over the total) of its members: G^m maps all but m
  // of the n instances onto the others, so the areas lie on a = A (n - m) / n,
  // and the least-squares line a = alpha - beta m gives n = alpha / beta
  // (a row of 6 whose 5-step got no votes still has 6). At least one more
  // than the largest multiple; that alone for one multiple.
  static std::size_t instances(const std::vector<std::pair<int, double> >& areas)
  {
    int largest = 0;
    std::set<int> distinct;
    double sm = 0, sa = 0, smm = 0, sma = 0;
    for(const auto& x : areas) {
      largest = (std::max)(largest, x.first);
      distinct.insert(x.first);
      sm += x.first;
      sa += x.second;
      smm += double(x.first) * x.first;
      sma += x.first * x.second;
    }
    const std::size_t at_least = static_cast<std::size_t>(largest + 1);
    if(distinct.size() < 2)
      return at_least;
    const double n = static_cast<double>(areas.size());
    const double beta = -(n * sma - sm * sa) / (n * smm - sm * sm), alpha = (sa + beta * sm) / n;
    if(!(beta > 0) || !(alpha > 0) || !(alpha / beta < 1e4))
      return at_least;
    return (std::max)(at_least, static_cast<std::size_t>(std::lround(alpha / beta)));
  }

  // The instances of a scaling orbit (a spiral), from the (multiple m, area
  // over the total) and the scale w of its members. The instances' areas grow
  // by q per step (w^2 per multiple, from the members' scales), so G^m maps
  // the n - m smallest instances onto the others when it enlarges, a fraction
  // r = (q^(n-m) - 1) / (q^n - 1) of the area, and the n - m largest, q^m r,
  // when it shrinks: each member gives n = log((1 - r) / (q^-m - r)) / log q.
  // Their median, and at least one more than the largest multiple (a spiral
  // of 5 whose 4-step got no votes still has 5).
  static std::size_t scaling_instances(const std::vector<std::pair<int, double> >& areas,
                                       const std::vector<double>& scales)
  {
    int largest = 0;
    std::vector<double> log_steps; // log q, per member
    for(std::size_t k = 0; k < areas.size(); ++k) {
      largest = (std::max)(largest, areas[k].first);
      if(areas[k].first > 0 && scales[k] > 0)
        log_steps.push_back(2. * std::abs(std::log(scales[k])) / areas[k].first);
    }
    const std::size_t at_least = static_cast<std::size_t>(largest + 1);
    if(log_steps.empty())
      return at_least;
    std::nth_element(log_steps.begin(), log_steps.begin() + log_steps.size() / 2, log_steps.end());
    const double log_q = log_steps[log_steps.size() / 2];
    if(!(log_q > 1e-3))
      return at_least;
    std::vector<double> counts;
    for(std::size_t k = 0; k < areas.size(); ++k) {
      const int m = areas[k].first;
      const double r = scales[k] >= 1 ? areas[k].second : areas[k].second * std::exp(-m * log_q);
      const double below = std::exp(-m * log_q) - r; // q^-m - r
      if(m > 0 && r > 0 && r < 1 && below > 0)
        counts.push_back(std::log((1. - r) / below) / log_q);
    }
    if(counts.empty())
      return at_least;
    std::nth_element(counts.begin(), counts.begin() + counts.size() / 2, counts.end());
    const double n = counts[counts.size() / 2];
    if(!(n < 1e4))
      return at_least;
    return (std::max)(at_least, static_cast<std::size_t>(std::lround(n)));
  }

  // a 2- or 3-dimensional lattice of translations
  bool fit_lattice(int k, const std::vector<std::size_t>& members, Orbit_record& orbit) const
  {
    std::vector<std::pair<double, std::size_t> > by_length;
    for(std::size_t m : members) {
      const Vector7& l = m_logs[m];
      if(l.head<3>().norm() > 0.02 || std::abs(l[6]) > 0.01)
        return false; // only translations make a lattice here
      by_length.emplace_back(l.segment<3>(3).norm(), m);
    }
    std::sort(by_length.begin(), by_length.end());
    // the shortest independent members
    Eigen::MatrixXd B(3, 0);
    for(const auto& entry : by_length) {
      const Vector3 v = m_logs[entry.second].segment<3>(3);
      Vector3 residual = v;
      if(B.cols() > 0)
        residual = v - B * B.colPivHouseholderQr().solve(v);
      if(residual.norm() > 0.2 * v.norm()) {
        B.conservativeResize(3, B.cols() + 1);
        B.col(B.cols() - 1) = v;
      }
      if(B.cols() == k)
        break;
    }
    if(B.cols() < k)
      return false;
    if(k == 2) { // Gauss reduction
      for(int it = 0; it < 10; ++it) {
        if(B.col(1).norm() < B.col(0).norm())
          B.col(0).swap(B.col(1));
        const double mu = std::round(B.col(1).dot(B.col(0)) / B.col(0).squaredNorm());
        if(mu == 0)
          break;
        B.col(1) -= mu * B.col(0);
      }
    }
    // members that are integer combinations; least-squares generators
    std::vector<std::size_t> kept;
    std::vector<Eigen::VectorXi> coords;
    for(std::size_t m : members) {
      const Vector3 v = m_logs[m].segment<3>(3);
      const Eigen::VectorXd x = B.colPivHouseholderQr().solve(v);
      Eigen::VectorXi n(k);
      bool fits = (B * x - v).norm() <= 0.12 * B.colwise().norm().minCoeff();
      for(int j = 0; j < k && fits; ++j) {
        n[j] = static_cast<int>(std::lround(x[j]));
        fits = std::abs(x[j] - n[j]) <= 0.12;
      }
      if(fits && n.cwiseAbs().sum() > 0) {
        // T and T^-1 are one symmetry: first non-zero coefficient positive
        for(int j = 0; j < k; ++j)
          if(n[j] != 0) {
            if(n[j] < 0)
              n = -n;
            break;
          }
        kept.push_back(m);
        coords.push_back(n);
      }
    }
    if(kept.size() < static_cast<std::size_t>(k + 1))
      return false;
    Eigen::MatrixXd V(3, kept.size()), X(k, kept.size());
    for(std::size_t i = 0; i < kept.size(); ++i) {
      // the sign of the vote's log-vector follows the coefficients' sign choice
      const Vector3 v = m_logs[kept[i]].segment<3>(3);
      const Eigen::VectorXd x = B.colPivHouseholderQr().solve(v);
      const double sign = x.dot(coords[i].cast<double>()) >= 0 ? 1. : -1.;
      V.col(i) = sign * v;
      X.col(i) = coords[i].cast<double>();
    }
    const Eigen::MatrixXd XXt = X * X.transpose();
    if(std::abs(XXt.determinant()) > 1e-9)
      B = V * X.transpose() * XXt.inverse();
    orbit.kind = Orbit_kind::lattice;
    orbit.dimension = static_cast<std::size_t>(k);
    orbit.continuous = false;
    orbit.members = kept;
    orbit.coefficients.clear();
    // along each generator, the instances of the members that step along it
    // alone; the rows of a lattice of n_1 x n_2 instances map n_2 (n_1 - m)
    // of them, so the areas give n_1 as they do for a row
    std::size_t order = 1;
    for(int j = 0; j < k; ++j) {
      std::vector<std::pair<int, double> > areas;
      for(std::size_t i = 0; i < kept.size(); ++i)
        if(coords[i].cwiseAbs().sum() == std::abs(coords[i][j]))
          areas.emplace_back(std::abs(coords[i][j]), m_symmetries[m_candidates[kept[i]]].area_rel);
      int largest = 0;
      for(const Eigen::VectorXi& n : coords)
        largest = (std::max)(largest, std::abs(n[j]));
      order *= (std::max)(static_cast<std::size_t>(largest + 1), instances(areas));
    }
    for(const Eigen::VectorXi& n : coords)
      orbit.coefficients.emplace_back(n.data(), n.data() + k);
    orbit.order = order;
    std::vector<Vector7> generators;
    for(int j = 0; j < k; ++j) {
      Vector7 g = Vector7::Zero();
      g.segment<3>(3) = B.col(j);
      generators.push_back(g);
    }
    set_generators(generators, orbit);
    return true;
  }

  const std::vector<Symmetry_record>& m_symmetries;
  Matrix4 m_N, m_N_inv;
  double m_length;
  LieAlgebraMap m_lie;
  std::vector<std::size_t> m_candidates;
  std::vector<Vector7> m_logs;
  std::vector<double> m_weights;
  std::vector<bool> m_claimed;
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_LATTICE_H
