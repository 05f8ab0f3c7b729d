// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GROUP_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GROUP_H

// Finite groups of orthogonal 3x3 matrices (point groups): closure under
// products, rotation axes, and the Schoenflies name.

#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// Two elements are the same within this Frobenius distance (about 4
// degrees of rotation): products of measured generators drift by much less.
constexpr double point_group_tolerance = 0.1;

inline bool contains(const std::vector<Eigen::Matrix3d>& elements, const Eigen::Matrix3d& Q)
{
  for(const Eigen::Matrix3d& E : elements)
    if((E - Q).norm() < point_group_tolerance)
      return true;
  return false;
}

// The orthogonal matrix nearest to L / cbrt|det L| (polar factor; keeps the sign of det L).
inline Eigen::Matrix3d nearest_orthogonal(const Eigen::Matrix3d& L)
{
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(L, Eigen::ComputeFullU | Eigen::ComputeFullV);
  return svd.matrixU() * svd.matrixV().transpose();
}

// Q with its rotation angle (that of Q or of -Q, whichever is proper) set to
// each 2 pi k / n, n <= 60, within `max_angle` of it, by n (distinct
// angles; none if there is no such angle): the powers of a measured
// generator then close the group instead of drifting.
inline std::vector<Eigen::Matrix3d> snapped_angles(const Eigen::Matrix3d& Q, double max_angle)
{
  const bool proper = Q.determinant() > 0;
  const Eigen::AngleAxisd rotation(Eigen::Matrix3d(proper ? Q : Eigen::Matrix3d(-Q)));
  const double angle = rotation.angle();
  std::vector<double> angles;
  std::vector<Eigen::Matrix3d> out;
  for(int n = 1; n <= 60; ++n) {
    const double snapped = 2 * CGAL_PI * std::round(angle * n / (2 * CGAL_PI)) / n;
    if(std::abs(angle - snapped) >= max_angle ||
       std::any_of(angles.begin(), angles.end(), [&](double a) { return std::abs(a - snapped) < 1e-12; }))
      continue;
    angles.push_back(snapped);
    const Eigen::Matrix3d R = Eigen::AngleAxisd(snapped, rotation.axis()).toRotationMatrix();
    out.push_back(proper ? R : Eigen::Matrix3d(-R));
  }
  return out;
}

// Closes `elements` (a group, or the identity) under products with
// `generators`, breadth first; false as soon as it would exceed `cap`
// elements (generators that are not of finite order within the tolerance).
inline bool close_group(std::vector<Eigen::Matrix3d>& elements, const std::vector<Eigen::Matrix3d>& generators,
                        std::size_t cap)
{
  for(std::size_t i = 0; i < elements.size(); ++i)
    for(const Eigen::Matrix3d& g : generators) {
      const Eigen::Matrix3d product = elements[i] * g;
      if(contains(elements, product))
        continue;
      if(elements.size() >= cap)
        return false;
      elements.push_back(product);
    }
  return true;
}

// The index of the element nearest to Q.
inline std::size_t nearest_element(const std::vector<Eigen::Matrix3d>& elements, const Eigen::Matrix3d& Q)
{
  std::size_t best = 0;
  for(std::size_t k = 1; k < elements.size(); ++k)
    if((elements[k] - Q).squaredNorm() < (elements[best] - Q).squaredNorm())
      best = k;
  return best;
}

// Makes the elements (a group within the tolerance) an exact group near
// them: g <- polar(mean over h of (g h) h^T), the averaging that turns an
// approximate representation of a finite group into an exact one
// (Grove, Karcher and Ruh 1974; Kazhdan 1982), with the products found in
// the multiplication table of the approximate elements. Each round squares
// the error.
inline void make_exact_group(std::vector<Eigen::Matrix3d>& elements, int rounds = 4)
{
  const std::size_t n = elements.size();
  std::vector<std::size_t> product(n * n);
  for(std::size_t g = 0; g < n; ++g)
    for(std::size_t h = 0; h < n; ++h)
      product[g * n + h] = nearest_element(elements, elements[g] * elements[h]);
  for(int round = 0; round < rounds; ++round) {
    std::vector<Eigen::Matrix3d> next(n);
    for(std::size_t g = 0; g < n; ++g) {
      Eigen::Matrix3d sum = Eigen::Matrix3d::Zero();
      for(std::size_t h = 0; h < n; ++h)
        sum += elements[product[g * n + h]] * elements[h].transpose();
      next[g] = nearest_orthogonal(sum);
    }
    elements = std::move(next);
  }
}

struct Rotation_axis
{
  Eigen::Vector3d direction; // unit, sign fixed by its largest coordinate
  int order;                 // rotations about it, the identity included
};

