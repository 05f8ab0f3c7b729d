// The Lie-algebra core at work on a rotational orbit.
//
// The 8 rotations of a ring of 8 copies about an axis through c lie on one
// line through the origin of log space: log(G^k) = k log(G). Moving the whole
// scene (a change of frame F) moves every log-vector by the adjoint Ad_F; the
// adjoint-invariant metric (eq. 10) does not notice, the weighted Euclidean
// one does, and the point-to-orbit distance (eq. 13) stays zero.

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Orbit_projection.h>
#include <CGAL/Symmetry_detection/Sim3_log_map.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/adjoint.h>

#include <cstdio>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef SD::Symmetry_traits_3<> Traits;
typedef Traits::Log_vector Log_vector;

int main()
{
  const SD::Sim3_log_map<Traits> lie;
  const SD::Adjoint_invariant_metric<Traits> invariant;
  const SD::Weighted_euclidean_metric<Traits> euclidean;

  // G: rotation by 2 pi / 8 about the axis through c = (1, 2, 0) along z.
  const int n = 8;
  const Eigen::Vector3d c(1, 2, 0);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(2 * CGAL_PI / n, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  Eigen::Matrix4d G = Eigen::Matrix4d::Identity();
  G.topLeftCorner<3, 3>() = R;
  G.topRightCorner<3, 1>() = c - R * c;

  // F: a change of frame (rotation, then a large translation).
  Eigen::Matrix4d F = Eigen::Matrix4d::Identity();
  F.topLeftCorner<3, 3>() = Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  F.topRightCorner<3, 1>() = Eigen::Vector3d(40, -25, 10);

  Traits::Orbit_basis basis(7, 1);
  basis.col(0) = lie.log(G);
  Traits::Orbit_basis moved_basis(7, 1);
  moved_basis.col(0) = SD::adjoint(F, basis.col(0));

  std::printf("Rotational orbit of order %d about the z axis through (1, 2, 0)\n", n);
  std::printf("%3s  %-50s %10s %10s %10s %10s %10s\n", "k", "log(G^k) = (omega | u | s)", "d_A", "d_A moved",
              "d_E", "d_E moved", "to orbit");
  Eigen::Matrix4d Gk = Eigen::Matrix4d::Identity();
  const Log_vector first = lie.log(G);
  const Log_vector first_moved = SD::adjoint(F, first);
  for(int k = 1; k < n; ++k) {
    Gk = Gk * G;
    const Log_vector l = lie.log(Gk);
    const Log_vector moved = lie.log(F * Gk * F.inverse());
    std::printf("%3d  (%6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f | %3.1f) %10.4f %10.4f %10.4f %10.4f %10.1e\n", k, l[0],
                l[1], l[2], l[3], l[4], l[5], l[6], invariant.inverse_aware_distance(l, first),
                invariant.inverse_aware_distance(moved, first_moved), euclidean.inverse_aware_distance(l, first),
                euclidean.inverse_aware_distance(moved, first_moved),
                invariant.orbit_distance(moved, moved_basis).distance);
  }
  std::printf("d_A, d_E: inverse-aware distance (eq. 14) of log(G^k) to log(G), adjoint-invariant and Euclidean,\n"
              "before and after moving the scene by F. d_A does not change; d_E does. 'to orbit': eq. 13\n"
              "distance of the moved log(G^k) to the moved orbit. Beyond k = %d the rotation vector wraps\n"
              "at pi: G^k = G^-(%d-k), and G^7 = G^-1 is at distance 0 from G.\n",
              n / 2, n);
  return 0;
}
