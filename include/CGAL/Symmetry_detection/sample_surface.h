// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H
#define CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/random.h>

#include <CGAL/Symmetry_detection/internal/component_density.h>
#include <CGAL/Symmetry_detection/internal/distinct_positions.h>
#include <CGAL/Symmetry_detection/internal/feature_corners.h>
#include <CGAL/Symmetry_detection/internal/jet_frames.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/property_map.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <numeric>
#include <optional>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/// \cond SKIP_IN_MANUAL
namespace internal {
// A point range (a container of points, e.g. `std::vector` or
// `CGAL::Point_set_3`) rather than a mesh: the overloads of the stages for
// point sets are chosen on it. CGAL's mesh types have no `iterator` type.
template <class T, class = void>
struct is_point_range : std::false_type {};
template <class T>
struct is_point_range<T, std::void_t<typename T::iterator, decltype(std::declval<const T&>().begin())> > : std::true_type {};

// The element of a point range that the i-th point is, in a region: its
// position in the range, or its index in a CGAL::Point_set_3.
template <class PointRange>
struct Point_descriptor
{
  typedef std::size_t type;
  explicit Point_descriptor(const PointRange&) {}
  type operator()(std::size_t i) const { return i; }
};
template <class Point, class Vector>
struct Point_descriptor<CGAL::Point_set_3<Point, Vector> >
{
  typedef typename CGAL::Point_set_3<Point, Vector>::Index type;
  explicit Point_descriptor(const CGAL::Point_set_3<Point, Vector>& points) : indices(points.begin(), points.end()) {}
  type operator()(std::size_t i) const { return indices[i]; }
  std::vector<type> indices;
};

// A CGAL::Point_set_3 given without a `normal_map` must have its own.
template <class PointRange, class NamedParameters>
void check_normal_map(const PointRange&, const NamedParameters&)
{
}
template <class Point, class Vector, class NamedParameters>
void check_normal_map(const CGAL::Point_set_3<Point, Vector>& points, const NamedParameters&)
{
  if(CGAL::parameters::is_default_parameter<NamedParameters, CGAL::internal_np::normal_t>::value)
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(points.has_normal_map(),
        "sample_surface: the point set has no normal map (estimate and orient normals first)");
}

// The noise at the vertices of the mesh (`vertex_noise()`), measured at at
// most 256 of them, evenly strided in the mesh's order (which moving the
// mesh keeps), among all distinct vertex positions (a triangle soup repeats
// them).
template <class ConcurrencyTag, class PolygonMesh, class VertexPointMap>
double mesh_vertex_noise(const PolygonMesh& mesh, const VertexPointMap& vpm, const Sampling_parameters& p, double scale)
{
  std::vector<Eigen::Vector3d> queries, positions;
  const std::size_t stride = (std::max<std::size_t>)(1, static_cast<std::size_t>(num_vertices(mesh)) / 256);
  for(auto v : vertices(mesh)) {
    const auto& q = get(vpm, v);
    positions.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    if((positions.size() - 1) % stride == 0)
      queries.push_back(positions.back());
  }
  auto less = [](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
  };
  std::sort(positions.begin(), positions.end(), less);
  positions.erase(std::unique(positions.begin(), positions.end()), positions.end());
  return vertex_noise<ConcurrencyTag>(queries, positions, p, scale);
}

// The noise at the points of a point set (`vertex_noise()`), measured at at
// most 256 of them, evenly strided in the input's order, on the support.
template <class ConcurrencyTag>
double point_noise(const std::vector<Eigen::Vector3d>& points, const std::vector<Eigen::Vector3d>& support,
                   const Sampling_parameters& p, double scale)
{
  std::vector<Eigen::Vector3d> queries;
  const std::size_t stride = (std::max<std::size_t>)(1, points.size() / 256);
  for(std::size_t i = 0; i < points.size(); i += stride)
    queries.push_back(points[i]);
  return vertex_noise<ConcurrencyTag>(queries, support, p, scale);
}

// The positions and unit normals of a point range (point_map, normal_map).
template <class PointRange, class NamedParameters>
void point_set_coordinates(const PointRange& points, const NamedParameters& np, std::vector<Eigen::Vector3d>& positions,
                           std::vector<Eigen::Vector3d>& normals)
{
  typedef CGAL::Point_set_processing_3_np_helper<PointRange, NamedParameters> Helper;
  static_assert(Helper::has_normal_map(), "a point set needs oriented normals (the normal_map named parameter)");
  check_normal_map(points, np);
  const auto point_map = Helper::get_const_point_map(points, np);
  const auto normal_map = Helper::get_normal_map(points, np);
  for(const auto& x : points) {
    const auto& q = get(point_map, x);
    const auto& n = get(normal_map, x);
    positions.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    normals.emplace_back(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(positions.back().allFinite() && normals.back().allFinite(),
        "sample_surface: a point or a normal has a non-finite coordinate");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(normals.back().squaredNorm() > 0,
        "sample_surface: a point has a zero normal (estimate and orient normals first)");
    normals.back().normalize();
  }
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(!positions.empty(), "sample_surface: the point set is empty");
}
// A triangle of a mesh, in double coordinates.
struct Mesh_triangle
{
  Eigen::Vector3d a, b, c, normal; // unit normal (zero for a degenerate triangle)
  double area;
};

// The triangles of `mesh` in the order of `faces(mesh)`, their corners and
// areas, checked (triangles with finite coordinates, at least one), and
// their corners' positions (`Corner_positions`); false once `progress`
// says the work is cancelled (asked every 65,536 faces: a million faces
// take a second to reach the first fit).
template <class PolygonMesh, class VertexPointMap>
bool mesh_triangles(const PolygonMesh& mesh, VertexPointMap vpm, Progress& progress, std::vector<Mesh_triangle>& triangles,
                    std::vector<std::array<Eigen::Vector3d, 3> >& corners, std::vector<double>& areas,
                    std::optional<Corner_positions>& positions)
{
  triangles.reserve(static_cast<std::size_t>(num_faces(mesh)));
  corners.reserve(triangles.capacity());
  areas.reserve(triangles.capacity());
  auto number = get(CGAL::dynamic_vertex_property_t<std::size_t>(), mesh);
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(num_vertices(mesh)));
  for(auto v : vertices(mesh)) {
    const auto& q = get(vpm, v);
    put(number, v, points.size());
    points.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  }
  std::vector<std::size_t> corner_vertex;
  corner_vertex.reserve(3 * triangles.capacity());
  for(auto f : faces(mesh)) {
    if(triangles.size() % 65536 == 65535 && !progress(0.))
      return false;
    Eigen::Vector3d p[3];
    int n = 0;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) {
      CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(n < 3,
          "sample_surface: the mesh has a face that is not a triangle (triangulate it first, e.g. with "
          "PMP::triangulate_faces())");
      corner_vertex.push_back(get(number, v));
      p[n++] = points[corner_vertex.back()];
    }
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(n == 3, "sample_surface: the mesh has a face with fewer than 3 vertices");
    CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(p[0].allFinite() && p[1].allFinite() && p[2].allFinite(),
        "sample_surface: the mesh has a non-finite vertex coordinate");
    const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = cross.norm();
    triangles.push_back({p[0], p[1], p[2], twice_area > 0 ? Eigen::Vector3d(cross / twice_area)
                                                          : Eigen::Vector3d::Zero(), 0.5 * twice_area});
    corners.push_back({p[0], p[1], p[2]});
    areas.push_back(0.5 * twice_area);
  }
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(!triangles.empty(), "sample_surface: the mesh has no face");
  positions.emplace(corner_vertex, points);
  return true;
}

