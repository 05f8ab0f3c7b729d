// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_WRITE_REPORT_SVG_H
#define CGAL_SYMMETRY_DETECTION_WRITE_REPORT_SVG_H

#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/Symmetry_kind.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/region_labels.h>
#include <CGAL/Symmetry_detection/internal/report_drawing.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <ostream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class P>
Eigen::Vector3d eigen_point(const P& p)
{
  return Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

// What symmetry `s` shows in the views (principal frame): its plane cut to
// the box of its region and image, its axis cut to it, its vector from the
// region's centre to the image's, or its centre.
template <class Symmetry>
Overlay overlay_of(const Symmetry& s, const std::vector<Eigen::Vector3d>& region,
                   const std::vector<Eigen::Vector3d>& image, const Principal_frame& frame)
{
  Overlay o;
  if(region.empty())
    return o;
  const auto box = support_box(region, image, frame);
  if(const auto plane = s.plane())
    o.polygon = plane_in_box(frame.local(eigen_point(plane->point())),
                             frame.axes.transpose() * eigen_point(plane->orthogonal_vector()).normalized(), box.first,
                             box.second);
  if(const auto axis = s.axis()) {
    Eigen::Vector3d a, b;
    if(line_in_box(frame.local(eigen_point(axis->point())),
                   frame.axes.transpose() * eigen_point(axis->to_vector()).normalized(), box.first, box.second, a, b))
      o.segments.emplace_back(a, b);
  }
  if(const auto center = s.center())
    o.dots.push_back(frame.local(eigen_point(*center)));
  if(s.kind() == Symmetry_kind::translation || (s.kind() == Symmetry_kind::similarity && !s.axis())) {
    Eigen::Vector3d from = Eigen::Vector3d::Zero(), to = Eigen::Vector3d::Zero();
    for(const Eigen::Vector3d& p : region)
      from += frame.local(p);
    for(const Eigen::Vector3d& p : image)
      to += frame.local(p);
    from /= double(region.size());
    to /= double(image.size());
    o.segments.emplace_back(from, to);
    o.dots.push_back(to);
  }
  return o;
}

// The symmetry of each mode: the nearest one (within 0.5) to its vote
// nearest to its centre, in the cloud's normalised coordinates (the
// Frobenius distance of the 3x4 blocks, to the symmetry's matrix or its
// inverse's; a refined symmetry lies off its raw mode), else -1.
template <class Symmetry>
std::vector<int> symmetry_of_modes(const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                                   const std::vector<Symmetry>& symmetries)
{
  const Eigen::Matrix4d N = cloud.normalization, N_inverse = N.inverse();
  auto form = [&](const Eigen::Matrix4d& M) { return Eigen::Matrix<double, 3, 4>((N * M * N_inverse).topRows<3>()); };
  std::vector<Eigen::Matrix<double, 3, 4> > forms;
  for(const Symmetry& s : symmetries) {
    forms.push_back(form(s.matrix()));
    forms.push_back(form(s.matrix().inverse()));
  }
  std::vector<int> of(clusters.size(), -1);
  for(std::size_t c = 0; c < clusters.size(); ++c) {
    const std::vector<std::size_t>& members = clusters[c].members;
    if(members.empty())
      continue;
    const std::size_t* nearest = &members.front();
    for(const std::size_t& i : members)
      if((cloud.transformations[i].log - clusters[c].center).squaredNorm() <
         (cloud.transformations[*nearest].log - clusters[c].center).squaredNorm())
        nearest = &i;
    const Eigen::Matrix<double, 3, 4> v = form(cloud.transformations[*nearest].matrix);
    double best = 0.5;
    for(std::size_t f = 0; f < forms.size(); ++f)
      if((v - forms[f]).norm() < best) {
        best = (v - forms[f]).norm();
        of[c] = static_cast<int>(f / 2);
      }
  }
  return of;
}

// The votes the panels show and the symmetry of each: that of the first
// mode (by decreasing votes) that holds it, else -1. The first
// `most_of_each` votes of each symmetry are shown, and every k-th of the
// others, at most `most`.
template <class Symmetry>
void shown_votes(const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                 const std::vector<Symmetry>& symmetries, std::size_t most, std::size_t most_of_each,
                 std::vector<std::size_t>& shown, std::vector<int>& symmetry_of)
{
  const std::size_t n = cloud.transformations.size();
  std::vector<int> of(n, -1);
  const std::vector<int> mode = symmetry_of_modes(cloud, clusters, symmetries);
  for(std::size_t c = 0; c < clusters.size(); ++c)
    if(mode[c] >= 0)
      for(std::size_t i : clusters[c].members)
        if(i < n && of[i] < 0)
          of[i] = mode[c];
  const std::size_t stride = (std::max<std::size_t>)(1, (n + most - 1) / most);
  std::vector<std::size_t> count(symmetries.size(), 0);
  for(std::size_t i = 0; i < n; ++i)
    if(of[i] >= 0 ? count[of[i]]++ < most_of_each : i % stride == 0) {
      shown.push_back(i);
      symmetry_of.push_back(of[i]);
    }
}

// A voting panel: the shown votes' part (0: omega, the first three
// coordinates of a log-vector; 1: u, the next three) projected on the plane
// of its two principal directions; the grey ones drawn here, the others by
// draw_votes_of() in their symmetry's group.
inline Projection_2 vote_projection(const Transformation_cloud& cloud, const std::vector<std::size_t>& shown, int part)
{
  std::vector<Eigen::Vector3d> x;
  for(std::size_t i : shown)
    x.push_back(cloud.transformations[i].log.template segment<3>(3 * part));
  return Projection_2(x);
}

inline void draw_vote(std::ostream& os, const Transformation_cloud& cloud, std::size_t i, int part,
                      const Projection_2& projection, const Panel& panel, bool grey)
{
  const Eigen::Vector3d x = cloud.transformations[i].log.template segment<3>(3 * part);
  const double u = projection.e1.dot(x), v = projection.e2.dot(x);
  if(grey)
    os << "<rect x=\"" << svg_number(panel.px(u) - 0.7) << "\" y=\"" << svg_number(panel.py(v) - 0.7)
       << "\" width=\"1.4\" height=\"1.4\"/>\n";
  else
    os << "<circle cx=\"" << svg_number(panel.px(u)) << "\" cy=\"" << svg_number(panel.py(v)) << "\" r=\"1.6\"/>\n";
}

inline void draw_vote_panel(std::ostream& os, const Transformation_cloud& cloud, const std::vector<std::size_t>& shown,
                            const std::vector<int>& symmetry_of, int part, const Projection_2& projection,
                            const Panel& panel)
{
  os << "<rect x=\"" << svg_number(panel.x) << "\" y=\"" << svg_number(panel.y) << "\" width=\""
     << svg_number(panel.size) << "\" height=\"" << svg_number(panel.size) << "\" fill=\"white\" stroke=\"#ccc\"/>\n";
  os << "<g stroke=\"#ddd\"><line x1=\"" << svg_number(panel.x) << "\" y1=\"" << svg_number(panel.py(0)) << "\" x2=\""
     << svg_number(panel.x + panel.size) << "\" y2=\"" << svg_number(panel.py(0)) << "\"/><line x1=\""
     << svg_number(panel.px(0)) << "\" y1=\"" << svg_number(panel.y) << "\" x2=\"" << svg_number(panel.px(0))
     << "\" y2=\"" << svg_number(panel.y + panel.size) << "\"/>";
  if(part == 0 && projection.reach <= M_PI * (1 + 1e-9)) // the ball |omega| <= pi of rotation vectors
    os << "<circle cx=\"" << svg_number(panel.px(0)) << "\" cy=\"" << svg_number(panel.py(0)) << "\" r=\""
       << svg_number(panel.px(M_PI) - panel.px(0)) << "\" fill=\"none\"/>";
  os << "</g>\n<g fill=\"#999\" fill-opacity=\"0.4\">\n";
  for(std::size_t k = 0; k < shown.size(); ++k)
    if(symmetry_of[k] < 0)
      draw_vote(os, cloud, shown[k], part, projection, panel, true);
  os << "</g>\n";
}

// The cluster-size curve (the paper's Fig. 6): the modes' vote counts, over
// the most voted one's, in decreasing order (the first 80).
inline void draw_cluster_curve(std::ostream& os, const std::vector<Cluster>& clusters, const Panel& panel)
{
  std::vector<double> size;
  for(const Cluster& c : clusters)
    size.push_back(double(c.members.size()));
  std::sort(size.begin(), size.end(), [](double a, double b) { return a > b; });
  const std::size_t n = (std::min<std::size_t>)(80, size.size());
  const double left = panel.x + 40, right = panel.x + panel.size - 10, top = panel.y + 10,
               bottom = panel.y + panel.size - 30;
  os << "<rect x=\"" << svg_number(panel.x) << "\" y=\"" << svg_number(panel.y) << "\" width=\""
     << svg_number(panel.size) << "\" height=\"" << svg_number(panel.size) << "\" fill=\"white\" stroke=\"#ccc\"/>\n";
  os << "<g stroke=\"#999\"><line x1=\"" << svg_number(left) << "\" y1=\"" << svg_number(bottom) << "\" x2=\""
     << svg_number(right) << "\" y2=\"" << svg_number(bottom) << "\"/><line x1=\"" << svg_number(left) << "\" y1=\""
     << svg_number(top) << "\" x2=\"" << svg_number(left) << "\" y2=\"" << svg_number(bottom) << "\"/></g>\n";
  os << "<g font-size=\"11\" fill=\"#555\"><text x=\"" << svg_number(left - 6) << "\" y=\"" << svg_number(top + 4)
     << "\" text-anchor=\"end\">1</text><text x=\"" << svg_number(left - 6) << "\" y=\"" << svg_number(bottom + 4)
     << "\" text-anchor=\"end\">0</text><text x=\"" << svg_number(0.5 * (left + right)) << "\" y=\""
     << svg_number(bottom + 20) << "\" text-anchor=\"middle\">modes by votes (" << n << " of " << size.size()
     << ")</text></g>\n";
  if(n == 0)
    return;
  auto x = [&](std::size_t k) { return left + (right - left) * (n > 1 ? double(k) / double(n - 1) : 0.5); };
  auto y = [&](std::size_t k) { return bottom - (bottom - top) * size[k] / size[0]; };
  os << "<polyline fill=\"none\" stroke=\"#2a6fb0\" stroke-width=\"1.5\" points=\"";
  for(std::size_t k = 0; k < n; ++k)
    os << (k ? " " : "") << svg_number(x(k)) << "," << svg_number(y(k));
  os << "\"/>\n<g fill=\"#2a6fb0\">\n";
  for(std::size_t k = 0; k < n; ++k)
    os << "<circle cx=\"" << svg_number(x(k)) << "\" cy=\"" << svg_number(y(k)) << "\" r=\"2\"/>\n";
  os << "</g>\n";
}

inline void panel_title(std::ostream& os, const Panel& panel, const std::string& title)
{
  os << "<text x=\"" << svg_number(panel.x + 4) << "\" y=\"" << svg_number(panel.y - 6) << "\">" << svg_text(title)
     << "</text>\n";
}

// Every k-th point of a point set, at most `most` (a picture of dots).
inline void thin_points(Report_input& in, std::size_t most)
{
  if(!in.triangles.empty() || in.points.size() <= most)
    return;
  const std::size_t stride = (in.points.size() + most - 1) / most;
  std::vector<Eigen::Vector3d> points;
  std::vector<CGAL::IO::Color> colors;
  for(std::size_t i = 0; i < in.points.size(); i += stride) {
    points.push_back(in.points[i]);
    colors.push_back(in.colors[i]);
  }
  in.points.swap(points);
  in.colors.swap(colors);
}

// The report's layout: three panels in each of two rows, the legend below
// in three columns.
struct Report_layout
{
  static constexpr double S = 360, gap = 20, W = 3 * S + 4 * gap, row1 = 70, row2 = row1 + S + 50,
                          legend = row2 + S + 30;
  Panel views[3], omega, u, curve;
  double height;

  Report_layout(double reach, double omega_reach, double u_reach, std::size_t symmetries)
      : views{{gap, row1, S, reach}, {2 * gap + S, row1, S, reach}, {3 * gap + 2 * S, row1, S, reach}},
        omega{gap, row2, S, omega_reach}, u{2 * gap + S, row2, S, u_reach}, curve{3 * gap + 2 * S, row2, S, 1.},
        height(legend + 20 * double((symmetries + 2) / 3) + 20)
  {}
  double legend_x(std::size_t k) const { return gap + double(k % 3) * (S + gap); }
  double legend_y(std::size_t k) const { return legend + 20 * double(k / 3); }
};

// The SVG element, the title and the clip paths of the views.
inline void write_header(std::ostream& os, const Report_layout& L, const std::string& title,
                         const std::string& subtitle)
{
  os << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\""
     << svg_number(L.W) << "\" height=\"" << svg_number(L.height) << "\" viewBox=\"0 0 " << svg_number(L.W) << " "
     << svg_number(L.height) << "\" font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" "
     << "fill=\"white\"/>\n<text x=\"" << svg_number(L.gap) << "\" y=\"28\" font-size=\"17\">" << svg_text(title)
     << "</text>\n<text x=\"" << svg_number(L.gap) << "\" y=\"48\" fill=\"#555\">" << svg_text(subtitle)
     << "</text>\n";
  os << "<defs>";
  for(int k = 0; k < 3; ++k)
    os << "<clipPath id=\"view-" << k << "\"><rect x=\"" << svg_number(L.views[k].x) << "\" y=\""
       << svg_number(L.views[k].y) << "\" width=\"" << svg_number(L.S) << "\" height=\"" << svg_number(L.S)
       << "\"/></clipPath>";
  os << "</defs>\n";
}

// Symmetry k's group: its plane, axis or vector in each view, its votes in
// both voting panels, its line of the legend.
template <class Symmetry>
void write_symmetry(std::ostream& os, std::size_t k, const Symmetry& s, const Overlay& overlay,
                    const Transformation_cloud& cloud, const std::vector<std::size_t>& shown,
                    const std::vector<int>& symmetry_of, const Projection_2& omega, const Projection_2& u,
                    const Report_layout& L)
{
  const std::string color = svg_color(region_color(k, false));
  os << "<g class=\"symmetry\" id=\"symmetry-" << k << "\" fill=\"" << color << "\" stroke=\"" << color << "\">\n";
  for(int v = 0; v < 3; ++v) {
    os << "<g clip-path=\"url(#view-" << v << ")\">\n";
    draw_overlay(os, overlay, L.views[v], v);
    os << "</g>\n";
  }
  os << "<g stroke=\"none\">\n";
  for(std::size_t i = 0; i < shown.size(); ++i)
    if(symmetry_of[i] == static_cast<int>(k)) {
      draw_vote(os, cloud, shown[i], 0, omega, L.omega, false);
      draw_vote(os, cloud, shown[i], 1, u, L.u, false);
    }
  const double x = L.legend_x(k), y = L.legend_y(k);
  os << "<rect x=\"" << svg_number(x) << "\" y=\"" << svg_number(y - 11) << "\" width=\"12\" height=\"12\"/>\n"
     << "<text x=\"" << svg_number(x + 18) << "\" y=\"" << svg_number(y) << "\" fill=\"#222\">" << k << " "
     << to_string(s.kind()) << ", " << svg_number(100 * s.area_ratio()) << "% of the area, "
     << (s.is_composed() ? std::string("composed") : std::to_string(s.votes()) + " votes") << "</text>\n</g>\n</g>\n";
}

// The report: the views of the input, the two voting panels, the cluster
// curve; then one group per symmetry (fill and stroke its colour) with what
// it shows in each view, its votes and its line of the legend.
template <class Symmetry>
bool write_report(std::ostream& os, Report_input in, const std::vector<Symmetry>& symmetries,
                  const Transformation_cloud& cloud, const std::vector<Cluster>& clusters, const std::string& input_name)
{
  std::vector<Eigen::Vector3d> all = in.points;
  for(const auto& t : in.triangles)
    all.insert(all.end(), t.begin(), t.end());
  const Principal_frame frame(all);
  std::vector<Overlay> overlays;
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    overlays.push_back(overlay_of(symmetries[k], in.region_points[k], in.image_points[k], frame));
  const std::string subtitle = std::to_string(in.triangles.empty() ? in.points.size() : in.triangles.size()) +
                               (in.triangles.empty() ? " points" : " faces") + ", " +
                               std::to_string(cloud.transformations.size()) + " votes, " +
                               std::to_string(clusters.size()) + " modes; regions in their colour, their images lighter";
  decimate(in, 8000);
  thin_points(in, 8000);
  std::vector<std::size_t> shown;
  std::vector<int> symmetry_of;
  shown_votes(cloud, clusters, symmetries, 8000, 500, shown, symmetry_of);
  const Projection_2 omega = vote_projection(cloud, shown, 0), u = vote_projection(cloud, shown, 1);
  const Report_layout L(frame.reach, omega.reach, u.reach, symmetries.size());

  write_header(os, L, input_name + ": " + std::to_string(symmetries.size()) + " symmetries", subtitle);
  const char* view_names[3] = {"along the least principal axis", "along the middle principal axis",
                               "along the greatest principal axis"};
  for(int k = 0; k < 3; ++k) {
    panel_title(os, L.views[k], view_names[k]);
    draw_view(os, in, frame, L.views[k], k);
  }
  panel_title(os, L.omega, "votes: rotation part \xCF\x89 (principal plane)");
  draw_vote_panel(os, cloud, shown, symmetry_of, 0, omega, L.omega);
  panel_title(os, L.u, "votes: translation part u (principal plane)");
  draw_vote_panel(os, cloud, shown, symmetry_of, 1, u, L.u);
  panel_title(os, L.curve, "cluster sizes (votes / most voted)");
  draw_cluster_curve(os, clusters, L.curve);
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    write_symmetry(os, k, symmetries[k], overlays[k], cloud, shown, symmetry_of, omega, u, L);
  os << "</svg>\n";
  return bool(os);
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

writes a self-contained SVG report of what was found on the triangle mesh
`mesh` to `os`:
- the mesh drawn in three views, along the principal axes of its vertices
  (so the picture turns with the input), each symmetry's region in its
  colour and its image in a lighter shade (as `write_regions_PLY()` colours
  them), with the mirror planes and rotation axes drawn across the regions
  and their images, translations as arrows and centres of point
  reflections as dots. The mesh is drawn with the painter's algorithm, on a
  copy decimated to at most 8,000 triangles (vertex clustering) when it is
  larger;
- the voting space: the votes' rotation part \f$ \omega \f$ and translation
  part \f$ u \f$ (the first and the next three coordinates of their
  log-vectors), each projected on the plane of its two principal
  directions, the votes of each mode in the colour of its symmetry: the
  one nearest (within 0.5) to the mode's vote nearest to its centre, in
  the cloud's normalised coordinates (the Frobenius distance of their 3x4
  blocks, to the symmetry's matrix or its inverse's); the votes of other
  modes, and of none, grey. The first 500 votes of each symmetry are
  drawn, and of the grey ones at most 8,000, evenly strided;
- the cluster-size curve: the vote counts of the modes, over the largest,
  in decreasing order (the first 80; the paper's Fig. 6).

Each symmetry is one group `<g class="symmetry" id="symmetry-K">` of its
colour, holding its planes, axes and vectors, its votes and its line of the
legend.

\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles
\tparam GeomTraits, FaceDescriptor those of the symmetries: `extract_symmetries()` on `mesh`

\param os the output stream
\param mesh the input of the stages
\param symmetries the output of `extract_symmetries()` (or `detect_symmetries()`), or a part of it, in its order
\param cloud the output of `pair_samples()` they came from
\param clusters the output of `cluster_transformations()` on `cloud`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{vertex_point_map}
  \cgalParamDescription{the points of `mesh`}
  \cgalParamType{a readable property map whose value type is `GeomTraits::Point_3`}
  \cgalParamDefault{`get(CGAL::vertex_point\, mesh)`}
\cgalParamNEnd
\cgalNamedParamsEnd

\returns whether the writing succeeded
*/
template <class PolygonMesh, class GeomTraits, class FaceDescriptor,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
bool write_report_SVG(std::ostream& os, const PolygonMesh& mesh,
                      const std::vector<Symmetry<GeomTraits, FaceDescriptor> >& symmetries,
                      const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));
  const internal::Labelled_mesh<GeomTraits> labelled(mesh, vpm, symmetries);
  const auto& m = labelled.mesh;
  internal::Report_input in;
  for(auto f : faces(m)) {
    const auto h = m.halfedge(f);
    in.triangles.push_back({{internal::eigen_point(m.point(m.source(h))), internal::eigen_point(m.point(m.target(h))),
                             internal::eigen_point(m.point(m.target(m.next(h))))}});
    in.colors.push_back(labelled.labels.color(static_cast<std::size_t>(f)));
  }
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    in.region_points.emplace_back();
    in.image_points.emplace_back();
    const auto A = symmetries[k].transformation();
    for(std::size_t e : labelled.labels.regions[k]) {
      in.region_points.back().push_back(internal::eigen_point(labelled.centroid(e)));
      in.image_points.back().push_back(internal::eigen_point(A.transform(labelled.centroid(e))));
    }
  }
  return internal::write_report(os, std::move(in), symmetries, cloud, clusters, "mesh");
}