// The rotation axes of the proper elements, with their orders.
inline std::vector<Rotation_axis> rotation_axes(const std::vector<Eigen::Matrix3d>& elements)
{
  std::vector<Rotation_axis> axes;
  for(const Eigen::Matrix3d& Q : elements) {
    if(Q.determinant() < 0 || (Q - Eigen::Matrix3d::Identity()).norm() < point_group_tolerance)
      continue;
    Eigen::Vector3d d = Eigen::AngleAxisd(Q).axis();
    Eigen::Index largest;
    d.cwiseAbs().maxCoeff(&largest);
    if(d[largest] < 0)
      d = -d;
    bool known = false;
    for(Rotation_axis& a : axes)
      if(a.direction.dot(d) > std::cos(3 * CGAL_PI / 180)) {
        ++a.order;
        known = true;
        break;
      }
    if(!known)
      axes.push_back({d, 2});
  }
  return axes;
}

// The type of a finite rotation group: 'C' (cyclic), 'D' (dihedral), 'T',
// 'O' or 'I', and n for the first two.
struct Rotation_group_type
{
  char family;
  std::size_t n;
};

inline Rotation_group_type rotation_group_type(const std::vector<Eigen::Matrix3d>& proper)
{
  const std::vector<Rotation_axis> axes = rotation_axes(proper);
  if(axes.size() <= 1)
    return {'C', proper.size()};
  std::size_t high = 0; // axes of order 3 or more
  for(const Rotation_axis& a : axes)
    high += a.order >= 3 ? 1 : 0;
  if(high <= 1)
    return {'D', proper.size() / 2};
  return {proper.size() == 12 ? 'T' : proper.size() == 24 ? 'O' : 'I', 0};
}

// The Schoenflies name of a group whose principal axis `axis` holds for
// every angle (a surface of revolution), from the elements found: mirror
// planes containing the axis (v), a mirror plane across it or the inversion
// (h), 2-fold axes across it. A mirror containing the axis and a 2-fold
// axis across it make the inversion with a turn, hence the mirror across:
// the group is Dinfh whichever two of the three are found.
inline std::string continuous_group_name(const std::vector<Eigen::Matrix3d>& elements, const Eigen::Vector3d& axis)
{
  bool v = false, h = false, across = false;
  for(const Eigen::Matrix3d& Q : elements) {
    if((Q + Eigen::Matrix3d::Identity()).norm() < point_group_tolerance)
      h = true;
    const bool proper = Q.determinant() > 0;
    const Eigen::AngleAxisd r(Eigen::Matrix3d(proper ? Q : Eigen::Matrix3d(-Q)));
    if(std::abs(r.angle() - CGAL_PI) > 0.05)
      continue; // reflections are -R(pi), 2-fold rotations R(pi)
    const bool along = std::abs(r.axis().dot(axis)) > 0.99, orthogonal = std::abs(r.axis().dot(axis)) < 0.05;
    if(!proper) {
      h = h || along;
      v = v || orthogonal;
    } else
      across = across || orthogonal;
  }
  if((h && (v || across)) || (v && across))
    return "Dinfh";
  return h ? "Cinfh" : v ? "Cinfv" : across ? "Dinf" : "Cinf";
}

// The Schoenflies name of a finite group of orthogonal matrices.
inline std::string schoenflies_name(const std::vector<Eigen::Matrix3d>& elements)
{
  std::vector<Eigen::Matrix3d> proper, doubled; // H, and H' = H with -g for every improper g
  bool inversion = false;
  for(const Eigen::Matrix3d& Q : elements) {
    if(Q.determinant() > 0) {
      proper.push_back(Q);
      doubled.push_back(Q);
    } else {
      doubled.push_back(-Q);
      inversion = inversion || (Q + Eigen::Matrix3d::Identity()).norm() < point_group_tolerance;
    }
  }
  const Rotation_group_type H = rotation_group_type(proper);
  const bool improper = doubled.size() > proper.size();
  const std::string n = std::to_string(H.n);
  if(H.family == 'T' || H.family == 'O' || H.family == 'I') {
    if(!improper)
      return std::string(1, H.family);
    return std::string(1, H.family) + (inversion ? "h" : "d"); // T_d: H' = O without inversion
  }
  if(!improper)
    return std::string(1, H.family) + n;
  const bool odd = H.n % 2 == 1;
  if(H.family == 'D') // D_nh, D_nd (with inversion for odd n, without for even n)
    return "D" + n + (inversion != odd ? "h" : "d");
  if(inversion) {
    if(H.n == 1)
      return "Ci";
    return odd ? "S" + std::to_string(2 * H.n) : "C" + n + "h";
  }
  // H = C_n with a mirror or rotoreflection, no inversion: H' is D_n (C_nv)
  // or C_2n (C_nh for odd n, S_2n for even n)
  if(rotation_group_type(doubled).family == 'D')
    return "C" + n + "v";
  if(H.n == 1)
    return "Cs";
  return odd ? "C" + n + "h" : "S" + std::to_string(2 * H.n);
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_POINT_GROUP_H