// The area, area centroid and invariant scale of the triangles, into
// `result`; `cumulative` receives the running sums of the sampling weights
// (area times the component's density), and the total is returned.
inline double measure_triangles(const std::vector<Mesh_triangle>& triangles, const std::vector<double>& density,
                                Sample_set& result, std::vector<double>& cumulative)
{
  cumulative.resize(triangles.size());
  double weight = 0;
  for(std::size_t i = 0; i < triangles.size(); ++i) {
    const Mesh_triangle& t = triangles[i];
    result.area += t.area;
    weight += density[i] * t.area;
    cumulative[i] = weight;
    result.centroid += t.area * (t.a + t.b + t.c) / 3.;
  }
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(result.area > 0 && std::isfinite(result.area),
      "sample_surface: the surface has zero (or non-finite) area");
  result.centroid /= result.area;
  // E|x - m|^2 over a triangle = |g - m|^2 + sum |v_i - g|^2 / 12 (g its centroid).
  double second_moment = 0;
  for(const Mesh_triangle& t : triangles) {
    const Eigen::Vector3d g = (t.a + t.b + t.c) / 3.;
    second_moment += t.area * ((g - result.centroid).squaredNorm() +
                               ((t.a - g).squaredNorm() + (t.b - g).squaredNorm() + (t.c - g).squaredNorm()) / 12.);
  }
  result.scale = std::sqrt(second_moment / result.area);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(result.scale > 0, "sample_surface: the surface is degenerate (zero extent)");
  return weight;
}