/*!
\ingroup PkgSymmetryDetectionRef

writes a self-contained SVG report of what was found on a point set to
`os`: as `write_report_SVG()` for a mesh, the points drawn as dots (at most
8,000, evenly strided) coloured as `write_regions_PLY()` colours them.

\tparam PointRange a model of `ConstRange`, the input of the stages
\tparam GeomTraits, Index those of the symmetries

\param os the output stream
\param points the input of the stages
\param symmetries the output of `extract_symmetries()` (or `detect_symmetries()`), or a part of it, in its order
\param cloud the output of `pair_samples()` they came from
\param clusters the output of `cluster_transformations()` on `cloud`
\param np `point_map`, as for `detect_symmetries()`

\returns whether the writing succeeded
*/
template <class PointRange, class GeomTraits, class Index,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
bool write_report_SVG(std::ostream& os, const PointRange& points,
                      const std::vector<Symmetry<GeomTraits, Index> >& symmetries,
                      const Transformation_cloud& cloud, const std::vector<Cluster>& clusters,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> Helper;
  const internal::Labelled_points<GeomTraits> labelled(points, Helper::get_const_point_map(points, np), symmetries);
  internal::Report_input in;
  for(std::size_t i = 0; i < labelled.points.size(); ++i) {
    in.points.push_back(internal::eigen_point(labelled.points[i]));
    in.colors.push_back(labelled.labels.color(i));
  }
  for(std::size_t k = 0; k < symmetries.size(); ++k) {
    in.region_points.emplace_back();
    in.image_points.emplace_back();
    const auto A = symmetries[k].transformation();
    for(std::size_t e : labelled.labels.regions[k]) {
      in.region_points.back().push_back(in.points[e]);
      in.image_points.back().push_back(internal::eigen_point(A.transform(labelled.points[e])));
    }
  }
  return internal::write_report(os, std::move(in), symmetries, cloud, clusters, "point set");
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_WRITE_REPORT_SVG_H
