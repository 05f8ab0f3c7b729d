// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_REPORT_DRAWING_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_REPORT_DRAWING_H

#include <CGAL/IO/Color.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <functional>
#include <set>
#include <unordered_map>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// What the report draws of the input: its triangles (a mesh) or its points,
// each with the colour of its region (Region_labels), and for each symmetry
// the centres of its region's elements and their images (where its plane,
// axis or vector is drawn).
struct Report_input
{
  std::vector<std::array<Eigen::Vector3d, 3> > triangles;
  std::vector<Eigen::Vector3d> points; // a point set's (no triangles)
  std::vector<CGAL::IO::Color> colors; // of each triangle, or point
  std::vector<std::vector<Eigen::Vector3d> > region_points, image_points; // per symmetry
};

inline std::string svg_color(const CGAL::IO::Color& c)
{
  char s[8];
  std::snprintf(s, sizeof s, "#%02x%02x%02x", c.red(), c.green(), c.blue());
  return s;
}

inline CGAL::IO::Color shaded(const CGAL::IO::Color& c, double f)
{
  auto byte = [f](unsigned char x) { return static_cast<unsigned char>(std::lround((std::min)(255., x * f))); };
  return CGAL::IO::Color(byte(c.red()), byte(c.green()), byte(c.blue()));
}

// A number as SVG wants it: fixed, one decimal, whatever the stream's locale.
inline std::string svg_number(double x)
{
  char s[32];
  std::snprintf(s, sizeof s, "%.1f", std::isfinite(x) ? x : 0.);
  return s;
}

// XML's special characters escaped.
inline std::string svg_text(const std::string& text)
{
  std::string out;
  for(char c : text)
    out += c == '<' ? std::string("&lt;") : c == '>' ? std::string("&gt;") : c == '&' ? std::string("&amp;") : std::string(1, c);
  return out;
}

// A hash of a grid cell.
struct Cell_hash
{
  std::size_t operator()(const std::array<long long, 3>& c) const
  {
    return std::hash<long long>()(c[0] * 73856093LL ^ c[1] * 19349663LL ^ c[2] * 83492791LL);
  }
};

// A copy of the triangles with at most `most` of them, by vertex
// clustering: the vertices in one cubic cell (a hundredth of the extent, or
// coarser until few enough remain: the count goes as the square of the
// cells per extent) merge at their mean, the triangles that collapse are
// dropped, and of those on the same three cells the first is kept, with its
// colour. Enough for a picture, where the painter's algorithm then stays
// quick.
inline void decimate(Report_input& in, std::size_t most)
{
  if(in.triangles.size() <= most)
    return;
  Eigen::Vector3d lo = in.triangles[0][0], hi = lo;
  for(const auto& t : in.triangles)
    for(const Eigen::Vector3d& p : t) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
  const double extent = (std::max)((hi - lo).maxCoeff(), 1e-300);
  typedef std::array<long long, 3> Cell;
  for(double cells = 100;;) {
    const double size = extent / cells;
    auto cell = [&](const Eigen::Vector3d& p) {
      return Cell{{std::llround((p.x() - lo.x()) / size), std::llround((p.y() - lo.y()) / size),
                   std::llround((p.z() - lo.z()) / size)}};
    };
    std::unordered_map<Cell, std::pair<Eigen::Vector3d, double>, Cell_hash> mean; // sum and count
    for(const auto& t : in.triangles)
      for(const Eigen::Vector3d& p : t) {
        auto& m = mean.emplace(cell(p), std::make_pair(Eigen::Vector3d::Zero().eval(), 0.)).first->second;
        m.first += p;
        m.second += 1;
      }
    std::set<std::array<Cell, 3> > kept;
    std::vector<std::array<Eigen::Vector3d, 3> > triangles;
    std::vector<CGAL::IO::Color> colors;
    for(std::size_t i = 0; i < in.triangles.size(); ++i) {
      const std::array<Cell, 3> c{{cell(in.triangles[i][0]), cell(in.triangles[i][1]), cell(in.triangles[i][2])}};
      if(c[0] == c[1] || c[1] == c[2] || c[0] == c[2])
        continue;
      std::array<Cell, 3> key = c;
      std::sort(key.begin(), key.end());
      if(!kept.insert(key).second)
        continue;
      std::array<Eigen::Vector3d, 3> t;
      for(int j = 0; j < 3; ++j) {
        const auto& m = mean[c[j]];
        t[j] = m.first / m.second;
      }
      triangles.push_back(t);
      colors.push_back(in.colors[i]);
    }
    if(triangles.size() <= most || cells < 4) {
      in.triangles.swap(triangles);
      in.colors.swap(colors);
      return;
    }
    cells = (std::min)(cells / 1.1, 0.95 * cells * std::sqrt(double(most) / double(triangles.size())));
  }
}