// Random points on the triangles, a triangle drawn by its weight (the
// running sums `cumulative`, of total `weight`) and a point uniformly on it,
// with the package's own seeded generator.
class Triangle_sampler
{
public:
  Triangle_sampler(const std::vector<Mesh_triangle>& triangles, const std::vector<double>& cumulative, double weight,
                   unsigned int seed)
      : m_triangles(triangles), m_cumulative(cumulative), m_weight(weight), m_rng(seed)
  {}

  // a point, and its triangle in `face`
  Eigen::Vector3d operator()(std::size_t& face)
  {
    const double x = m_rng.uniform() * m_weight;
    face = std::min<std::size_t>(std::upper_bound(m_cumulative.begin(), m_cumulative.end(), x) - m_cumulative.begin(),
                                 m_triangles.size() - 1);
    const Mesh_triangle& t = m_triangles[face];
    const double s = std::sqrt(m_rng.uniform()), r = m_rng.uniform();
    return Eigen::Vector3d((1. - s) * t.a + s * (1. - r) * t.b + s * r * t.c);
  }

private:
  const std::vector<Mesh_triangle>& m_triangles;
  const std::vector<double>& m_cumulative;
  const double m_weight;
  Random_generator m_rng;
};

// Appends the samples at corners of sharp edges (`Feature_corners`), at most
// a quarter of the samples drawn, unless noise tilts the faces' normals by
// the sharp angle: noise of a tenth of the mean edge length already makes
// corners of random vertices on flat parts, whose votes would be the flat
// parts' continuum of near-symmetries.
template <class Triangle>
void add_corner_samples(const std::vector<Triangle>& triangles, const std::vector<std::array<Eigen::Vector3d, 3> >& corners,
                        const Corner_positions& positions, const Sampling_parameters& p, Sample_set& result)
{
  double edges = 0;
  std::vector<Eigen::Vector3d> normals;
  for(const Triangle& t : triangles) {
    edges += (t.b - t.a).norm() + (t.c - t.b).norm() + (t.a - t.c).norm();
    normals.push_back(t.normal);
  }
  if(!(result.noise.level <= 0.1 * edges / static_cast<double>(3 * triangles.size())))
    return;
  const std::vector<Sample> at_corners =
      Feature_corners(corners, positions, normals, p.sharp_angle * CGAL_PI / 180.).samples(p.n_samples / 4);
  result.samples.insert(result.samples.end(), at_corners.begin(), at_corners.end());
  result.corners = at_corners.size();
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

draws samples on the triangle mesh `mesh`, area-uniform on each connected component, estimates a local
frame and the principal curvatures at each one, and prunes those whose
principal directions are unreliable.

- *Sampling* uses the package's own generator, driven by `random_seed` only
  (CGAL 5.5's `sample_triangle_mesh()` is not reproducible): the same mesh
  and seed give the same samples on every platform and thread count, and a
  moved or scaled copy of the mesh gives the moved or scaled samples.
  The density of a connected component (triangles sharing vertex
  positions, so triangle soups count as connected) of area \f$ A \f$ is
  raised by \f$ \min(4, \sqrt{A_{max}/A}) \f$, \f$ A_{max} \f$ the largest
  component's: a copy at half the size of another gets half of its
  samples rather than a quarter, so that the votes of a similarity between
  copies of different sizes (up to 4 times) do not starve. Copies of one
  size, and connected models, are sampled uniformly in area. A component
  with more triangles per area than the largest one (a copy of one mesh at
  a smaller size) is sampled as densely as its triangles, up to as many
  samples as the largest component; what the triangles add takes together
  at most as many samples as the largest component.
- *Frames and curvatures* come from `CGAL::Monge_via_jet_fitting` on the
  nearest points of a denser sampling of the surface, drawn the same way (so that
  coarse CAD meshes with large triangles are handled like fine ones), with
  the point-count and condition-number checks that CGAL skips under `NDEBUG`.
- *Noise* is measured first, on at most 256 of the drawn samples: the
  residual of a fit is noise plus the surface's departure from a quadric,
  which grows with the neighbourhood (noise does not), so fits on
  `number_of_neighbors` and twice as many points separate the two: the
  level (`Sample_set::Noise::level`) is the median residual, counting as 0
  the samples whose residual grows by a quarter or more. Under noise the
  curvatures of a small fit are meaningless (their standard error is about
  \f$ 8\rho / (r^2 \sqrt{n}) \f$ for a residual \f$ \rho \f$ on \f$ n \f$
  points of radius \f$ r \f$), so the neighbourhood doubles, up to 1024
  points, while that error exceeds 5% of the curvature (median) and the
  residual stays the noise's (a residual that grows by half over a doubling
  is a feature, which a larger fit would blur). On a clean mesh nothing
  changes; the neighbourhood used is `Sample_set::Noise::number_of_neighbors`.
  A residual within the rounding of the coordinates (\f$ 10^{-12} \f$ of
  them) is 0, so that the planar parts of a CAD model are exact wherever it
  is placed: comparing residuals of \f$ 10^{-17} \f$ would make the
  neighbourhood depend on the placement.
  The same test on jet fits to the mesh's vertices (for at most 256 of
  them, on their nearest vertices, where those lie within 20% of the scale)
  gives the level if it is larger (divided
  by \f$ \sqrt 2 \f$: a point on a face interpolates its vertices' noise):
  a surface whose features dominate the fits of face samples (a gear's
  teeth) still shows its noise at its vertices, and the faceting of an exact
  tessellation, whose vertices lie on the shape, is no noise there.
- *Pruning* removes umbilic samples (\f$ |k_{min}| > \rho |k_{max}| \f$,
  Mitra et al. 2006), flat ones (\f$ \max |k| \cdot \mathrm{scale} < \phi \f$)
  and those whose fit is degenerate. Both tests are invariant under
  similarities of the input.
- *Corners* of sharp edges, where flat parts (all pruned) meet, carry
  samples of their own, appended after the others (`Sample_set::corners`;
  `Sample::Corner`): a vertex where three or more sharp edges meet, or two
  at an angle of less than 160 degrees, gives one sample per sharp edge
  there, whose `d_max` is the edge across the normal that the corner's sharp
  edges fix (away from their mean direction, or normal to two of them;
  oriented as the faces). An edge is sharp when its faces' normals differ by more
  than `sharp_angle`, or when it has one face or more than two; edges are
  compared by position, so a triangle soup has the corners of the mesh. A
  vertex with an edge that is neither sharp nor smooth (its normals differ by
  between a third of `sharp_angle` and `sharp_angle`) is no corner: on a
  coarse mesh of an organic shape edges of every angle meet. At most
  `number_of_samples` / 4 corner samples are kept, evenly strided in the
  order of the faces; none when the noise level exceeds a tenth of the mean
  edge length (it then tilts faces by the sharp angle).

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`: the curvature fits run in parallel with TBB;
the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles.

\param mesh the input surface
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{number_of_samples}
  \cgalParamDescription{number of samples drawn before pruning}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{2000}
\cgalParamNEnd
\cgalParamNBegin{random_seed}
  \cgalParamDescription{seed of every random choice}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{vertex_point_map}
  \cgalParamDescription{the positions of the vertices}
  \cgalParamType{a readable property map}
  \cgalParamDefault{`get(CGAL::vertex_point\, mesh)`}
\cgalParamNEnd
\cgalParamNBegin{parameters::number_of_neighbors}
  \cgalParamDescription{points in each jet fit (the smallest\, more under noise)}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{32}
\cgalParamNEnd
\cgalParamNBegin{degree_fitting}
  \cgalParamDescription{degree of the fitted jet}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{2}
\cgalParamNEnd
\cgalParamNBegin{degree_monge}
  \cgalParamDescription{degree of the Monge form}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{2}
\cgalParamNEnd
\cgalParamNBegin{parameters::umbilic_ratio}
  \cgalParamDescription{\f$ \rho \f$}
  \cgalParamType{`double`}
  \cgalParamDefault{0.75}
\cgalParamNEnd
\cgalParamNBegin{parameters::flatness_threshold}
  \cgalParamDescription{\f$ \phi \f$}
  \cgalParamType{`double`}
  \cgalParamDefault{0.05}
\cgalParamNEnd
\cgalParamNBegin{parameters::sharp_angle}
  \cgalParamDescription{angle between the normals of a sharp edge's faces\, in degrees}
  \cgalParamType{`double`}
  \cgalParamDefault{30}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1] (from the threads of its parallel loops\, one at a time\, at most every 20 ms); returning `false` cancels: the sample set returned is then empty}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre the mesh has a face, every face is a triangle, every coordinate is finite,
the total area is positive; `number_of_samples` > 0, `number_of_neighbors` at least
the jet's coefficients + 1, `umbilic_ratio` in (0, 1], `flatness_threshold` >= 0,
`sharp_angle` in (0, 180).
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<!internal::is_point_range<PolygonMesh>::value, int> = 0
#endif
          >
Sample_set sample_surface(const PolygonMesh& mesh,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Sampling_parameters p(np);
  internal::Progress progress = internal::Progress::of(np);
  const std::size_t n_samples = p.n_samples;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, mesh));

  // ---- triangles, their components' densities, area, centroid and scale ----
  std::vector<internal::Mesh_triangle> triangles;
  std::vector<std::array<Eigen::Vector3d, 3> > corners; // of the triangles, for their components
  std::vector<double> areas;
  std::optional<internal::Corner_positions> corner_positions;
  if(!internal::mesh_triangles(mesh, vpm, progress, triangles, corners, areas, corner_positions))
    return Sample_set();
  Sample_set result;
  const internal::Corner_positions& positions = *corner_positions;
  if(!progress(0.02))
    return Sample_set();
  const std::vector<double> density = internal::triangle_densities(internal::triangle_components(positions), areas);
  if(!progress(0.04))
    return Sample_set();
  std::vector<double> cumulative;
  const double weight = internal::measure_triangles(triangles, density, result, cumulative);

  // ---- area-uniform sampling of each component
  internal::Triangle_sampler draw(triangles, cumulative, weight, p.seed);
  std::vector<Sample> drawn(n_samples);
  for(Sample& s : drawn)
    s.point = draw(s.face);
  result.drawn = n_samples;

  // dense support for the jet fits (each position once: a degenerate face
  // may give the same draw again, see distinct_positions())
  const std::size_t n_support = p.support_size();
  std::vector<Eigen::Vector3d> drawn_support(n_support);
  for(Eigen::Vector3d& q : drawn_support) {
    std::size_t face;
    q = draw(face);
  }
  std::vector<internal::Jet_point> support;
  for(std::size_t i : internal::distinct_positions(n_support, [&](std::size_t i) { return drawn_support[i]; })) {
    support.push_back(internal::to_jet_point(drawn_support[i]));
    result.support.push_back(drawn_support[i]);
  }
  internal::Jet_tree tree(support.begin(), support.end());
  tree.build();
  if(!progress(0.06))
    return Sample_set();

  // ---- Monge jet fits (independent per sample: parallel when asked) --------
  std::vector<Eigen::Vector3d> orientation(n_samples);
  for(std::size_t i = 0; i < n_samples; ++i)
    orientation[i] = triangles[drawn[i].face].normal;
  // the vertices' noise, if larger: points drawn on a face interpolate it, by
  // 1/sqrt(2) on average
  const double vertex_noise = internal::mesh_vertex_noise<ConcurrencyTag>(mesh, vpm, p, result.scale) / std::sqrt(2.);
  if(!progress(0.1))
    return Sample_set();
  internal::fit_frames<ConcurrencyTag>(drawn, orientation, tree, p, result, vertex_noise, &progress);
  if(!progress(0.9))
    return Sample_set();
  add_corner_samples(triangles, corners, positions, p, result);
  progress.report(1.);
  return result;
}

/*!
\ingroup PkgSymmetryDetectionRef

the same as `sample_surface()` for a mesh, on a point set with oriented
normals (a scan, or the output of `CGAL::jet_estimate_normals()` and
`CGAL::mst_orient_normals()`).

Each point stands for the area of the disk that holds its 8 nearest
neighbours (\f$ \pi r_8^2 / 8 \f$), which makes the scale, the centroid and
the samples independent of the scan's density. The support of the jet fits
is the point set itself (each position once: the first of coincident
points), or a seeded random subset of \f$ \max(30000, 8 n) \f$ of those
points for larger sets (\f$ n \f$ the number of samples), so that the fits cover the same relative neighbourhood as on a
mesh. Samples are drawn among the support points with probability
proportional to their area, and `Sample::face` is the index of the point in
`points` (in iteration order). A point set has no edges, hence no corner
samples (`sharp_angle` is not used). The noise is also measured at the
points as at a mesh's vertices (at most 256 of them, on the support), and
that level is taken if it is larger, as is: the samples are points. At most
as many samples are drawn as there are support points (`number_of_samples`
draws of a smaller set would repeat its points).

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\tparam PointRange a model of `ConstRange` (it must have an `iterator` type)

\param points the input points
\param np the named parameters of `sample_surface()` for a mesh (but `vertex_point_map`), and:
\cgalNamedParamsBegin
\cgalParamNBegin{point_map}
  \cgalParamDescription{the positions}
  \cgalParamType{a readable property map of the range's value type}
  \cgalParamDefault{`CGAL::Identity_property_map`}
\cgalParamNEnd
\cgalParamNBegin{normal_map}
  \cgalParamDescription{the oriented normals}
  \cgalParamType{a readable property map of the range's value type}
  \cgalParamDefault{required}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre there is a point, every coordinate of the points and normals is finite, no
normal is zero, the points do not all coincide; the parameters as for a mesh.
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PointRange,
          class NamedParameters = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , std::enable_if_t<internal::is_point_range<PointRange>::value, int> = 0
#endif
          >
Sample_set sample_surface(const PointRange& points,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  const internal::Sampling_parameters p(np);
  std::vector<Eigen::Vector3d> position, normal;
  internal::point_set_coordinates(points, np, position, normal);

  // the support: every point, or a seeded random subset (partial
  // Fisher-Yates), of the points at distinct positions (the first of the
  // points at each: see distinct_positions())
  internal::Random_generator rng(p.seed);
  std::vector<std::size_t> ids =
      internal::distinct_positions(position.size(), [&](std::size_t i) { return position[i]; });
  if(ids.size() > p.support_size()) {
    for(std::size_t k = 0; k < p.support_size(); ++k)
      std::swap(ids[k], ids[k + rng.index(ids.size() - k)]);
    ids.resize(p.support_size());
    std::sort(ids.begin(), ids.end());
  }
  internal::Progress progress = internal::Progress::of(np);
  Sample_set result;
  std::vector<internal::Jet_point> support;
  for(std::size_t id : ids) {
    support.push_back(internal::to_jet_point(position[id]));
    result.support.push_back(position[id]);
  }
  internal::Jet_tree tree(support.begin(), support.end());
  tree.build();

  // the area each support point stands for
  const unsigned int k_area = static_cast<unsigned int>((std::min<std::size_t>)(8, ids.size() - 1));
  std::vector<double> area(ids.size(), 0.);
  if(k_area > 0) {
    std::vector<std::size_t> slots(ids.size());
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t i) {
      internal::Jet_search search(tree, support[i], k_area + 1);
      double r2 = 0;
      for(const auto& neighbor : search)
        r2 = (std::max)(r2, neighbor.second);
      area[i] = CGAL_PI * r2 / k_area;
      return true;
    });
  }
  std::vector<double> cumulative(ids.size());
  for(std::size_t i = 0; i < ids.size(); ++i) {
    result.area += area[i];
    cumulative[i] = result.area;
    result.centroid += area[i] * result.support[i];
  }
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(result.area > 0 && std::isfinite(result.area),
      "sample_surface: the points span no area (all coincide, or too few)");
  result.centroid /= result.area;
  double second_moment = 0;
  for(std::size_t i = 0; i < ids.size(); ++i)
    second_moment += area[i] * (result.support[i] - result.centroid).squaredNorm();
  result.scale = std::sqrt(second_moment / result.area);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(result.scale > 0,
      "sample_surface: the point set is degenerate (zero extent)");

  // samples among the support points, in proportion to their area; no more
  // than there are points: more draws would only repeat them, and the pairs
  // of repeats cost as the square of the draws (59 points took 8.5 s, for
  // a million votes)
  const std::size_t n_samples = (std::min)(p.n_samples, ids.size());
  std::vector<Sample> drawn(n_samples);
  std::vector<Eigen::Vector3d> orientation(n_samples);
  for(std::size_t k = 0; k < n_samples; ++k) {
    const double x = rng.uniform() * result.area;
    const std::size_t i = (std::min<std::size_t>)(std::upper_bound(cumulative.begin(), cumulative.end(), x) - cumulative.begin(),
                                                  ids.size() - 1);
    drawn[k].point = result.support[i];
    drawn[k].face = ids[i];
    orientation[k] = normal[ids[i]];
  }
  result.drawn = n_samples;
  // the points' noise measured as a mesh's vertices' is, if larger (the
  // samples are points: not scaled): on a gear's noisy vertices at a
  // quarter of an edge, the samples' fits see its teeth and measure none
  const double point_noise = internal::point_noise<ConcurrencyTag>(position, result.support, p, result.scale);
  if(!progress(0.1))
    return Sample_set();
  internal::fit_frames<ConcurrencyTag>(drawn, orientation, tree, p, result, point_noise, &progress);
  if(!progress.report(1.))
    return Sample_set();
  return result;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H
