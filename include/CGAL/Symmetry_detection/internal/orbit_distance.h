// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Point-to-orbit distance (Shi et al. 2016, eq. 13) by alternating least
// squares in the frame translation t and the orbit coefficients r.

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_DISTANCE_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_DISTANCE_H

#include <CGAL/Symmetry_detection/Orbit_projection.h>
#include <CGAL/Symmetry_detection/internal/lie_algebra.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

typedef Eigen::Matrix<double, 7, Eigen::Dynamic> Matrix7X;

struct Metric_weights
{
  double alpha, beta, gamma;
  Vector7 diagonal() const
  {
    Vector7 w;
    w << alpha, alpha, alpha, beta, beta, beta, gamma;
    return w;
  }
};

// The adjoint of a pure change of origin t, with the s t term dropped as in
// the paper's eq. 8 (s is a small difference of log-scales; keeping it would
// let any non-zero s cancel the translation part entirely):
// (omega, u, s) -> (omega, u + t x omega, s). Linear in its argument.
inline Matrix7X translate_frame(const Vector3& t, const Matrix7X& m)
{
  Matrix7X out = m;
  for(Eigen::Index c = 0; c < m.cols(); ++c)
    out.block<3, 1>(3, c) += t.cross(m.block<3, 1>(0, c));
  return out;
}

// Minimises |W^1/2 (c - B r)| over r with an SVD pseudo-inverse (B may be rank deficient).
inline Eigen::VectorXd weighted_least_squares(const Matrix7X& B, const Vector7& c, const Vector7& w)
{
  const Vector7 sw = w.cwiseSqrt();
  const Matrix7X WB = sw.asDiagonal() * B;
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(WB, Eigen::ComputeThinU | Eigen::ComputeThinV);
  return svd.solve(Vector7(sw.cwiseProduct(c)));
}

// One run of the alternation: min over (t, r) of |Ad_t (p - G r)|_W^2 from
// r = r0, alternating the two quadratic problems. The Hessian in t,
// [omega]_x^T [omega]_x, is singular (t is free along omega): its
// pseudo-inverse is taken; the one in r by SVD.
// Stops when the gradient in t (the one in r vanishes after each r-step) is
// negligible.
inline Orbit_projection alternate_from(const Vector7& p, const Matrix7X& G, const Metric_weights& weights,
                                       const Eigen::VectorXd& r0, int max_iterations, double gradient_tolerance)
{
  const Vector7 w = weights.diagonal();
  Eigen::VectorXd r = r0;
  Vector3 t = Vector3::Zero();
  const double scale = 1. + p.cwiseProduct(w).dot(p);
  int it = 0;
  while(it < max_iterations) {
    ++it;
    // t-step: min_t |u_d + t x omega_d|^2 = |u_d - [omega_d]_x t|^2. The
    // pseudo-inverse of the skew matrix [omega]_x is -[omega]_x / |omega|^2
    // (zero when omega = 0): the minimum-norm t, orthogonal to omega.
    const Vector7 d = p - G * r;
    const Vector3 omega = d.head<3>();
    const double n2 = omega.squaredNorm();
    t = n2 > 1e-300 ? Vector3(Vector3(d.segment<3>(3)).cross(omega) / n2) : Vector3::Zero();
    // r-step: weighted linear least squares in the translated frame.
    r = weighted_least_squares(translate_frame(t, G), translate_frame(t, p), w);
    const Vector7 dn = p - G * r;
    const Vector3 eu = dn.segment<3>(3) + t.cross(Vector3(dn.head<3>()));
    const Vector3 grad_t = 2. * weights.beta * hat(dn.head<3>()) * eu;
    if(grad_t.norm() <= gradient_tolerance * scale)
      break;
  }
  const Vector7 e = translate_frame(t, Matrix7X(p - G * r));
  Orbit_projection result;
  result.coefficients = r;
  result.frame_translation = t;
  result.objective = e.cwiseProduct(w).dot(e);
  result.iterations = it;
  return result;
}

// Product of two polynomials given by increasing-degree coefficients.
inline Eigen::VectorXd poly_mul(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  Eigen::VectorXd c = Eigen::VectorXd::Zero(a.size() + b.size() - 1);
  for(Eigen::Index i = 0; i < a.size(); ++i)
    for(Eigen::Index j = 0; j < b.size(); ++j)
      c[i + j] += a[i] * b[j];
  return c;
}

inline Eigen::VectorXd poly_add(const Eigen::VectorXd& a, const Eigen::VectorXd& b)
{
  Eigen::VectorXd c = Eigen::VectorXd::Zero((std::max)(a.size(), b.size()));
  c.head(a.size()) += a;
  c.head(b.size()) += b;
  return c;
}

