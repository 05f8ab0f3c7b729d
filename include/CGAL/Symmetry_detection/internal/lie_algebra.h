// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numerical core of the SIM(3) logarithm: SO(3) log/exp, the left Jacobian
// V(omega, s) and the hat operator, on plain Eigen double types.

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_LIE_ALGEBRA_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_LIE_ALGEBRA_H


#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

typedef Eigen::Matrix<double, 7, 1> Vector7;
typedef Eigen::Matrix3d Matrix3;
typedef Eigen::Matrix4d Matrix4;
typedef Eigen::Vector3d Vector3;

inline Matrix3 hat(const Vector3& w)
{
  Matrix3 m;
  m << 0, -w.z(), w.y(),
       w.z(), 0, -w.x(),
       -w.y(), w.x(), 0;
  return m;
}

// sin(x)/x, accurate near 0 (Taylor to x^6: error below 1e-17 for |x| < 1e-2).
inline double sinc(double x)
{
  if(std::abs(x) < 1e-2) {
    const double x2 = x * x;
    return 1. - x2 / 6. * (1. - x2 / 20. * (1. - x2 / 42.));
  }
  return std::sin(x) / x;
}

// Rodrigues' formula written with sinc so that it stays exact near angle 0.
inline Matrix3 so3_exp(const Vector3& w)
{
  const double theta = w.norm();
  const double half_sinc = sinc(0.5 * theta);
  const Matrix3 W = hat(w);
  return Matrix3::Identity() + sinc(theta) * W + 0.5 * half_sinc * half_sinc * W * W;
}

// Rotation vector of R, angle in [0, pi]. Goes through the quaternion (Eigen
// uses Shepperd's method, stable for every angle) and takes
// angle = 2 atan2(|v|, |w|), which keeps full relative precision near 0 and pi.
inline Vector3 so3_log(const Matrix3& R)
{
  Eigen::Quaterniond q(R);
  q.normalize();
  const Vector3 v = q.vec();
  const double n = v.norm();
  if(n == 0.)
    return Vector3::Zero();
  const double w = q.w();
  const double angle = 2. * std::atan2(n, std::abs(w));
  return (w < 0 ? -angle : angle) / n * v;
}

// Gauss-Legendre nodes and weights on [0, 1], 16 points: exact for
// polynomials of degree 31, so for the entire integrands of V its error is
// below 1e-16 (relative) as long as max(|s|, theta) * panel_width <= 8.
struct Gauss_legendre_16
{
  static const double* nodes()
  {
    static const double x[8] = {0.0950125098376374, 0.2816035507792589, 0.4580167776572274,
                                0.6178762444026438, 0.7554044083550030, 0.8656312023878318,
                                0.9445750230732326, 0.9894009349916499};
    return x;
  }
  static const double* weights()
  {
    static const double w[8] = {0.1894506104550685, 0.1826034150449236, 0.1691565193950025,
                                0.1495959888165767, 0.1246289712555339, 0.0951585116824928,
                                0.0622535239386479, 0.0271524594117541};
    return w;
  }
};

// Coefficients (a0, a1, a2) of V = a0 I + a1 Omega + a2 Omega^2 where
// V = int_0^1 exp(tau (Omega + s I)) d tau and |Omega| = theta. Integrating
// e^{s tau} (1, tau sinc(theta tau), tau^2/2 sinc^2(theta tau / 2)) by
// composite quadrature has no cancellation anywhere, unlike the closed forms
// (theta - sin theta) / theta^3 and friends, which need several Taylor
// branches in (theta, s) to reach 1e-12.
inline Eigen::Vector3d sim3_V_coefficients(double theta, double s)
{
  const double rate = std::max(std::abs(s), theta);
  const int panels = std::max(1, static_cast<int>(std::ceil(rate / 8.)));
  const double h = 1. / panels;
  const double* x = Gauss_legendre_16::nodes();
  const double* wt = Gauss_legendre_16::weights();
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  for(int p = 0; p < panels; ++p) {
    const double mid = (p + 0.5) * h;
    for(int i = 0; i < 8; ++i) {
      for(int sign = -1; sign <= 1; sign += 2) {
        const double tau = mid + sign * 0.5 * h * x[i];
        const double weight = 0.5 * h * wt[i] * std::exp(s * tau);
        const double hs = sinc(0.5 * theta * tau);
        a[0] += weight;
        a[1] += weight * tau * sinc(theta * tau);
        a[2] += weight * 0.5 * tau * tau * hs * hs;
      }
    }
  }
  return a;
}

inline Matrix3 sim3_V(const Vector3& omega, double s)
{
  const Eigen::Vector3d a = sim3_V_coefficients(omega.norm(), s);
  const Matrix3 W = hat(omega);
  return a[0] * Matrix3::Identity() + a[1] * W + a[2] * W * W;
}

// Splits the 3x3 block of a similarity into w R. Its preconditions (the
// block is a positive multiple of a rotation within a tolerance relative to
// its scale, the last row is (0 0 0 1), the entries are finite: other
// matrices have no real SIM(3) logarithm) are those of the public log().
inline void split_similarity(const Matrix4& A, double& w, Matrix3& R, Vector3& t,
                             double tolerance = 1e-6)
{
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(A.allFinite(), "Sim3 log: matrix has non-finite entries");
  const double last_row_error = std::abs(A(3, 0)) + std::abs(A(3, 1)) + std::abs(A(3, 2)) +
                                std::abs(A(3, 3) - 1.);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(last_row_error <= tolerance, "Sim3 log: last row must be (0 0 0 1)");
  const Matrix3 M = A.topLeftCorner<3, 3>();
  const double det = M.determinant();
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(
      det > 0, det < 0 ? "Sim3 log: orientation-reversing matrix (a reflection has no real logarithm)"
                       : "Sim3 log: singular matrix");
  w = std::cbrt(det);
  R = M / w;
  const double orthogonality_error = (R.transpose() * R - Matrix3::Identity()).cwiseAbs().maxCoeff();
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(orthogonality_error <= tolerance,
                                           "Sim3 log: 3x3 block is not a uniform scale times a rotation (error " +
                                               std::to_string(orthogonality_error) + ")");
  t = A.topRightCorner<3, 1>() / w;
}

inline Vector7 sim3_log(const Matrix4& A)
{
  double w;
  Matrix3 R;
  Vector3 t;
  split_similarity(A, w, R, t);
  const Vector3 omega = so3_log(R);
  const double s = std::log(w);
  // V is invertible for angle <= pi (its eigenvalues int e^{s tau} e^{i k theta tau}
  // never vanish there), so a partial-pivoting LU is enough.
  const Vector3 u = sim3_V(omega, s).partialPivLu().solve(w * t);
  Vector7 l;
  l << omega, u, s;
  return l;
}

inline Matrix4 sim3_exp(const Vector7& l)
{
  const Vector3 omega = l.head<3>();
  const Vector3 u = l.segment<3>(3);
  const double s = l[6];
  const double w = std::exp(s);
  Matrix4 A = Matrix4::Identity();
  A.topLeftCorner<3, 3>() = w * so3_exp(omega);
  A.topRightCorner<3, 1>() = sim3_V(omega, s) * u;
  return A;
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_LIE_ALGEBRA_H