// The input's principal frame: its centroid and the axes of its vertices'
// (points') covariance, by decreasing variance; `reach` is the largest
// coordinate in it. The three views look along these axes, so the picture
// turns with the input.
struct Principal_frame
{
  Eigen::Vector3d center = Eigen::Vector3d::Zero();
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();
  double reach = 1;

  explicit Principal_frame(const std::vector<Eigen::Vector3d>& points)
  {
    if(points.empty())
      return;
    for(const Eigen::Vector3d& p : points)
      center += p;
    center /= double(points.size());
    Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
    for(const Eigen::Vector3d& p : points)
      C += (p - center) * (p - center).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(C);
    for(int k = 0; k < 3; ++k)
      axes.col(k) = eigen.eigenvectors().col(2 - k);
    if(axes.determinant() < 0)
      axes.col(2) = -axes.col(2);
    reach = 0;
    for(const Eigen::Vector3d& p : points)
      reach = (std::max)(reach, (axes.transpose() * (p - center)).cwiseAbs().maxCoeff());
    if(!(reach > 0))
      reach = 1;
  }
  Eigen::Vector3d local(const Eigen::Vector3d& p) const { return axes.transpose() * (p - center); }
};

// A square panel of the SVG: `size` pixels at (x, y), showing the plane
// coordinates [-reach, reach]^2 (y up).
struct Panel
{
  double x, y, size, reach;
  double px(double u) const { return x + size * (0.5 + 0.47 * u / reach); }
  double py(double v) const { return y + size * (0.5 - 0.47 * v / reach); }
  std::string point(double u, double v) const { return svg_number(px(u)) + "," + svg_number(py(v)); }
};

// One of the three views: the image axes (i, j) and the depth axis d of
// view `k` in the principal frame (along the least, middle, greatest axis).
inline std::array<int, 3> view_axes(int k)
{
  return k == 0 ? std::array<int, 3>{{0, 1, 2}} : k == 1 ? std::array<int, 3>{{0, 2, 1}} : std::array<int, 3>{{1, 2, 0}};
}