// Real roots of a polynomial (increasing-degree coefficients), by the
// eigenvalues of its companion matrix; leading coefficients negligible
// against the largest one are dropped.
inline std::vector<double> real_roots(Eigen::VectorXd c)
{
  std::vector<double> roots;
  const double big = c.cwiseAbs().maxCoeff();
  Eigen::Index degree = c.size() - 1;
  while(degree > 0 && std::abs(c[degree]) <= 1e-14 * big)
    --degree;
  if(degree < 1 || big == 0.)
    return roots;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(degree, degree);
  for(Eigen::Index i = 1; i < degree; ++i)
    companion(i, i - 1) = 1.;
  for(Eigen::Index i = 0; i < degree; ++i)
    companion(i, degree - 1) = -c[i] / c[degree];
  const Eigen::VectorXcd ev = companion.eigenvalues();
  for(Eigen::Index i = 0; i < ev.size(); ++i) {
    if(std::abs(ev[i].imag()) > 1e-6 * (1. + std::abs(ev[i].real())))
      continue;
    // eigenvalues of clustered roots are only accurate to ~1e-8: Newton polish.
    double x = ev[i].real();
    for(int it = 0; it < 4; ++it) {
      double value = 0, slope = 0;
      for(Eigen::Index j = degree; j >= 0; --j) {
        slope = slope * x + value;
        value = value * x + c[j];
      }
      if(slope == 0.)
        break;
      const double step = value / slope;
      if(!std::isfinite(step) || std::abs(step) > 1e-3 * (1. + std::abs(x)))
        break;
      x -= step;
    }
    roots.push_back(x);
  }
  return roots;
}

// The objective with t eliminated (eq. 9): alpha|omega|^2 + beta <omega/|omega|, u>^2 + gamma s^2.
inline double reduced_objective(const Vector7& d, const Metric_weights& w)
{
  const Vector3 omega = d.head<3>();
  const Vector3 u = d.segment<3>(3);
  const double n = omega.squaredNorm();
  const double along = n > 0 ? omega.dot(u) * omega.dot(u) / n : u.squaredNorm();
  return w.alpha * n + w.beta * along + w.gamma * d[6] * d[6];
}

// Exact global minimiser over tau of reduced_objective(d - tau g). With
// n(tau) = |omega_d - tau omega_g|^2 and q(tau) = <omega_d - tau omega_g, u_d - tau u_g>
// (both quadratic) and s(tau) linear, the objective alpha n + gamma s^2 + beta q^2 / n
// is stationary where alpha n' n^2 + 2 gamma s s' n^2 + beta (2 q q' n - q^2 n') = 0,
// a polynomial of degree at most 5.
inline double exact_line_minimum(const Vector7& d, const Vector7& g, const Metric_weights& w)
{
  const Vector3 o0 = d.head<3>(), a = g.head<3>();
  const Vector3 u0 = d.segment<3>(3), b = g.segment<3>(3);
  Eigen::VectorXd n(3), q(3), s(2), dn(2), dq(2), ds(1);
  n << o0.squaredNorm(), -2. * o0.dot(a), a.squaredNorm();
  q << o0.dot(u0), -(o0.dot(b) + a.dot(u0)), a.dot(b);
  s << d[6], -g[6];
  dn << n[1], 2. * n[2];
  dq << q[1], 2. * q[2];
  ds << s[1];
  const Eigen::VectorXd n2 = poly_mul(n, n);
  Eigen::VectorXd P = poly_add(w.alpha * poly_mul(dn, n2), 2. * w.gamma * poly_mul(poly_mul(s, ds), n2));
  P = poly_add(P, w.beta * poly_add(2. * poly_mul(poly_mul(q, dq), n), -1. * poly_mul(poly_mul(q, q), dn)));
  double best_tau = 0., best = reduced_objective(d, w);
  for(double tau : real_roots(P)) {
    const double value = reduced_objective(d - tau * g, w);
    if(value < best) {
      best = value;
      best_tau = tau;
    }
  }
  return best_tau;
}

