// The paper's Fig. 8 and 9: the votes of an orbit lie on a line through the
// origin of the Lie algebra (log(G^k) = k log(G)), and not in R^7 (Euler
// angles of the powers of a rotation about a generic axis are not
// collinear). Scenes: a ring of 8 copies about a random axis (rotational), a
// row of 6 copies along a random direction (translational), a vase turned
// to a random axis (a continuous rotation: its truths are the rotations by
// every 5 degrees). The votes assigned to the truths (vote_assignment.h) are
// drawn along the best line through the origin of the truths' images, and
// off it, in units of the truths' extent along it.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_ORBIT_EXPERIMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_ORBIT_EXPERIMENT_H

#include "models.h"
#include "output.h"
#include "vote_assignment.h"
#include "voting_spaces.h"

#include <Eigen/SVD>

#include <cmath>
#include <string>
#include <vector>

namespace reproduction {

struct Orbit_scene
{
  std::string name;
  Mesh mesh;
  std::vector<std::vector<Eigen::Vector3d> > parts; // its copies' points
  std::vector<Eigen::Matrix4d> truth;
};

// the copies of `shape` at the placements, and their points
inline Orbit_scene copies_scene(const std::string& name, const Mesh& shape, const std::vector<Eigen::Matrix4d>& placements)
{
  Orbit_scene s{name, sd_test::copies(shape, placements), {}, {}};
  for(const Eigen::Matrix4d& P : placements)
    s.parts.push_back(sd_test::points_of(sd_test::transformed(shape, P)));
  return s;
}

inline std::vector<Orbit_scene> orbit_scenes()
{
  std::vector<Orbit_scene> out;
  sd_test::Random rnd(21);
  { // a ring of 8 about a random axis
    const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(3);
    const Eigen::Matrix4d G = sd_test::screw(axis, c, 2 * M_PI / 8, 0);
    Orbit_scene s = copies_scene("ring of 8 copies", sd_test::blob(22),
                                 sd_test::powers(G, 8, sd_test::rigid(rnd.rotation(), c + 4 * axis.unitOrthogonal())));
    for(int k = 1; k < 8; ++k)
      s.truth.push_back(sd_test::screw(axis, c, 2 * M_PI * k / 8, 0));
    out.push_back(s);
  }
  { // a row of 6 along a random direction
    const Eigen::Vector3d step = 2.6 * rnd.unit_vector();
    Orbit_scene s = copies_scene("row of 6 copies", sd_test::blob(23),
                                 sd_test::powers(sd_test::translation(step), 6, sd_test::random_similarity(rnd, 1., 3)));
    for(int k = 1; k < 6; ++k)
      s.truth.push_back(sd_test::translation(k * step));
    out.push_back(s);
  }
  { // a vase about a random axis: the rotations by every 5 degrees
    const Eigen::Matrix4d placement = sd_test::random_similarity(rnd, 1., 3);
    Orbit_scene s{"vase (continuous rotation)", sd_test::transformed(sd_test::vase(), placement), {}, {}};
    s.parts.push_back(sd_test::points_of(s.mesh));
    const Eigen::Vector3d axis = placement.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d c = placement.topRightCorner<3, 1>();
    for(int degrees = 5; degrees < 360; degrees += 5)
      s.truth.push_back(sd_test::screw(axis, c, degrees * M_PI / 180, 0));
    out.push_back(s);
  }
  return out;
}

// The best line through the origin of the points (sign-blind) and how far
// off it they are: the second singular value over the first.
struct Line_fit
{
  Vector7 direction = Vector7::Zero();
  double extent = 1, off = 0;
};

inline Line_fit line_through_origin(const std::vector<Vector7>& points)
{
  Eigen::MatrixXd M(7, points.size());
  for(std::size_t k = 0; k < points.size(); ++k)
    M.col(k) = points[k];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(M, Eigen::ComputeThinU);
  Line_fit fit;
  fit.direction = svd.matrixU().col(0);
  const Eigen::VectorXd s = svd.singularValues();
  fit.off = s.size() > 1 && s[0] > 0 ? s[1] / s[0] : 0;
  double extent = 0;
  for(const Vector7& p : points)
    extent = (std::max)(extent, std::abs(p.dot(fit.direction)));
  fit.extent = extent > 0 ? extent : 1;
  return fit;
}

// Fig. 8 and 9 for each scene: a plot per scene (`svg_prefix` + index + .svg), and the table.
inline std::string orbit_figures(const std::string& svg_prefix, std::vector<std::string>& files)
{
  Table table({"scene", "space", "truths off their line (2nd / 1st singular value)", "votes drawn",
               "votes assigned", "RMS distance of the votes off the line (truths' extent)"});
  int index = 0;
  for(const Orbit_scene& scene : orbit_scenes()) {
    Model input;
    input.mesh = scene.mesh;
    const Assigned_votes v = assigned_votes(input, scene.parts, scene.truth, 3, 20000);
    Plot plot{"Fig. 8/9: votes of the " + scene.name + " about the truths' line", "along the line", "off the line",
              false, false, {}};
    for_each_space([&](const auto& space) {
      std::vector<Vector7> truths;
      for(const Eigen::Matrix4d& T : scene.truth)
        truths.push_back(space.log(T));
      const Line_fit fit = line_through_origin(truths);
      Series dots{space.name, space.color, {}, "", true};
      double off2 = 0;
      for(std::size_t k = 0; k < v.votes.size(); ++k) {
        if(v.label[k] < 0)
          continue;
        const Vector7 x = space.log(v.votes[k]);
        const double along = x.dot(fit.direction);
        const double off = (x - along * fit.direction).norm() / fit.extent;
        off2 += off * off;
        if(dots.points.size() < 3000)
          dots.points.emplace_back(along / fit.extent, off);
      }
      plot.series.push_back(dots);
      table.add({scene.name, space.name, number(fit.off), std::to_string(v.votes.size()), std::to_string(v.assigned),
                 number(v.assigned ? std::sqrt(off2 / v.assigned) : 0.)});
    });
    const std::string svg = svg_prefix + std::to_string(++index) + ".svg";
    if(!write_svg(plot, svg))
      throw std::runtime_error("cannot write " + svg);
    files.push_back(svg);
  }
  return table.markdown();
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_ORBIT_EXPERIMENT_H
