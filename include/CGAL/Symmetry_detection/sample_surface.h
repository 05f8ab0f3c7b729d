// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H
#define CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H

#include <CGAL/Symmetry_detection/Sample_set.h>
#include <CGAL/Symmetry_detection/Symmetry_traits_3.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/random.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

draws area-uniform samples on the triangle mesh `mesh`, estimates a local
frame and the principal curvatures at each one, and prunes those whose
principal directions are unreliable.

- *Sampling* uses the package's own generator, driven by `random_seed` only
  (CGAL 5.5's `sample_triangle_mesh()` is not reproducible): the same mesh
  and seed give the same samples on every platform and thread count, and a
  moved or scaled copy of the mesh gives the moved or scaled samples.
- *Frames and curvatures* come from `CGAL::Monge_via_jet_fitting` on the
  nearest points of a denser area-uniform sampling of the surface (so that
  coarse CAD meshes with large triangles are handled like fine ones), with
  the point-count and condition-number checks that CGAL skips under `NDEBUG`.
- *Pruning* removes umbilic samples (\f$ |k_{min}| > \rho |k_{max}| \f$,
  Mitra et al. 2006), flat ones (\f$ \max |k| \cdot \mathrm{scale} < \phi \f$)
  and those whose fit is degenerate. Both tests are invariant under
  similarities of the input.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`: the curvature fits run in parallel with TBB;
the result does not depend on it.
\tparam PolygonMesh a model of `FaceListGraph` whose faces are triangles.

\param mesh the input surface
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParam{`number_of_samples`, number of samples drawn before pruning, `std::size_t`, 2000}
\cgalParam{`random_seed`, seed of every random choice, `unsigned int`, 0}
\cgalParam{`vertex_point_map`, the positions of the vertices, a readable property map, `get(CGAL::vertex_point\, mesh)`}
\cgalParam{`parameters::number_of_neighbors`, points in each jet fit, `std::size_t`, 32}
\cgalParam{`degree_fitting`, degree of the fitted jet, `std::size_t`, 2}
\cgalParam{`degree_monge`, degree of the Monge form, `std::size_t`, 2}
\cgalParam{`parameters::umbilic_ratio`, \f$ \rho \f$, `double`, 0.75}
\cgalParam{`parameters::flatness_threshold`, \f$ \phi \f$, `double`, 0.05}
\cgalNamedParamsEnd

\throws std::invalid_argument if the mesh has no face, a face that is not a
triangle, a non-finite coordinate or zero total area, or a parameter is out of range.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class PolygonMesh,
          class NamedParameters = CGAL::parameters::Default_named_parameters>
Sample_set sample_surface(const PolygonMesh& mesh,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  const std::size_t n_samples = choose_parameter(get_parameter(np, CGAL::internal_np::number_of_samples), parameters::defaults::number_of_samples);
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  const std::size_t n_neighbors = choose_parameter(get_parameter(np, internal_np::number_of_neighbors), parameters::defaults::number_of_neighbors);
  const std::size_t degree_fitting = choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), 2);
  const std::size_t degree_monge = choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge), 2);
  const double umbilic_ratio = choose_parameter(get_parameter(np, internal_np::umbilic_ratio), parameters::defaults::umbilic_ratio);
  const double flatness = choose_parameter(get_parameter(np, internal_np::flatness_threshold), parameters::defaults::flatness_threshold);
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));

  if(n_samples == 0)
    throw std::invalid_argument("sample_surface: number_of_samples must be positive");
  if(degree_monge < 1 || degree_fitting < degree_monge || degree_fitting > 4)
    throw std::invalid_argument("sample_surface: need 1 <= degree_monge <= degree_fitting <= 4");
  const std::size_t min_points = (degree_fitting + 1) * (degree_fitting + 2) / 2;
  if(n_neighbors < min_points + 1)
    throw std::invalid_argument("sample_surface: number_of_neighbors is too small for the jet degree");
  if(!(umbilic_ratio > 0 && umbilic_ratio <= 1) || !(flatness >= 0))
    throw std::invalid_argument("sample_surface: umbilic_ratio must be in (0, 1], flatness_threshold >= 0");

  // ---- triangles, areas, centroid and invariant scale ----------------------
  struct Triangle { Eigen::Vector3d a, b, c, normal; double area; };
  std::vector<Triangle> triangles;
  for(auto f : faces(mesh)) {
    Eigen::Vector3d p[3];
    int n = 0;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh)) {
      if(n == 3)
        throw std::invalid_argument("sample_surface: the mesh has a face that is not a triangle "
                                    "(triangulate it first, e.g. with PMP::triangulate_faces())");
      const auto& q = get(vpm, v);
      p[n++] = Eigen::Vector3d(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    }
    if(n != 3)
      throw std::invalid_argument("sample_surface: the mesh has a face with fewer than 3 vertices");
    if(!(p[0].allFinite() && p[1].allFinite() && p[2].allFinite()))
      throw std::invalid_argument("sample_surface: the mesh has a non-finite vertex coordinate");
    const Eigen::Vector3d cross = (p[1] - p[0]).cross(p[2] - p[0]);
    const double twice_area = cross.norm();
    triangles.push_back({p[0], p[1], p[2], twice_area > 0 ? Eigen::Vector3d(cross / twice_area)
                                                          : Eigen::Vector3d::Zero(), 0.5 * twice_area});
  }
  if(triangles.empty())
    throw std::invalid_argument("sample_surface: the mesh has no face");

  Sample_set result;
  std::vector<double> cumulative(triangles.size());
  for(std::size_t i = 0; i < triangles.size(); ++i) {
    const Triangle& t = triangles[i];
    result.area += t.area;
    cumulative[i] = result.area;
    result.centroid += t.area * (t.a + t.b + t.c) / 3.;
  }
  if(!(result.area > 0) || !std::isfinite(result.area))
    throw std::invalid_argument("sample_surface: the surface has zero (or non-finite) area");
  result.centroid /= result.area;
  // E|x - m|^2 over a triangle = |g - m|^2 + sum |v_i - g|^2 / 12 (g its centroid).
  double second_moment = 0;
  for(const Triangle& t : triangles) {
    const Eigen::Vector3d g = (t.a + t.b + t.c) / 3.;
    second_moment += t.area * ((g - result.centroid).squaredNorm() +
                               ((t.a - g).squaredNorm() + (t.b - g).squaredNorm() + (t.c - g).squaredNorm()) / 12.);
  }
  result.scale = std::sqrt(second_moment / result.area);
  if(!(result.scale > 0))
    throw std::invalid_argument("sample_surface: the surface is degenerate (zero extent)");

  // ---- area-uniform sampling with our own seeded generator ------------------
  internal::Random_generator rng(seed);
  auto draw = [&](std::size_t& face) {
    const double x = rng.uniform() * result.area;
    face = std::min<std::size_t>(std::upper_bound(cumulative.begin(), cumulative.end(), x) - cumulative.begin(),
                                 triangles.size() - 1);
    const Triangle& t = triangles[face];
    const double s = std::sqrt(rng.uniform()), r = rng.uniform();
    return Eigen::Vector3d((1. - s) * t.a + s * (1. - r) * t.b + s * r * t.c);
  };
  std::vector<Sample> drawn(n_samples);
  for(Sample& s : drawn)
    s.point = draw(s.face);
  result.drawn = n_samples;

  // Dense support for the jet fits: k nearest neighbours in it cover a disk
  // whose radius is proportional to sqrt(area / density): scale invariant.
  const std::size_t n_support = (std::max<std::size_t>)(30000, 8 * n_samples);
  typedef CGAL::Simple_cartesian<double> Local_kernel;
  typedef Local_kernel::Point_3 Local_point;
  typedef CGAL::Search_traits_3<Local_kernel> Search_traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Search_traits> Neighbor_search;
  typedef Neighbor_search::Tree Tree;
  std::vector<Local_point> support;
  support.reserve(n_support);
  result.support.reserve(n_support);
  for(std::size_t i = 0; i < n_support; ++i) {
    std::size_t face;
    const Eigen::Vector3d p = draw(face);
    support.emplace_back(p.x(), p.y(), p.z());
    result.support.push_back(p);
  }
  Tree tree(support.begin(), support.end());
  tree.build();

  // ---- Monge jet fits (independent per sample: parallel when asked) --------
  enum Status { KEPT, UMBILIC, FLAT, DEGENERATE };
  std::vector<int> status(n_samples, DEGENERATE);
  std::vector<std::size_t> indices(n_samples);
  for(std::size_t i = 0; i < n_samples; ++i)
    indices[i] = i;
  typedef CGAL::Monge_via_jet_fitting<Local_kernel> Monge_fitting;
  CGAL::for_each<ConcurrencyTag>(indices, [&](std::size_t i) {
    Sample& s = drawn[i];
    const Local_point query(s.point.x(), s.point.y(), s.point.z());
    std::vector<Local_point> points;
    points.reserve(n_neighbors + 1);
    points.push_back(query); // the fitting origin must come first
    Neighbor_search search(tree, query, static_cast<unsigned int>(n_neighbors));
    for(const auto& neighbor : search)
      if(neighbor.second > 0)
        points.push_back(neighbor.first);
    if(points.size() < min_points + 1)
      return true;
    Monge_fitting fitting;
    const typename Monge_fitting::Monge_form form =
        fitting(points.begin(), points.end(), degree_fitting, degree_monge);
    const double condition = fitting.condition_number();
    if(!std::isfinite(condition) || condition > 1e12)
      return true;
    typename Monge_fitting::Monge_form oriented = form;
    const Eigen::Vector3d& fn = triangles[s.face].normal;
    oriented.comply_wrt_given_normal(Local_kernel::Vector_3(fn.x(), fn.y(), fn.z()));
    auto to_eigen = [](const Local_kernel::Vector_3& v) { return Eigen::Vector3d(v.x(), v.y(), v.z()); };
    s.normal = to_eigen(oriented.normal_direction());
    s.d_max = to_eigen(oriented.maximal_principal_direction());
    s.d_min = to_eigen(oriented.minimal_principal_direction());
    s.k_max = oriented.principal_curvatures(0);
    s.k_min = oriented.principal_curvatures(1);
    if(!(std::isfinite(s.k_max) && std::isfinite(s.k_min) && s.normal.allFinite() && s.d_max.allFinite()))
      return true;
    const double big = (std::max)(std::abs(s.k_max), std::abs(s.k_min));
    const double small = (std::min)(std::abs(s.k_max), std::abs(s.k_min));
    if(big * result.scale < flatness)
      status[i] = FLAT;
    else if(small > umbilic_ratio * big)
      status[i] = UMBILIC;
    else
      status[i] = KEPT;
    return true;
  });

  for(std::size_t i = 0; i < n_samples; ++i) {
    switch(status[i]) {
    case KEPT: result.samples.push_back(drawn[i]); break;
    case UMBILIC: ++result.pruned_umbilic; break;
    case FLAT: ++result.pruned_flat; break;
    default: ++result.pruned_degenerate;
    }
  }
  return result;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_SAMPLE_SURFACE_H