// Levenberg-Marquardt on the residuals of reduced_objective(p - G r),
// (sqrt(alpha) omega_d, sqrt(beta) <omega_d/|omega_d|, u_d>, sqrt(gamma) s_d),
// with the analytic Jacobian; only r (k <= 3 unknowns) is optimised.
inline Eigen::VectorXd minimise_reduced_objective(const Vector7& p, const Matrix7X& G,
                                                  const Metric_weights& w, Eigen::VectorXd r,
                                                  int max_iterations)
{
  const Eigen::Index k = G.cols();
  typedef Eigen::Matrix<double, 5, 1> Vector5;
  typedef Eigen::Matrix<double, 5, Eigen::Dynamic> Jacobian;
  auto residuals = [&](const Eigen::VectorXd& x, Vector5& rho, Jacobian* J) {
    const Vector7 d = p - G * x;
    const Vector3 o = d.head<3>(), u = d.segment<3>(3);
    const double n = o.norm();
    const double h = n > 0 ? o.dot(u) / n : u.norm();
    rho << std::sqrt(w.alpha) * o, std::sqrt(w.beta) * h, std::sqrt(w.gamma) * d[6];
    if(J) {
      J->resize(5, k);
      for(Eigen::Index j = 0; j < k; ++j) {
        const Vector3 a = G.block<3, 1>(0, j), b = G.block<3, 1>(3, j);
        const double dh = n > 0 ? (-(a.dot(u) + o.dot(b)) + o.dot(u) * o.dot(a) / (n * n)) / n : 0.;
        J->block<3, 1>(0, j) = -std::sqrt(w.alpha) * a;
        (*J)(3, j) = std::sqrt(w.beta) * dh;
        (*J)(4, j) = -std::sqrt(w.gamma) * G(6, j);
      }
    }
  };
  Vector5 rho;
  Jacobian J;
  residuals(r, rho, &J);
  double value = rho.squaredNorm(), lambda = 1e-3;
  for(int it = 0; it < max_iterations && value > 0; ++it) {
    const Eigen::MatrixXd H = J.transpose() * J;
    const Eigen::VectorXd g = J.transpose() * rho;
    if(g.norm() <= 1e-15 * (1. + value))
      break;
    Eigen::MatrixXd D = H;
    D.diagonal() += lambda * (H.diagonal().array() + 1e-12).matrix();
    const Eigen::VectorXd step = D.ldlt().solve(-g);
    Vector5 trial_rho;
    residuals(r + step, trial_rho, nullptr);
    const double trial = trial_rho.squaredNorm();
    if(trial < value) {
      r += step;
      const bool negligible = value - trial <= 1e-15 * value;
      value = trial;
      lambda = (std::max)(lambda / 10., 1e-12);
      residuals(r, rho, &J);
      if(negligible)
        break;
    } else {
      lambda *= 10.;
      if(lambda > 1e12)
        break;
    }
  }
  return r;
}

// eq. 13. Eliminating t leaves reduced_objective(p - G r), which is not
// convex in r, so the paper's alternation from r = 0 alone can stop in a
// local minimum (measured: 8% of random 1-orbits). Each start (r = 0, and the
// linear fit of the rotation and scale parts, exact for inliers of orbits
// with a rotational part) first gets one pass of exact line minimisation per
// coordinate (for k = 1 that is the global minimum), then Levenberg-Marquardt
// in r; the alternation in (t, r) polishes the best end point until its
// gradient vanishes and gives the optimal frame. Every step is frame
// invariant (a Euclidean start, eq. 12, would not be).
inline Orbit_projection alternate_orbit_projection(const Vector7& p, const Matrix7X& G,
                                                   const Metric_weights& weights,
                                                   int max_iterations = 100,
                                                   double gradient_tolerance = 1e-12)
{
  const Vector7 w = weights.diagonal();
  Vector7 w_rotation_scale = w;
  w_rotation_scale.segment<3>(3).setZero(); // min-norm r: frame invariant, unlike a tie-break by u
  const Eigen::VectorXd starts[2] = {Eigen::VectorXd::Zero(G.cols()),
                                     weighted_least_squares(G, p, w_rotation_scale)};
  Eigen::VectorXd best_r = starts[0];
  double best = std::numeric_limits<double>::infinity();
  const int n_starts = G.cols() == 1 ? 1 : 2; // for k = 1 the first line minimum is global
  for(int start = 0; start < n_starts; ++start) {
    const Eigen::VectorXd& r0 = starts[start];
    Eigen::VectorXd r = r0;
    for(Eigen::Index j = 0; j < G.cols(); ++j)
      r[j] += exact_line_minimum(p - G * r, G.col(j), weights);
    if(G.cols() > 1)
      r = minimise_reduced_objective(p, G, weights, r, max_iterations);
    const double value = reduced_objective(p - G * r, weights);
    if(value < best) {
      best = value;
      best_r = r;
    }
  }
  return alternate_from(p, G, weights, best_r, max_iterations, gradient_tolerance);
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_ORBIT_DISTANCE_H