// Draws the input in view `k`: the triangles far to near (painter's
// algorithm), shaded by how squarely they face the viewer, or the points.
inline void draw_view(std::ostream& os, const Report_input& in, const Principal_frame& frame, const Panel& panel, int k)
{
  const std::array<int, 3> a = view_axes(k);
  os << "<rect x=\"" << svg_number(panel.x) << "\" y=\"" << svg_number(panel.y) << "\" width=\""
     << svg_number(panel.size) << "\" height=\"" << svg_number(panel.size) << "\" fill=\"#fafafa\" stroke=\"#ccc\"/>\n";
  const bool mesh = !in.triangles.empty();
  const std::size_t n = mesh ? in.triangles.size() : in.points.size();
  std::vector<double> depth(n);
  for(std::size_t e = 0; e < n; ++e) {
    const Eigen::Vector3d c = mesh ? Eigen::Vector3d((in.triangles[e][0] + in.triangles[e][1] + in.triangles[e][2]) / 3.)
                                   : in.points[e];
    depth[e] = frame.local(c)[a[2]];
  }
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t i, std::size_t j) { return depth[i] > depth[j]; });
  os << "<g stroke-linejoin=\"round\">\n";
  const Eigen::Vector3d view = frame.axes.col(a[2]);
  for(std::size_t e : order) {
    if(!mesh) {
      const Eigen::Vector3d q = frame.local(in.points[e]);
      os << "<circle cx=\"" << svg_number(panel.px(q[a[0]])) << "\" cy=\"" << svg_number(panel.py(q[a[1]]))
         << "\" r=\"1.3\" fill=\"" << svg_color(in.colors[e]) << "\"/>\n";
      continue;
    }
    const auto& t = in.triangles[e];
    const Eigen::Vector3d normal = (t[1] - t[0]).cross(t[2] - t[0]);
    const double facing = normal.norm() > 0 ? std::abs(normal.normalized().dot(view)) : 0.;
    const std::string color = svg_color(shaded(in.colors[e], 0.45 + 0.55 * facing));
    os << "<polygon points=\"";
    for(int j = 0; j < 3; ++j) {
      const Eigen::Vector3d q = frame.local(t[j]);
      os << (j ? " " : "") << panel.point(q[a[0]], q[a[1]]);
    }
    os << "\" fill=\"" << color << "\" stroke=\"" << color << "\" stroke-width=\"0.4\"/>\n";
  }
  os << "</g>\n";
}

// The box (in the principal frame) of a symmetry's region and image,
// widened by a tenth, where its plane, axis or vector is drawn.
inline std::pair<Eigen::Vector3d, Eigen::Vector3d> support_box(const std::vector<Eigen::Vector3d>& region,
                                                               const std::vector<Eigen::Vector3d>& image,
                                                               const Principal_frame& frame)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(frame.reach), hi = -lo;
  bool any = false;
  for(const auto* set : {&region, &image})
    for(const Eigen::Vector3d& p : *set) {
      const Eigen::Vector3d q = frame.local(p);
      lo = any ? lo.cwiseMin(q) : q;
      hi = any ? hi.cwiseMax(q) : q;
      any = true;
    }
  const Eigen::Vector3d pad = Eigen::Vector3d::Constant(0.1 * (std::max)((hi - lo).maxCoeff(), 1e-12 * frame.reach));
  return {lo - pad, hi + pad};
}

// The polygon where the plane (point p, unit normal n; principal frame)
// cuts the box [lo, hi], its corners in order around it.
inline std::vector<Eigen::Vector3d> plane_in_box(const Eigen::Vector3d& p, const Eigen::Vector3d& n,
                                                 const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
  std::vector<Eigen::Vector3d> cut;
  for(int axis = 0; axis < 3; ++axis)
    for(int corner = 0; corner < 4; ++corner) {
      // the edge along `axis` at the corner's other two coordinates
      Eigen::Vector3d a = lo, b = lo;
      const int u = (axis + 1) % 3, v = (axis + 2) % 3;
      a[u] = b[u] = (corner & 1) ? hi[u] : lo[u];
      a[v] = b[v] = (corner & 2) ? hi[v] : lo[v];
      b[axis] = hi[axis];
      const double da = n.dot(a - p), db = n.dot(b - p);
      if((da <= 0 && db > 0) || (da > 0 && db <= 0))
        cut.push_back(a + (b - a) * (da / (da - db)));
    }
  if(cut.size() < 3)
    return {};
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& q : cut)
    c += q;
  c /= double(cut.size());
  // (a plane that only touches the box, at a corner or along an edge, cuts no polygon)
  std::size_t far = 0;
  for(std::size_t i = 1; i < cut.size(); ++i)
    if((cut[i] - c).squaredNorm() > (cut[far] - c).squaredNorm())
      far = i;
  const Eigen::Vector3d e1 = cut[far] - c, e2 = n.cross(e1);
  if(!(e2.squaredNorm() > 1e-24 * (hi - lo).squaredNorm() * (hi - lo).squaredNorm()))
    return {};
  std::vector<std::pair<double, std::size_t> > angle;
  for(std::size_t i = 0; i < cut.size(); ++i)
    angle.emplace_back(std::atan2((cut[i] - c).dot(e2), (cut[i] - c).dot(e1)), i);
  std::sort(angle.begin(), angle.end());
  std::vector<Eigen::Vector3d> polygon;
  for(const auto& a : angle)
    polygon.push_back(cut[a.second]);
  return polygon;
}

