// The built-in input of the command-line program detect_symmetries: a
// scene whose symmetries are known (a screw and a reflection).
#ifndef SYMMETRY_DETECTION_EXAMPLE_DEFAULT_SCENE_H
#define SYMMETRY_DETECTION_EXAMPLE_DEFAULT_SCENE_H

#include "read_input.h" // (K and Mesh)

#include <CGAL/number_type_config.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace detect_symmetries_program {

// The built-in scene: an asymmetric bumpy ball (a sphere densely covered with
// random smooth bumps, so no piece of it is symmetric to another), a copy
// moved by a screw, and a mirror image: a screw and a reflection to find.
inline Mesh default_scene()
{
  const int nu = 128, nv = 64;
  std::mt19937_64 gen(2016);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> height(0.1, 0.3);
  std::vector<std::pair<Eigen::Vector3d, double> > bumps;
  for(int k = 0; k < 80; ++k) {
    // one draw per statement, so that every compiler makes the same scene
    // (the order of a call's arguments is unspecified)
    const double h = height(gen) * (k % 2 ? 1. : -0.6);
    const double z = normal(gen), y = normal(gen), x = normal(gen);
    bumps.emplace_back(Eigen::Vector3d(x, y, z).normalized(), h);
  }
  auto ball_point = [&](double theta, double phi) {
    const Eigen::Vector3d x(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi));
    double r = 1.;
    for(const auto& b : bumps)
      r += b.second * std::exp(-(x - b.first).squaredNorm() / 0.12);
    return Eigen::Vector3d(r * x);
  };
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 2).normalized()).toRotationMatrix();
  Mesh scene;
  for(int copy = 0; copy < 3; ++copy) {
    auto place = [&](Eigen::Vector3d p) {
      if(copy == 1)
        p = R * p + Eigen::Vector3d(4, 1, 0);
      if(copy == 2)
        p = Eigen::Vector3d(p.x(), -p.y() - 4, p.z()); // mirror image through y = -2
      return scene.add_vertex(K::Point_3(p.x(), p.y(), p.z()));
    };
    const bool flip = copy == 2; // keep the mirror image's normals outward
    auto face = [&](Mesh::Vertex_index a, Mesh::Vertex_index b, Mesh::Vertex_index c) {
      flip ? scene.add_face(a, c, b) : scene.add_face(a, b, c);
    };
    const Mesh::Vertex_index south = place(Eigen::Vector3d(ball_point(0, -CGAL_PI / 2)));
    std::vector<Mesh::Vertex_index> ring;
    for(int j = 1; j < nv; ++j)
      for(int i = 0; i < nu; ++i)
        ring.push_back(place(ball_point(2 * CGAL_PI * i / nu, -CGAL_PI / 2 + CGAL_PI * j / nv)));
    const Mesh::Vertex_index north = place(Eigen::Vector3d(ball_point(0, CGAL_PI / 2)));
    auto at = [&](int j, int i) { return ring[(j - 1) * nu + (i % nu)]; };
    for(int i = 0; i < nu; ++i) {
      face(south, at(1, i + 1), at(1, i));
      face(north, at(nv - 1, i), at(nv - 1, i + 1));
    }
    for(int j = 1; j < nv - 1; ++j)
      for(int i = 0; i < nu; ++i) {
        face(at(j, i), at(j, i + 1), at(j + 1, i + 1));
        face(at(j, i), at(j + 1, i + 1), at(j + 1, i));
      }
  }
  return scene;
}

} // namespace detect_symmetries_program

#endif // SYMMETRY_DETECTION_EXAMPLE_DEFAULT_SCENE_H