// The segment of the line (point p, unit direction d; principal frame)
// inside the box [lo, hi] (slab clipping); none if it misses the box.
inline bool line_in_box(const Eigen::Vector3d& p, const Eigen::Vector3d& d, const Eigen::Vector3d& lo,
                        const Eigen::Vector3d& hi, Eigen::Vector3d& a, Eigen::Vector3d& b)
{
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  for(int k = 0; k < 3; ++k) {
    if(std::abs(d[k]) < 1e-12) {
      if(p[k] < lo[k] || p[k] > hi[k])
        return false;
      continue;
    }
    double s0 = (lo[k] - p[k]) / d[k], s1 = (hi[k] - p[k]) / d[k];
    if(s0 > s1)
      std::swap(s0, s1);
    t0 = (std::max)(t0, s0);
    t1 = (std::min)(t1, s1);
  }
  if(!(t0 < t1))
    return false;
  a = p + t0 * d;
  b = p + t1 * d;
  return true;
}

// What one symmetry shows in the views, in the principal frame: a plane's
// polygon, an axis's segment, a vector from the region's centre to the
// image's, a centre of point reflection. Filled in by the writer from the
// symmetry; drawn in each view by draw_overlay().
struct Overlay
{
  std::vector<Eigen::Vector3d> polygon;
  std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d> > segments;
  std::vector<Eigen::Vector3d> dots;
};

inline void draw_overlay(std::ostream& os, const Overlay& o, const Panel& panel, int k)
{
  const std::array<int, 3> a = view_axes(k);
  if(!o.polygon.empty()) {
    os << "<polygon points=\"";
    for(std::size_t i = 0; i < o.polygon.size(); ++i)
      os << (i ? " " : "") << panel.point(o.polygon[i][a[0]], o.polygon[i][a[1]]);
    os << "\" fill-opacity=\"0.15\" stroke-width=\"1.5\"/>\n";
  }
  for(const auto& s : o.segments)
    os << "<line x1=\"" << svg_number(panel.px(s.first[a[0]])) << "\" y1=\"" << svg_number(panel.py(s.first[a[1]]))
       << "\" x2=\"" << svg_number(panel.px(s.second[a[0]])) << "\" y2=\"" << svg_number(panel.py(s.second[a[1]]))
       << "\" stroke-width=\"2.5\"/>\n";
  for(const Eigen::Vector3d& d : o.dots)
    os << "<circle cx=\"" << svg_number(panel.px(d[a[0]])) << "\" cy=\"" << svg_number(panel.py(d[a[1]]))
       << "\" r=\"4\"/>\n";
}

// The plane through the origin of two principal directions of 3-vectors
// (what a voting panel shows of them) and their extent there.
struct Projection_2
{
  Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY();
  double reach = 1;

  explicit Projection_2(const std::vector<Eigen::Vector3d>& x)
  {
    if(x.empty())
      return;
    const Principal_frame f(x);
    e1 = f.axes.col(0);
    e2 = f.axes.col(1);
    reach = 0;
    for(const Eigen::Vector3d& p : x)
      reach = (std::max)(reach, (std::max)(std::abs(e1.dot(p)), std::abs(e2.dot(p))));
    if(!(reach > 0))
      reach = 1;
  }
};

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_REPORT_DRAWING_H
