// Tests of the detection pipeline's stages on procedural meshes with exact
// ground truth, their moved/rotated/scaled copies, and CGAL's data set.

#include <CGAL/Symmetry_detection/cluster_transformations.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>
#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>
#include <CGAL/Symmetry_detection/internal/surface_cells.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/surface_components.h>

#include "expect_precondition.h"
#include "ground_truth.h"
#include "scenes.h"
#include "test_util.h"

#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/property_map.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <fstream>
#include <limits>
#include <numeric>
#include <string>
#include <thread>

namespace SD = CGAL::Symmetry_detection;
namespace SDP = CGAL::Symmetry_detection::parameters;
using sd_test::Mesh;

namespace {

std::string data_file(const std::string& name)
{
  const std::string path = std::string(SYMMETRY_DETECTION_DATA_DIR) + "/" + name;
  if(!std::ifstream(path))
    throw std::runtime_error("missing " + path + ": install libcgal-demo and re-run cmake (it extracts data.tar.gz)");
  return path;
}

// the triangles of a triangle mesh, in face order (that of a Surface_index on it)
std::vector<sd_test::K::Triangle_3> triangles_of(const Mesh& m)
{
  std::vector<sd_test::K::Triangle_3> triangles;
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    triangles.emplace_back(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)));
  }
  return triangles;
}

} // namespace

TEST(SampleSurface, TorusCurvaturesMatchTheory)
{
  const double R = 2., r = 0.5;
  const SD::Sample_set set = SD::sample_surface(sd_test::torus(R, r), SDP::random_seed(3).number_of_samples(1000));
  ASSERT_EQ(set.drawn, 1000u);
  ASSERT_GT(set.samples.size(), 500u);
  EXPECT_NEAR(set.area, 4 * M_PI * M_PI * R * r, 0.01 * 4 * M_PI * M_PI * R * r);
  double error = 0;
  for(const SD::Sample& s : set.samples) {
    // |k| = 1/r across the tube and cos(v) / (R + r cos v) along it; with
    // outward normals both are negative where the surface bends away from the
    // normal (CGAL's Monge convention, z = (k1 x^2 + k2 y^2) / 2 along n).
    const Eigen::Vector2d xy(s.point.x(), s.point.y());
    const double rho = xy.norm();
    const double cos_v = (rho - R) / r;
    const double k_tube = -1. / r, k_ring = -cos_v / (R + r * cos_v);
    ASSERT_NEAR(s.k_max, std::max(k_tube, k_ring), 0.1 / r);
    ASSERT_NEAR(s.k_min, std::min(k_tube, k_ring), 0.1 / r);
    error += std::abs(s.k_min - k_tube) * r;
    // the normal points away from the tube's core circle
    const Eigen::Vector3d core(R * xy.x() / rho, R * xy.y() / rho, 0.);
    EXPECT_GT(s.normal.dot((s.point - core).normalized()), 0.99);
    EXPECT_NEAR(s.d_max.cross(s.d_min).dot(s.normal), 1., 1e-9);
  }
  EXPECT_LT(error / set.samples.size(), 0.02);
}

TEST(SampleSurface, SpherePrunedAsUmbilic)
{
  const SD::Sample_set set = SD::sample_surface(sd_test::sphere(3., 192, 96), SDP::number_of_samples(500));
  EXPECT_EQ(set.drawn, 500u);
  EXPECT_LT(set.samples.size(), 25u);
  EXPECT_GT(set.pruned_umbilic, 475u);
  EXPECT_NEAR(set.scale, 3., 0.01);
}

TEST(SampleSurface, ReproducibleAndSeedDependent)
{
  const Mesh m = sd_test::torus(2., 0.7);
  const auto a = SD::sample_surface(m, SDP::random_seed(11).number_of_samples(300));
  const auto b = SD::sample_surface<CGAL::Parallel_if_available_tag>(m, SDP::random_seed(11).number_of_samples(300));
  const auto c = SD::sample_surface(m, SDP::random_seed(12).number_of_samples(300));
  ASSERT_EQ(a.samples.size(), b.samples.size());
  for(std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].point, b.samples[i].point);
    ASSERT_EQ(a.samples[i].k_max, b.samples[i].k_max);
    ASSERT_EQ(a.samples[i].d_min, b.samples[i].d_min);
  }
  EXPECT_NE(a.samples.front().point, c.samples.front().point);
}

TEST(SampleSurface, CovariantUnderSimilarities)
{
  // The same seed on a moved, rotated and scaled copy gives the moved samples,
  // curvatures divided by the scale, and the same pruning.
  const Mesh m = sd_test::torus(2., 0.6, 120, 60);
  const auto a = SD::sample_surface(m, SDP::random_seed(5).number_of_samples(400));
  sd_test::Random rnd(6);
  for(double w : {1e-3, 0.7, 1e3}) {
    const Eigen::Matrix3d R = rnd.rotation();
    const Eigen::Matrix4d A = sd_test::similarity(w, R, rnd.in_ball(100.));
    const auto b = SD::sample_surface(sd_test::transformed(m, A), SDP::random_seed(5).number_of_samples(400));
    ASSERT_EQ(a.samples.size(), b.samples.size()) << "scale " << w;
    EXPECT_NEAR(b.scale, w * a.scale, 1e-9 * w * a.scale);
    for(std::size_t i = 0; i < a.samples.size(); ++i) {
      const SD::Sample &s = a.samples[i], &t = b.samples[i];
      const Eigen::Vector3d moved = (A * s.point.homogeneous()).head<3>();
      ASSERT_LE((t.point - moved).norm(), 1e-9 * w * (1 + 100 + a.scale));
      ASSERT_NEAR(t.k_max * w, s.k_max, 1e-5 * std::abs(s.k_max) + 1e-6 / a.scale);
      ASSERT_NEAR(std::abs(t.d_max.dot(R * s.d_max)), 1., 1e-5);
      ASSERT_GT(t.normal.dot(R * s.normal), 1 - 1e-6);
    }
  }
}

TEST(SampleSurface, ExactPlanarPartsAreExactWhereverPlaced)
{
  // A flat-faced part's fits are exact up to rounding, which depends on the
  // placement: whatever it is, the noise is 0 and the fits keep their
  // smallest neighbourhood, so the same samples are kept (before, a
  // cube's fits took 64 or 256 points, and 483 or 887 samples, as placed).
  for(const Mesh& m : {sd_test::bracket(3., 0.5, 2.), sd_test::prism({{-1, -1}, {1, -1}, {1, 1}, {-1, 1}}, 2.)}) {
    sd_test::Random rnd(8);
    std::size_t kept = 0;
    for(int trial = 0; trial < 6; ++trial) {
      const Eigen::Matrix4d A = sd_test::trial_placement(rnd, trial, 3., 1e3);
      const SD::Sample_set b = SD::sample_surface(sd_test::transformed(m, A), SDP::random_seed(4).number_of_samples(400));
      EXPECT_EQ(b.noise.level, 0.) << "trial " << trial;
      EXPECT_EQ(b.noise.number_of_neighbors, SDP::defaults::number_of_neighbors) << "trial " << trial;
      EXPECT_EQ(b.noise.curvature_error, 0.) << "trial " << trial;
      if(trial == 0)
        kept = b.samples.size();
      EXPECT_EQ(b.samples.size(), kept) << "trial " << trial;
    }
  }
}

TEST(SampleSurface, SmallerComponentsAreSampledDenser)
{
  // a torus and copies of it at half and a tenth of its size: per area, by
  // their areas alone the half copy gets twice the samples and the tenth 4
  // times (not 10); they have the torus's triangles, which raise them to 4
  // and 100 times, by 2 and 96: those 0.5 and 0.96 of the torus's samples
  // are scaled to 1 together
  const Mesh torus = sd_test::torus(2., 0.7, 120, 60);
  const std::size_t faces = torus.number_of_faces();
  const double scales[] = {1., 0.5, 0.1};
  std::vector<Eigen::Matrix4d> placements;
  for(int k = 0; k < 3; ++k)
    placements.push_back(sd_test::similarity(scales[k], Eigen::Matrix3d::Identity(), Eigen::Vector3d(8. * k, 0, 0)));
  const SD::Sample_set set = SD::sample_surface(sd_test::copies(torus, placements), SDP::number_of_samples(4000));
  ASSERT_GT(set.samples.size(), 0.99 * set.drawn); // a torus has no umbilic or flat part
  double count[3] = {0, 0, 0};
  for(const SD::Sample& s : set.samples)
    ++count[s.face / faces];
  const double added = 0.5 + 0.96;
  const double weight[3] = {1., 0.25 * (2. + 2. / added), 0.01 * (4. + 96. / added)};
  const double total = weight[0] + weight[1] + weight[2];
  for(int k = 0; k < 3; ++k) {
    const double p = weight[k] / total, n = static_cast<double>(set.drawn);
    EXPECT_NEAR(count[k], p * n, 4. * std::sqrt(n * p * (1 - p))) << "copy " << k;
  }
}

TEST(SampleSurface, ComponentDensitiesFollowAreaThenTriangles)
{
  // tessellated alike: by area only, sqrt(A_max / A) up to 4
  std::vector<double> d = SD::internal::component_densities({1., 0.25, 0.02}, {100., 25., 2.});
  EXPECT_DOUBLE_EQ(d[0], 1.);
  EXPECT_DOUBLE_EQ(d[1], 2.);
  EXPECT_DOUBLE_EQ(d[2], 4.);
  // a copy of the same triangles at 1/13 of the size: as many samples
  d = SD::internal::component_densities({1., 1. / 169.}, {100., 100.});
  EXPECT_NEAR(d[1], 169., 1e-9);
  // coarser than the largest: by area only
  d = SD::internal::component_densities({1., 0.01}, {1000., 1.});
  EXPECT_DOUBLE_EQ(d[1], 4.);
  // four small parts, each as finely tessellated as 100 times the largest:
  // raised from 4 to 100 on 1% of its area, each would add 0.96 of the
  // largest's samples; the 3.84 are scaled to 1 together
  d = SD::internal::component_densities({1., 0.01, 0.01, 0.01, 0.01}, {100., 1000., 1000., 1000., 1000.});
  for(int k = 1; k < 5; ++k)
    EXPECT_NEAR(d[k], 4. + 96. / (4. * 0.96), 1e-9) << k;
}

TEST(SampleSurface, TriangleSoupIsConnectedThroughSharedPositions)
{
  // two triangles with an edge at the same positions (a soup: no shared
  // vertex) and one apart
  const Eigen::Vector3d a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(1, 1, 0), e(5, 5, 5);
  const std::vector<std::array<Eigen::Vector3d, 3> > corners = {{a, b, c}, {e, e + b, e + c}, {b, d, c}};
  const std::vector<std::size_t> component = SD::internal::triangle_components(SD::internal::Corner_positions(corners));
  EXPECT_EQ(component, (std::vector<std::size_t>{0, 1, 0}));
  // the lone triangle, 1 of 3 on 2% of the area, is sampled by its area
  // (sqrt(1 / 0.02), at most 4) and as its triangle (25 times the density
  // of the others' 2 triangles on 1)
  const std::vector<double> density = SD::internal::triangle_densities(component, {0.5, 0.02, 0.5});
  EXPECT_DOUBLE_EQ(density[0], 1.);
  EXPECT_DOUBLE_EQ(density[1], 25.);
}

TEST(SampleSurface, CornerPositionsOfAMeshAreThoseOfItsCorners)
{
  // a torus, two of its triangles again as a soup (vertices of their own at
  // its positions) and an isolated vertex: the positions numbered from the
  // mesh's vertices are those numbered from its triangles' corners
  Mesh m = sd_test::torus(1., 0.3, 24, 12);
  std::vector<Mesh::Vertex_index> soup;
  for(Mesh::Face_index f : {Mesh::Face_index(3), Mesh::Face_index(40)})
    for(Mesh::Vertex_index v : vertices_around_face(m.halfedge(f), m))
      soup.push_back(m.add_vertex(m.point(v)));
  m.add_face(soup[0], soup[1], soup[2]);
  m.add_face(soup[3], soup[4], soup[5]);
  m.add_vertex(Mesh::Point(9, 9, 9));
  std::vector<SD::internal::Mesh_triangle> triangles;
  std::vector<std::array<Eigen::Vector3d, 3> > corners;
  std::vector<double> areas;
  std::optional<SD::internal::Corner_positions> positions;
  SD::internal::Progress progress = SD::internal::Progress::of(CGAL::parameters::default_values());
  ASSERT_TRUE(SD::internal::mesh_triangles(m, get(CGAL::vertex_point, m), progress, triangles, corners, areas, positions));
  const SD::internal::Corner_positions by_corners(corners);
  EXPECT_EQ(positions->size(), 24u * 12u);
  EXPECT_EQ(positions->id, by_corners.id);
  EXPECT_EQ(positions->corner, by_corners.corner);
  EXPECT_EQ(positions->start, by_corners.start);
}

TEST(SurfaceBoundary, EdgesOfOneTriangleOnlyComparedByPosition)
{
  typedef SD::internal::Surface_index::Mesh Index_mesh;
  typedef SD::internal::Surface_index::Kernel::Point_3 P;
  // a soup: every triangle has vertices of its own
  auto soup = [](const std::vector<std::array<P, 3> >& triangles) {
    Index_mesh m;
    for(const auto& t : triangles)
      m.add_face(m.add_vertex(t[0]), m.add_vertex(t[1]), m.add_vertex(t[2]));
    return m;
  };
  // a unit square as two triangles whose diagonal is at the same positions:
  // 4 boundary edges of total length 4
  const P a(0, 0, 0), b(1, 0, 0), c(0, 1, 0), d(1, 1, 0), e(0, 0, 1);
  const SD::internal::Surface_boundary square(soup({{a, b, c}, {b, d, c}}));
  EXPECT_EQ(square.size(), 4u);
  EXPECT_DOUBLE_EQ(square.total_length(), 4.);
  EXPECT_NEAR(square.distance(Eigen::Vector3d(0.5, 0.5, 0)), 0.5, 1e-12); // the diagonal is inner
  EXPECT_NEAR(square.distance(Eigen::Vector3d(2, 0.5, 0)), 1., 1e-12);
  // a closed tetrahedron has none, as a soup and connected, and no distance to it
  const std::vector<std::array<P, 3> > tetrahedron{{a, c, b}, {a, b, e}, {b, c, e}, {c, a, e}};
  EXPECT_EQ(SD::internal::Surface_boundary(soup(tetrahedron)).size(), 0u);
  Index_mesh closed;
  const auto va = closed.add_vertex(a), vb = closed.add_vertex(b), vc = closed.add_vertex(c), ve = closed.add_vertex(e);
  closed.add_face(va, vc, vb);
  closed.add_face(va, vb, ve);
  closed.add_face(vb, vc, ve);
  closed.add_face(vc, va, ve);
  const SD::internal::Surface_boundary none(closed);
  EXPECT_EQ(none.size(), 0u);
  EXPECT_EQ(none.distance(Eigen::Vector3d(0, 0, 0)), std::numeric_limits<double>::infinity());
  // a triangle split off a connected pair (as Surface_index does where a mesh
  // is not manifold) shares its positions: only the outer edges remain
  Index_mesh split;
  const auto sa = split.add_vertex(a), sb = split.add_vertex(b), sc = split.add_vertex(c), sd = split.add_vertex(d);
  split.add_face(sa, sb, sc);
  split.add_face(sb, sd, sc);
  split.add_face(split.add_vertex(c), split.add_vertex(b), split.add_vertex(e));
  EXPECT_EQ(SD::internal::Surface_boundary(split).size(), 4u + 2u); // the square's 4, the extra triangle's 2 others
}

TEST(SampleSurface, CornersOfSharpEdgesCarryExactFrames)
{
  // The L bracket's 12 vertices each join 3 sharp edges (its faces' own
  // diagonals are smooth): 36 corner samples, whose d_max is an edge across
  // the normal. Under a similarity they move with the mesh, in the same
  // order; as a soup they are the same; a smooth torus has none, nor the
  // bracket if no edge is sharper than 100 degrees.
  const Mesh m = sd_test::bracket(3., 0.5, 2.);
  const SD::Sample_set a = SD::sample_surface(m, SDP::number_of_samples(400));
  ASSERT_EQ(a.corners, 36u);
  ASSERT_GE(a.samples.size(), a.corners);
  for(std::size_t i = a.samples.size() - a.corners; i < a.samples.size(); ++i) {
    const SD::Sample& s = a.samples[i];
    ASSERT_TRUE(s.is_corner());
    EXPECT_EQ(s.corner.sharp_edges, 3u);
    EXPECT_NEAR(std::abs(s.point.z()), 1., 1e-12);
    EXPECT_NEAR(s.normal.norm(), 1., 1e-12);
    EXPECT_NEAR(s.d_max.dot(s.normal), 0., 1e-12);
    EXPECT_NEAR((s.d_min - s.normal.cross(s.d_max)).norm(), 0., 1e-12);
    // the edge: along an axis, at edge_angle from the normal
    bool along_an_edge = false;
    for(int axis = 0; axis < 3; ++axis)
      for(double sign : {-1., 1.}) {
        const Eigen::Vector3d e = sign * Eigen::Vector3d::Unit(axis);
        const Eigen::Vector3d d = (e - e.dot(s.normal) * s.normal).normalized();
        along_an_edge |= (d - s.d_max).norm() < 1e-9 && std::abs(std::acos(e.dot(s.normal)) - s.corner.edge_angle) < 1e-9;
      }
    EXPECT_TRUE(along_an_edge) << i;
    EXPECT_GT(s.corner.cone_angle, 0.);
  }
  sd_test::Random rnd(8);
  const Eigen::Matrix3d R = rnd.rotation();
  const Eigen::Matrix4d A = sd_test::similarity(30., R, rnd.in_ball(100.));
  const SD::Sample_set b = SD::sample_surface(sd_test::transformed(m, A), SDP::number_of_samples(400));
  ASSERT_EQ(b.corners, a.corners);
  for(std::size_t k = 1; k <= a.corners; ++k) {
    const SD::Sample &s = a.samples[a.samples.size() - k], &t = b.samples[b.samples.size() - k];
    ASSERT_LE((t.point - (A * s.point.homogeneous()).head<3>()).norm(), 1e-9 * 30. * 100.);
    ASSERT_LE((t.normal - R * s.normal).norm(), 1e-9);
    ASSERT_LE((t.d_max - R * s.d_max).norm(), 1e-9);
    ASSERT_NEAR(t.corner.edge_angle, s.corner.edge_angle, 1e-9);
    ASSERT_NEAR(t.corner.cone_angle, s.corner.cone_angle, 1e-9);
  }
  Mesh soup;
  for(auto f : m.faces()) {
    std::vector<Mesh::Vertex_index> own;
    for(auto v : m.vertices_around_face(m.halfedge(f)))
      own.push_back(soup.add_vertex(m.point(v)));
    soup.add_face(own);
  }
  const SD::Sample_set c = SD::sample_surface(soup, SDP::number_of_samples(400));
  ASSERT_EQ(c.corners, a.corners);
  for(std::size_t k = 1; k <= a.corners; ++k)
    ASSERT_EQ(c.samples[c.samples.size() - k].d_max, a.samples[a.samples.size() - k].d_max);
  EXPECT_EQ(SD::sample_surface(sd_test::torus(2., 0.6), SDP::number_of_samples(400)).corners, 0u);
  EXPECT_EQ(SD::sample_surface(m, SDP::sharp_angle(100., SDP::number_of_samples(400))).corners, 0u);
  // an open tube's two boundary circles are sharp (one triangle per edge)
  // but turn by 10 degrees at each vertex: sharp edges, and no corner
  Mesh tube;
  std::vector<Mesh::Vertex_index> ring;
  for(int j = 0; j < 2; ++j)
    for(int i = 0; i < 36; ++i)
      ring.push_back(tube.add_vertex(sd_test::K::Point_3(std::cos(i * CGAL_PI / 18), std::sin(i * CGAL_PI / 18), j)));
  for(int i = 0; i < 36; ++i) {
    tube.add_face(ring[i], ring[(i + 1) % 36], ring[36 + (i + 1) % 36]);
    tube.add_face(ring[i], ring[36 + (i + 1) % 36], ring[36 + i]);
  }
  EXPECT_EQ(SD::sample_surface(tube, SDP::number_of_samples(400)).corners, 0u);
  // fewer kept than the corners have: those of ranks k 36 / 20, in order
  const SD::Sample_set few = SD::sample_surface(m, SDP::number_of_samples(80));
  ASSERT_EQ(few.corners, 20u);
  for(std::size_t k = 0; k < few.corners; ++k) {
    const SD::Sample& s = few.samples[few.samples.size() - few.corners + k];
    const SD::Sample& t = a.samples[a.samples.size() - a.corners + k * a.corners / few.corners];
    EXPECT_EQ(s.point, t.point) << k;
    EXPECT_EQ(s.d_max, t.d_max) << k;
  }
}

TEST(SampleSurface, RealMeshFromCgalDataSet)
{
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(data_file("meshes/fandisk.off"), m));
  const auto set = SD::sample_surface(m, SDP::number_of_samples(2000));
  EXPECT_EQ(set.drawn, 2000u);
  EXPECT_GT(set.samples.size(), 200u); // fandisk is mostly flat, with curved parts
  EXPECT_GT(set.pruned_flat, 200u);
  EXPECT_EQ(set.samples.size() - set.corners + set.pruned_flat + set.pruned_umbilic + set.pruned_degenerate, set.drawn);
  EXPECT_GT(set.corners, 20u); // where its flat faces meet
}

TEST(SampleSurface, RejectsBadInput)
{
  // (as a release build checks them: std::invalid_argument, see expect_precondition.h)
  Mesh empty;
  sd_test::expect_precondition([&] { SD::sample_surface(empty); }, "sample_surface: the mesh has no face");

  Mesh quad;
  quad.add_face(quad.add_vertex({0, 0, 0}), quad.add_vertex({1, 0, 0}), quad.add_vertex({1, 1, 0}),
                quad.add_vertex({0, 1, 0}));
  sd_test::expect_precondition([&] { SD::sample_surface(quad); },
                               "sample_surface: the mesh has a face that is not a triangle");

  Mesh flat_zero;
  flat_zero.add_face(flat_zero.add_vertex({0, 0, 0}), flat_zero.add_vertex({1, 0, 0}), flat_zero.add_vertex({2, 0, 0}));
  sd_test::expect_precondition([&] { SD::sample_surface(flat_zero); },
                               "sample_surface: the surface has zero (or non-finite) area");

  Mesh nan = sd_test::torus(2, 1, 12, 6);
  nan.point(*nan.vertices().begin()) = sd_test::K::Point_3(std::nan(""), 0, 0);
  sd_test::expect_precondition([&] { SD::sample_surface(nan); },
                               "sample_surface: the mesh has a non-finite vertex coordinate");

  const Mesh ok = sd_test::torus(2, 1, 12, 6);
  sd_test::expect_precondition([&] { SD::sample_surface(ok, SDP::number_of_samples(0)); },
                               "sample_surface: number_of_samples must be positive");
  sd_test::expect_precondition([&] { SD::sample_surface(ok, SDP::umbilic_ratio(1.5)); },
                               "sample_surface: umbilic_ratio must be in (0, 1]");
  sd_test::expect_precondition([&] { SD::sample_surface(ok, SDP::number_of_neighbors(3)); },
                               "sample_surface: number_of_neighbors is too small");
  sd_test::expect_precondition([&] { SD::sample_surface(ok, SDP::sharp_angle(std::nan(""))); },
                               "sample_surface: sharp_angle must be in (0, 180) degrees");

  // the stages after sampling, on their own parameters and input
  const SD::Sample_set samples = SD::sample_surface(ok, SDP::number_of_samples(200));
  sd_test::expect_precondition([&] { SD::pair_samples(samples, SDP::alignment_tolerance(0.)); },
                               "pair_samples: tolerances must be positive");
  sd_test::expect_precondition([&] { SD::pair_samples(SD::Sample_set()); },
                               "pair_samples: the sample set has no scale or support");
  const SD::Transformation_cloud cloud = SD::pair_samples(samples);
  sd_test::expect_precondition([&] { SD::cluster_transformations(cloud, SDP::kernel_size_ratio(2.)); },
                               "cluster_transformations: kernel_size_ratio must be in (0, 1]");
  sd_test::expect_precondition([&] { SD::cluster_transformations(cloud, SDP::number_of_seeds(0)); },
                               "cluster_transformations: kernel_size_ratio must be in (0, 1], number_of_seeds > 0");
  // and Sim3_log_map::log() as a release build checks it (test_lie_algebra: a debug build)
  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection(0, 0) = -1;
  sd_test::expect_precondition([&] { SD::Sim3_log_map<>().log(reflection); },
                               "Sim3 log: orientation-reversing matrix");
}

TEST(SampleSurface, OneTriangleIsBoundedAndFlat)
{
  Mesh m;
  m.add_face(m.add_vertex({0, 0, 0}), m.add_vertex({1, 0, 0}), m.add_vertex({0, 1, 0}));
  const auto set = SD::sample_surface(m, SDP::number_of_samples(50));
  EXPECT_EQ(set.samples.size(), 6u); // its corners, 2 boundary edges each
  EXPECT_EQ(set.corners, 6u);
  EXPECT_EQ(set.pruned_flat + set.pruned_degenerate, 50u);
}

namespace {

typedef std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> Point_with_normal;

// the vertices of a torus of nu x nv vertices, with their normals
std::vector<Point_with_normal> torus_points(int nu, int nv)
{
  Mesh torus = sd_test::torus(2., 0.7, nu, nv);
  auto normals = torus.add_property_map<Mesh::Vertex_index, sd_test::K::Vector_3>("v:normal").first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(torus, normals);
  std::vector<Point_with_normal> points;
  for(auto v : torus.vertices())
    points.emplace_back(torus.point(v), normals[v]);
  return points;
}

// their point and normal maps
auto point_with_normal_maps()
{
  return SDP::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
}

} // namespace

TEST(SampleSurface, SmallPointSetIsDrawnAtMostOncePerPoint)
{
  // 200 points with normals: 2000 draws among them would only repeat them
  // (and the pairs of repeats cost as their square)
  const std::vector<Point_with_normal> points = torus_points(20, 10);
  ASSERT_EQ(points.size(), 200u);
  const auto maps = point_with_normal_maps();
  const SD::Sample_set all = SD::sample_surface(points, maps);
  EXPECT_EQ(all.drawn, 200u);
  EXPECT_LE(all.samples.size(), 200u);
  const SD::Sample_set some = SD::sample_surface(points, maps.number_of_samples(150));
  EXPECT_EQ(some.drawn, 150u);
}

TEST(SampleSurface, CoincidentPointsAreOneSupportPoint)
{
  // 800 points of a torus, and 100,000 copies of one of them: CGAL's k-d
  // trees grow a level per copy (their recursive construction overflowed
  // the stack), so each position is one support point, and the detection's
  // trees hold it once too
  std::vector<Point_with_normal> points = torus_points(40, 20);
  ASSERT_EQ(points.size(), 800u);
  points.insert(points.end(), 100000, points[17]);
  const auto maps = point_with_normal_maps();
  const SD::Sample_set set = SD::sample_surface(points, maps);
  EXPECT_EQ(set.support.size(), 800u);
  EXPECT_EQ(set.drawn, 800u);
  std::vector<SD::Symmetry<sd_test::K, std::size_t> > found;
  EXPECT_NO_THROW(SD::detect_symmetries(points, std::back_inserter(found), maps));
  for(const auto& s : found)
    for(std::size_t id : s.region())
      ASSERT_LT(id, points.size());
}

// ---- pairing ---------------------------------------------------------------

namespace {

// Three copies of an asymmetric blob at random rigid placements, and the
// ground-truth symmetries T_b T_a^-1 between them.
struct Three_copies
{
  std::vector<Eigen::Matrix4d> placements;
  Mesh mesh;
  explicit Three_copies(unsigned seed)
  {
    sd_test::Random rnd(seed);
    for(int k = 0; k < 3; ++k)
      placements.push_back(sd_test::random_similarity(rnd, 1., 6.));
    mesh = sd_test::copies(sd_test::blob(seed), placements);
  }
  std::vector<Eigen::Matrix4d> truth() const
  {
    return {placements[1] * placements[0].inverse(), placements[2] * placements[0].inverse(),
            placements[2] * placements[1].inverse()};
  }
};

// Mean distance by which `a` and `b` move the points of a unit ball about c.
double mean_point_error(const Eigen::Matrix4d& a, const Eigen::Matrix4d& b, const Eigen::Vector3d& c)
{
  double sum = 0;
  for(int k = 0; k < 8; ++k) {
    const Eigen::Vector3d p = c + Eigen::Vector3d((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1) / std::sqrt(3.);
    sum += ((a - b) * p.homogeneous()).head<3>().norm();
  }
  return sum / 8;
}

} // namespace

TEST(PairSamples, ProposesTheTrueSymmetriesOfThreeCopies)
{
  const Three_copies scene(31);
  const auto samples = SD::sample_surface(scene.mesh, SDP::number_of_samples(2000));
  const auto cloud = SD::pair_samples(samples, SDP::rigid_only(true));
  ASSERT_GT(cloud.transformations.size(), 0u);
  EXPECT_EQ(cloud.pairs_tested, cloud.rejected_signature + cloud.rejected_alignment + cloud.transformations.size());
  for(const Eigen::Matrix4d& T : scene.truth()) {
    int close = 0;
    for(const SD::Transformation& t : cloud.transformations) {
      const Eigen::Vector3d c = (scene.placements[0] * Eigen::Vector4d(0, 0, 0, 1)).head<3>();
      const double e = std::min(mean_point_error(t.matrix, T, c), mean_point_error(t.matrix.inverse(), T, c));
      // raw candidates are as precise as the sampling allows (partners rarely
      // correspond exactly): 15% of a copy's radius; mean shift and extraction refine
      close += !t.mirrored && e < 0.15;
    }
    EXPECT_GE(close, 10) << "true symmetry\n" << T;
  }
  for(const SD::Transformation& t : cloud.transformations) {
    // each candidate maps its source sample onto its target
    const Eigen::Vector3d q = (t.matrix * samples.samples[t.source].point.homogeneous()).head<3>();
    ASSERT_LE((q - samples.samples[t.target].point).norm(), 1e-9 * samples.scale);
    ASSERT_EQ((t.matrix.topLeftCorner<3, 3>().determinant() < 0), t.mirrored);
  }
}

TEST(PairSamples, ProposesTheReflectionOfAMirrorPair)
{
  // A blob and its mirror image through the plane n.x = d.
  sd_test::Random rnd(32);
  const Eigen::Vector3d n = rnd.unit_vector();
  const double d = 3.;
  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection.topLeftCorner<3, 3>() -= 2. * n * n.transpose();
  reflection.topRightCorner<3, 1>() = 2. * d * n;
  const Mesh blob = sd_test::blob(5);
  Mesh mirrored = sd_test::transformed(blob, reflection);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(mirrored); // keep normals outward
  Mesh scene = blob;
  scene.join(mirrored);
  const auto samples = SD::sample_surface(scene, SDP::number_of_samples(2000));
  const auto cloud = SD::pair_samples(samples, SDP::rigid_only(true));
  int close = 0;
  for(const SD::Transformation& t : cloud.transformations)
    close += t.mirrored && mean_point_error(t.matrix, reflection, Eigen::Vector3d::Zero()) < 0.15;
  EXPECT_GE(close, 10);
}

TEST(PairSamples, CovariantUnderSimilaritiesAndThreadCountIndependent)
{
  // Same seed on the moved, rotated and scaled input: the same candidates,
  // conjugated (F T F^-1), in the same order; the log-vectors (in
  // normalised coordinates) are rotated by F's rotation.
  const Three_copies scene(33);
  const auto a_samples = SD::sample_surface(scene.mesh, SDP::number_of_samples(600));
  const auto a = SD::pair_samples(a_samples);
  const auto parallel = SD::pair_samples<CGAL::Parallel_if_available_tag>(a_samples);
  ASSERT_EQ(parallel.transformations.size(), a.transformations.size());
  for(std::size_t k = 0; k < a.transformations.size(); ++k)
    ASSERT_EQ(parallel.transformations[k].matrix, a.transformations[k].matrix);

  sd_test::Random rnd(34);
  for(double w : {1e-3, 2., 1e3}) {
    const Eigen::Matrix3d R = rnd.rotation();
    const Eigen::Matrix4d F = sd_test::similarity(w, R, rnd.in_ball(100. * 8.));
    const auto b_samples = SD::sample_surface(sd_test::transformed(scene.mesh, F), SDP::number_of_samples(600));
    const auto b = SD::pair_samples(b_samples);
    ASSERT_EQ(a.transformations.size(), b.transformations.size()) << "scale " << w;
    for(std::size_t k = 0; k < a.transformations.size(); ++k) {
      const SD::Transformation &s = a.transformations[k], &t = b.transformations[k];
      ASSERT_EQ(s.source, t.source);
      ASSERT_EQ(s.target, t.target);
      const Eigen::Matrix4d conjugated = F * s.matrix * F.inverse();
      ASSERT_LE((conjugated - t.matrix).norm(), 1e-6 * (1 + conjugated.norm()));
      // the mirror plane moves with the input: mirrored votes rotate too
      Eigen::Matrix<double, 7, 1> rotated = s.log;
      rotated.head<3>() = R * s.log.head<3>();
      rotated.segment<3>(3) = R * s.log.segment<3>(3);
      ASSERT_LE((rotated - t.log).norm(), 1e-6 * (1 + s.log.norm())) << "mirrored " << s.mirrored;
    }
  }
}

TEST(PairSamples, ThinsAContinuumToItsBudgetAsASeededSubsetForAnyThreadCountAndPlacement)
{
  // A torus: its rotations about the axis are a continuum, and samples of
  // the same latitude agree in curvature (smooth and closed: no corner)
  const Mesh torus = sd_test::torus(1., 0.4, 96, 48);
  const auto samples = SD::sample_surface(torus, SDP::number_of_samples(800));
  ASSERT_EQ(samples.corners, 0u);
  const auto full = SD::pair_samples(samples);
  ASSERT_EQ(full.pairs_thinned, 0u) << "the default budget holds them all";
  ASSERT_EQ(full.aligned_fraction, 1.);
  ASSERT_GT(full.transformations.size(), 20000u);
  const std::size_t budget = full.transformations.size() / 4;
  const auto thin = SD::pair_samples(samples, SDP::maximum_number_of_votes(budget));
  // the pilot's foretelling is near the truth: about a quarter of the pairs
  const double p = thin.aligned_fraction;
  EXPECT_GT(p, 0.15);
  EXPECT_LT(p, 0.4);
  EXPECT_GT(thin.pairs_thinned, 0u);
  EXPECT_EQ(thin.pairs_tested, full.pairs_tested);
  EXPECT_EQ(thin.rejected_signature, full.rejected_signature);
  EXPECT_EQ(thin.pairs_tested, thin.rejected_signature + thin.rejected_alignment + thin.pairs_thinned + thin.transformations.size());
  // each pair (up to two votes) is kept with probability p
  const double expected = p * double(full.transformations.size());
  EXPECT_LE(std::abs(double(thin.transformations.size()) - expected), 5. * std::sqrt(2. * expected))
      << thin.transformations.size() << " votes, " << expected << " expected";
  // the kept votes are the full cloud's, in its order
  std::size_t k = 0;
  for(const SD::Transformation& t : thin.transformations) {
    while(k < full.transformations.size() &&
          (full.transformations[k].source != t.source || full.transformations[k].target != t.target ||
           full.transformations[k].mirrored != t.mirrored || full.transformations[k].matrix != t.matrix))
      ++k;
    ASSERT_LT(k, full.transformations.size()) << "a thinned vote that the full cloud does not have";
    ++k;
  }
  const auto parallel = SD::pair_samples<CGAL::Parallel_if_available_tag>(samples, SDP::maximum_number_of_votes(budget));
  ASSERT_EQ(parallel.transformations.size(), thin.transformations.size());
  for(std::size_t v = 0; v < thin.transformations.size(); ++v)
    ASSERT_EQ(parallel.transformations[v].matrix, thin.transformations[v].matrix);
  // the same pairs on the moved, rotated and scaled torus
  sd_test::Random rnd(35);
  const Eigen::Matrix4d F = sd_test::random_similarity(rnd, 3.7, 50.);
  const auto moved = SD::pair_samples(SD::sample_surface(sd_test::transformed(torus, F), SDP::number_of_samples(800)),
                                      SDP::maximum_number_of_votes(budget));
  ASSERT_EQ(moved.transformations.size(), thin.transformations.size());
  for(std::size_t v = 0; v < thin.transformations.size(); ++v) {
    ASSERT_EQ(moved.transformations[v].source, thin.transformations[v].source);
    ASSERT_EQ(moved.transformations[v].target, thin.transformations[v].target);
  }
  // another seed draws other pairs
  const auto reseeded = SD::pair_samples(samples, SDP::maximum_number_of_votes(budget, SDP::random_seed(1)));
  EXPECT_GT(reseeded.pairs_thinned, 0u);
  EXPECT_FALSE(reseeded.transformations.size() == thin.transformations.size() &&
               std::equal(reseeded.transformations.begin(), reseeded.transformations.end(), thin.transformations.begin(),
                          [](const SD::Transformation& a, const SD::Transformation& b) { return a.matrix == b.matrix; }));
  sd_test::expect_precondition([&] { SD::pair_samples(samples, SDP::maximum_number_of_votes(0)); },
                               "pair_samples: maximum_number_of_votes must be positive");
}

// A long or flat set has more cells along its long axes than a cube of its
// volume: the cell size grows until the grid has at most 2^21 cells (a
// fuzzed sliver asked for 10^16), and it stays exact.
TEST(PairSamples, PointGridOfALongOrFlatSetHasBoundedCells)
{
  sd_test::Random rnd(36);
  std::vector<Eigen::Vector3d> line, sheet;
  for(int k = 0; k < 3000; ++k) {
    const double y = rnd.uniform(-1, 1), x = rnd.uniform(-1e12, 1e12); // one draw per statement: see sd_test::Random
    line.push_back(Eigen::Vector3d(x, y, 0.));
    const double sheet_y = rnd.uniform(-1e7, 1e7), sheet_x = rnd.uniform(-1e7, 1e7);
    sheet.push_back(Eigen::Vector3d(sheet_x, sheet_y, 0.));
  }
  for(const auto* points : {&line, &sheet}) {
    const SD::internal::Point_grid grid(*points, 0.01);
    Eigen::Vector3d lower = points->front(), upper = lower;
    for(const Eigen::Vector3d& p : *points) {
      lower = lower.cwiseMin(p);
      upper = upper.cwiseMax(p);
    }
    double cells = 1;
    for(int i = 0; i < 3; ++i)
      cells *= std::floor((upper[i] - lower[i]) / grid.cell_size()) + 1;
    EXPECT_LE(cells, double(1 << 21));
    std::size_t index;
    EXPECT_EQ(grid.nearest_within_cell_size((*points)[7], index), 0.);
    EXPECT_EQ((*points)[index], (*points)[7]);
  }
}

TEST(PairSamples, PointGridGivesTheNearestPointWithinItsCell)
{
  // Against brute force, on points of a unit sphere (a surface, as the
  // support is) and on a degenerate set (all points on one segment): where
  // the nearest point is within the cell size, the grid returns its squared
  // distance exactly (the k-d tree's) and a point at that distance;
  // elsewhere, a value above it and no point. Queries near the surface, off
  // it, far outside the grid, and exactly on points.
  sd_test::Random rnd(35);
  std::vector<Eigen::Vector3d> sphere, segment;
  for(int k = 0; k < 3000; ++k) {
    sphere.push_back(rnd.unit_vector());
    segment.push_back(Eigen::Vector3d(rnd.uniform(-1, 1), 0.5, 0.5));
  }
  auto far_away = [&rnd] { // one draw per statement: see sd_test::Random
    const Eigen::Vector3d away = rnd.unit_vector() * 5.;
    return Eigen::Vector3d(rnd.in_ball(1.) + away);
  };
  for(const auto* points : {&sphere, &segment})
    for(double h : {0.01, 0.05, 0.3, 10.}) {
      const SD::internal::Point_grid grid(*points, h);
      ASSERT_GE(grid.cell_size(), h);
      std::size_t within = 0;
      for(int k = 0; k < 2000; ++k) {
        const Eigen::Vector3d q = k % 4 == 0   ? (*points)[k % points->size()]
                                  : k % 4 == 1 ? Eigen::Vector3d((*points)[k].normalized() * (1 + rnd.uniform(-0.05, 0.05)))
                                  : k % 4 == 2 ? rnd.in_ball(1.5)
                                               : far_away();
        double brute = std::numeric_limits<double>::infinity();
        for(const Eigen::Vector3d& p : *points) {
          const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
          brute = std::min(brute, dx * dx + dy * dy + dz * dz);
        }
        const double d2 = grid.squared_distance_within_cell_size(q);
        std::size_t index;
        ASSERT_EQ(grid.nearest_within_cell_size(q, index), d2);
        const double h2 = grid.cell_size() * grid.cell_size();
        if(grid.empty_within_cell_size(q)) {
          ASSERT_GT(brute, h2) << "h " << h << " query " << q.transpose();
        }
        if(brute <= h2) {
          ASSERT_EQ(d2, brute) << "h " << h << " query " << q.transpose();
          ASSERT_LT(index, points->size());
          const Eigen::Vector3d& p = (*points)[index];
          const double dx = q.x() - p.x(), dy = q.y() - p.y(), dz = q.z() - p.z();
          ASSERT_EQ(dx * dx + dy * dy + dz * dz, brute);
          ++within;
        } else {
          ASSERT_GT(d2, h2) << "h " << h << " query " << q.transpose();
          ASSERT_EQ(index, SD::internal::Point_grid::none);
        }
      }
      EXPECT_GE(within, 500u) << "h " << h; // the queries on the points at least
    }
  EXPECT_GT(SD::internal::Point_grid(std::vector<Eigen::Vector3d>(), 0.1).squared_distance_within_cell_size(
                Eigen::Vector3d::Zero()),
            1e300);
}

TEST(PairSamples, PatchErrorIsExactWhereCellsAreCrowded)
{
  // Support points on a unit sphere and, far denser, on a short segment: the
  // patch test of a grid whose crowded cells are left to the tree gives the
  // result of the whole grid's and of brute force (the mean distance when
  // within the threshold, infinity otherwise)
  sd_test::Random rnd(49);
  std::vector<Eigen::Vector3d> support;
  std::vector<SD::internal::Pairing_kernel::Point_3> points;
  for(int k = 0; k < 4000; ++k) {
    support.push_back(k % 2 == 0 ? rnd.unit_vector() : Eigen::Vector3d(rnd.uniform(0.9, 1.1), 0., 0.));
    points.push_back(SD::internal::to_point(support.back()));
  }
  const SD::internal::Pairing_search::Tree tree(points.begin(), points.end());
  const double threshold = 0.02;
  const SD::internal::Point_grid whole(support, 4. * threshold), crowded(support, 4. * threshold, 16);
  std::size_t accepted = 0;
  for(int trial = 0; trial < 400; ++trial) {
    std::vector<Eigen::Vector3d> patch;
    for(std::size_t k = 0; k < SD::internal::patch_size; ++k)
      patch.push_back(support[(37 * trial + 331 * k) % support.size()]);
    Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
    A.topLeftCorner<3, 3>() = Eigen::AngleAxisd(0.02 * (trial % 5), rnd.unit_vector()).toRotationMatrix();
    A.topRightCorner<3, 1>() = 0.01 * (trial % 3) * rnd.unit_vector();
    double brute = 0;
    for(const Eigen::Vector3d& p : patch) {
      const Eigen::Vector3d q = A.topLeftCorner<3, 3>() * p + A.topRightCorner<3, 1>();
      double d2 = std::numeric_limits<double>::infinity();
      for(const Eigen::Vector3d& x : support)
        d2 = std::min(d2, (q - x).squaredNorm());
      brute += std::sqrt(d2) / double(patch.size());
    }
    const double with_crowded = SD::internal::patch_error(patch, A, crowded, tree, threshold);
    ASSERT_EQ(with_crowded, SD::internal::patch_error(patch, A, whole, tree, threshold)) << "trial " << trial;
    if(brute <= threshold * (1 - 1e-9)) {
      ASSERT_NEAR(with_crowded, brute, 1e-12) << "trial " << trial;
      ++accepted;
    } else if(brute > threshold * (1 + 1e-9)) {
      ASSERT_EQ(with_crowded, std::numeric_limits<double>::infinity()) << "trial " << trial;
    }
  }
  EXPECT_GE(accepted, 50u);
  EXPECT_LE(accepted, 350u);
}

// ---- mean shift --------------------------------------------------------------

namespace {

// Mean point error of the cluster's transformation against T or T^-1, over a
// unit ball about c (a copy's radius is about 1).
double cluster_error(const SD::Cluster& cluster, const SD::Transformation_cloud& cloud, const Eigen::Matrix4d& T,
                     const Eigen::Vector3d& c)
{
  const SD::Sim3_log_map<> lie;
  const Eigen::Matrix4d A = cloud.normalization.inverse() * lie.exp(cluster.center) * cloud.normalization;
  return std::min(mean_point_error(A, T, c), mean_point_error(A, T.inverse(), c));
}

} // namespace

TEST(ClusterTransformations, TopModesAreTheTrueSymmetriesOfThreeCopies)
{
  const Three_copies scene(31);
  const auto samples = SD::sample_surface(scene.mesh, SDP::number_of_samples(2000));
  const auto cloud = SD::pair_samples<CGAL::Parallel_if_available_tag>(samples, SDP::rigid_only(true));
  SD::Detection_statistics stats;
  const auto clusters = SD::cluster_transformations<CGAL::Parallel_if_available_tag>(
      cloud, SDP::metric(SD::Adjoint_invariant_metric<>(), SDP::statistics(&stats)));
  ASSERT_GE(clusters.size(), 3u);
  EXPECT_GT(stats.kernel_size, 0.);
  const Eigen::Vector3d c0 = (scene.placements[0] * Eigen::Vector4d(0, 0, 0, 1)).head<3>();
  const Eigen::Vector3d c1 = (scene.placements[1] * Eigen::Vector4d(0, 0, 0, 1)).head<3>();
  const std::vector<Eigen::Matrix4d> truth = scene.truth();
  // each true symmetry is one of the three most-voted modes, before any
  // refinement within 10% of a copy's radius (extraction refines further)
  for(std::size_t k = 0; k < truth.size(); ++k) {
    const Eigen::Vector3d& c = k < 2 ? c0 : c1;
    double best = 1e9;
    for(std::size_t m = 0; m < 3; ++m)
      best = std::min(best, cluster_error(clusters[m], cloud, truth[k], c));
    EXPECT_LT(best, 0.1) << "true symmetry " << k;
  }
  for(std::size_t m = 0; m + 1 < clusters.size(); ++m)
    ASSERT_GE(clusters[m].members.size(), clusters[m + 1].members.size());
}

TEST(ClusterTransformations, InvariantUnderSimilaritiesAndThreadCount)
{
  const Three_copies scene(35);
  const auto a_cloud = SD::pair_samples(SD::sample_surface(scene.mesh, SDP::number_of_samples(800)));
  const auto a = SD::cluster_transformations(a_cloud);
  const auto p = SD::cluster_transformations<CGAL::Parallel_if_available_tag>(a_cloud);
  ASSERT_EQ(a.size(), p.size());
  for(std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].center, p[k].center);
    ASSERT_EQ(a[k].members, p[k].members);
  }
  // the moved input: the same votes rotated, so the same modes rotated
  sd_test::Random rnd(36);
  const Eigen::Matrix3d R = rnd.rotation();
  const Eigen::Matrix4d F = sd_test::similarity(250., R, rnd.in_ball(800.));
  const auto b_cloud = SD::pair_samples(SD::sample_surface(sd_test::transformed(scene.mesh, F), SDP::number_of_samples(800)));
  const auto b = SD::cluster_transformations(b_cloud);
  // the thousands of one-vote noise modes may merge differently in the last
  // bit (rounding differs in rotated coordinates); the modes that matter may not
  ASSERT_NEAR(double(a.size()), double(b.size()), 0.002 * a.size());
  for(std::size_t k = 0; k < std::min<std::size_t>(a.size(), 10); ++k) {
    EXPECT_EQ(a[k].members, b[k].members) << "cluster " << k;
    Eigen::Matrix<double, 7, 1> rotated = a[k].center;
    rotated.head<3>() = R * a[k].center.head<3>();
    rotated.segment<3>(3) = R * a[k].center.segment<3>(3);
    // a mode and its negation are the same symmetry (T and T^-1, eq. 14)
    EXPECT_LE(std::min((rotated - b[k].center).norm(), (rotated + b[k].center).norm()), 1e-6 * (1 + rotated.norm()))
        << "cluster " << k;
  }
}

TEST(ClusterTransformations, VoteIndexReportsEachVoteOnceAndStridesDenseBalls)
{
  // votes around the origin, so that a ball and its mirror ball through 0 overlap
  sd_test::Random rnd(41);
  std::vector<Eigen::Matrix<double, 7, 1> > logs(20000);
  for(auto& l : logs) {
    l.head<3>() = rnd.in_ball(0.3);
    l.segment<3>(3) = rnd.in_ball(1.);
    l[6] = rnd.uniform(-0.1, 0.1);
  }
  std::vector<std::size_t> ids(logs.size());
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  const double alpha = 1, gamma = 2;
  const std::size_t cap = 500;
  const SD::internal::Vote_index index(logs, ids, alpha, gamma, cap);
  const SD::Adjoint_invariant_metric<> m(alpha, 1., gamma);
  auto in_ball = [&](const Eigen::Matrix<double, 7, 1>& x, std::size_t id, double r) {
    return std::min(m.lower_bound(x - logs[id]), m.lower_bound(x + logs[id])) <= r * r;
  };
  for(double r : {0.05, 0.1, 0.15, 0.3}) {
    Eigen::Matrix<double, 7, 1> x = logs[7];
    x.head<3>() *= 0.1; // near 0: both balls meet
    std::size_t truth = 0;
    for(std::size_t id : ids)
      truth += in_ball(x, id, r);
    // from the finest level, and from the coarsest one (a climb's last level)
    for(std::size_t start : {std::size_t(0), index.levels.size() - 1}) {
      double weight = 0;
      std::size_t level = start;
      const std::vector<std::size_t> found = index.near(x, r, weight, level);
      EXPECT_EQ(weight, double(std::size_t(1) << (2 * level)));
      for(std::size_t id : found)
        EXPECT_TRUE(in_ball(x, id, r * (1 + 1e-12)));
      std::vector<std::size_t> unique = found;
      std::sort(unique.begin(), unique.end());
      unique.erase(std::unique(unique.begin(), unique.end()), unique.end());
      EXPECT_EQ(unique.size(), found.size()) << "a vote in both balls is reported once";
      if(truth <= cap) {
        EXPECT_EQ(weight, 1.);
        EXPECT_EQ(found.size(), truth) << "radius " << r;
      } else {
        // a strided subset: at most cap votes, each standing for `weight`
        EXPECT_GT(weight, 1.);
        EXPECT_LE(found.size(), cap);
        EXPECT_NEAR(weight * found.size(), double(truth), 0.2 * truth) << "radius " << r;
      }
    }
  }
}

TEST(ClusterTransformations, ManyIdenticalVotesAreOneKeyOfTheIndex)
{
  // 200,000 votes of one translation (an exact lattice's corners vote so)
  // among 2,000 scattered ones: a k-d tree grows a level per copy of a key,
  // and this one overflowed the stack
  sd_test::Random rnd(47);
  SD::Transformation_cloud cloud;
  Eigen::Matrix<double, 7, 1> same;
  same << 0, 0, 0, 0.25, 0, 0, 0;
  auto vote = [&](const Eigen::Matrix<double, 7, 1>& l) {
    SD::Transformation t;
    t.matrix = SD::Sim3_log_map<>().exp(l);
    t.log = l;
    cloud.transformations.push_back(t);
  };
  for(int k = 0; k < 200000; ++k)
    vote(same);
  for(int k = 0; k < 2000; ++k) {
    Eigen::Matrix<double, 7, 1> l = Eigen::Matrix<double, 7, 1>::Zero();
    l.head<3>() = rnd.in_ball(1.);
    l.segment<3>(3) = rnd.in_ball(1.);
    vote(l);
  }
  const auto seq = SD::cluster_transformations(cloud);
  const auto par = SD::cluster_transformations<CGAL::Parallel_if_available_tag>(cloud);
  ASSERT_FALSE(seq.empty());
  ASSERT_EQ(seq.size(), par.size());
  for(std::size_t k = 0; k < seq.size(); ++k)
    ASSERT_EQ(seq[k].members, par[k].members);
  EXPECT_EQ((seq[0].center - same).norm(), 0.);
  ASSERT_EQ(seq[0].members.size(), 200000u);
  for(std::size_t k = 0; k < 200000; ++k)
    ASSERT_EQ(seq[0].members[k], k) << "each vote once, in vote order";
  // the index reports every vote of a shared key, each once
  std::vector<Eigen::Matrix<double, 7, 1> > logs(1000, same);
  std::vector<std::size_t> ids(logs.size());
  std::iota(ids.begin(), ids.end(), std::size_t(0));
  EXPECT_EQ(SD::internal::Vote_index(logs, ids, 1., 1.).near(same, 0.01), ids);
}

TEST(ClusterTransformations, ContinuumOfNearSymmetriesIsBoundedAndKeepsTheTrueMode)
{
  // A flat-like continuum: 150,000 votes of one noisy rotation whose
  // translations spread across its axis, where the metric barely separates
  // them, so every kernel ball holds nearly all of them (without a cap on a
  // ball's votes, the 200 seeds' climbs would evaluate about 2 10^9 kernels);
  // and a true symmetry of 400 votes
  sd_test::Random rnd(43);
  SD::Transformation_cloud cloud;
  cloud.normalization = Eigen::Matrix4d::Identity();
  auto vote = [&](const Eigen::Vector3d& omega, const Eigen::Vector3d& u, double s) {
    SD::Transformation t;
    t.matrix = Eigen::Matrix4d::Identity();
    t.log << omega, u, s;
    cloud.transformations.push_back(t);
  };
  const Eigen::Vector3d axis(0, 0, 0.5), true_omega(0.9, 0.3, 0.), true_u(0.2, -0.4, 0.3);
  for(int k = 0; k < 150000; ++k) { // one draw per statement: see sd_test::Random
    const double s = rnd.uniform(-1, 1), y = rnd.uniform(-1, 1), x = rnd.uniform(-1, 1);
    vote(axis + 0.02 * rnd.in_ball(1.), Eigen::Vector3d(x, y, 0.), 0.02 * s);
  }
  for(int k = 0; k < 400; ++k) {
    const Eigen::Vector3d du = rnd.in_ball(1.);
    vote(true_omega + 0.01 * rnd.in_ball(1.), true_u + 0.01 * du, 0.);
  }
  const SD::Adjoint_invariant_metric<> metric(1., 1., 1., 0.02);
  const auto seq = SD::cluster_transformations(cloud, SDP::number_of_seeds(200, SDP::metric(metric)));
  const auto par = SD::cluster_transformations<CGAL::Parallel_if_available_tag>(cloud, SDP::number_of_seeds(200, SDP::metric(metric)));
  ASSERT_EQ(seq.size(), par.size());
  for(std::size_t k = 0; k < seq.size(); ++k)
    ASSERT_EQ(seq[k].members, par[k].members);
  Eigen::Matrix<double, 7, 1> truth;
  truth << true_omega, true_u, 0.;
  std::size_t best = seq.size();
  for(std::size_t k = 0; k < seq.size(); ++k)
    if(metric.inverse_aware_distance(seq[k].center, truth) < 1e-3 && best == seq.size())
      best = k;
  ASSERT_LT(best, seq.size()) << "the true mode is found";
  EXPECT_GE(seq[best].members.size(), 360u) << "and keeps its votes";
}

namespace {

// RMS distance from T c to `surface`, over the elements' centroids c
template <class Surface>
double rms_mapped_distance(const Surface& surface, const Eigen::Matrix4d& T)
{
  std::vector<Eigen::Vector3d> points;
  for(std::size_t f = 0; f < surface.number_of_faces(); ++f)
    points.push_back(surface.centroid(f));
  double sum = 0;
  for(double d : SD::internal::distances(surface, T, points))
    sum += d * d;
  return std::sqrt(sum / points.size());
}

// an n x n grid of the unit square in z = 0, with Gaussian noise of
// standard deviation `sigma` on z
Mesh noisy_square(int n, double sigma, unsigned seed)
{
  Mesh m;
  std::mt19937_64 gen(seed);
  std::normal_distribution<double> normal(0., sigma);
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i)
      v.push_back(m.add_vertex(sd_test::K::Point_3(double(i) / n, double(j) / n, normal(gen))));
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const auto a = v[j * (n + 1) + i], b = v[j * (n + 1) + i + 1], c = v[(j + 1) * (n + 1) + i],
                 d = v[(j + 1) * (n + 1) + i + 1];
      m.add_face(a, b, d);
      m.add_face(a, d, c);
    }
  return m;
}

} // namespace

TEST(SurfaceIndex, DenoisedSurfaceMapsOntoItselfWithinAFractionOfTheNoise)
{
  // A sphere with 1 mean edge of vertex noise: a rotation maps its faces
  // about 0.3 edge from the raw surface, and on the denoised one (mean
  // centroids and normals over 10 noise levels) within the noise of the
  // mean of the ~180 vertices of a disc (expected 0.1 edge, measured 0.13)
  const Mesh clean = sd_test::sphere(1., 192, 96);
  const double edge = sd_test::mean_edge_length(clean);
  const Mesh noisy = sd_test::with_noise(clean, 1., 5);
  const double radius = 10. * 0.6 * edge; // 10 noise levels of a point on a face
  const SD::internal::Surface_index raw(noisy, get(CGAL::vertex_point, noisy), radius);
  const SD::internal::Surface_index denoised(noisy, get(CGAL::vertex_point, noisy), radius, true);
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(1., Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  const double e_raw = rms_mapped_distance(raw, T), e_denoised = rms_mapped_distance(denoised, T);
  EXPECT_GT(e_raw, 0.25 * edge);
  EXPECT_LT(e_denoised, 0.2 * edge);
  EXPECT_LT(e_denoised, 0.5 * e_raw);
  // the same inertia (of the triangles, not of the smoothed centroids)
  EXPECT_LT((raw.second_moment(Eigen::Vector3d::Zero()) - denoised.second_moment(Eigen::Vector3d::Zero())).norm(), 1e-12);
  // a point off the surface is as far from the denoised one
  const Eigen::Vector3d off(0., 0., 1.5);
  EXPECT_NEAR((denoised.closest(off).first - off).norm(), 0.5, 0.05);
  EXPECT_NEAR(denoised.near_face(off).first, 0.5, 0.05);

  // beyond the border of a noisy square, a point misses it by its distance
  // to the border, not by its height over the plane
  const double sigma = 0.5 / 100;
  const Mesh square = noisy_square(100, sigma, 6);
  const SD::internal::Surface_index sheet(square, get(CGAL::vertex_point, square), 10. * 0.6 * sigma, true);
  const Eigen::Vector3d beside(1.3, 0.5, 0.);
  EXPECT_GT((sheet.closest(beside).first - beside).norm(), 0.25);
  const Eigen::Vector3d above(0.5, 0.5, 0.1);
  EXPECT_NEAR((sheet.closest(above).first - above).norm(), 0.1, 2. * sigma);
}

TEST(SurfaceIndex, QueriesAgreeWithBruteForceOnFacesOfManySizes)
{
  // pinion.off: faces from 1/20 to 20 times the median area. Against brute
  // force over all faces: near_face() is the distance to the face it names,
  // never below the distance to the nearest triangle, closest() is at that
  // distance, and beyond(p, b) holds only where near_face(p) exceeds b, yet
  // for most far points.
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(data_file("meshes/pinion.off"), m));
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  const SD::internal::Surface_index surface(m, get(CGAL::vertex_point, m), 0., false, CGAL::Parallel_if_available_tag());
  typedef sd_test::K K;
  const std::vector<K::Triangle_3> triangles = triangles_of(m);
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(m);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  const Eigen::Vector3d center(0.5 * (box.xmin() + box.xmax()), 0.5 * (box.ymin() + box.ymax()), 0.5 * (box.zmin() + box.zmax()));
  sd_test::Random rnd(41);
  std::size_t far = 0, far_beyond = 0;
  for(int k = 0; k < 1500; ++k) {
    const std::size_t f = static_cast<std::size_t>(rnd.uniform(0, double(surface.number_of_faces()) - 1));
    const Eigen::Vector3d q = k % 3 == 0   ? Eigen::Vector3d(surface.centroid(f) + 0.003 * diagonal * rnd.unit_vector())
                              : k % 3 == 1 ? Eigen::Vector3d(center + 0.6 * diagonal * rnd.in_ball(1.))
                                           : Eigen::Vector3d(center + 2. * diagonal * rnd.unit_vector());
    double nearest_triangle = std::numeric_limits<double>::infinity();
    for(std::size_t g = 0; g < surface.number_of_faces(); ++g) {
      nearest_triangle = std::min(nearest_triangle, CGAL::squared_distance(K::Point_3(q.x(), q.y(), q.z()), triangles[g]));
    }
    const auto hit = surface.near_face(q);
    ASSERT_NEAR(hit.first, std::sqrt(CGAL::squared_distance(K::Point_3(q.x(), q.y(), q.z()), triangles[hit.second])),
                1e-9 * diagonal);
    ASSERT_GE(hit.first, std::sqrt(nearest_triangle) - 1e-9 * diagonal);
    ASSERT_NEAR((surface.closest(q).first - q).norm(), std::sqrt(nearest_triangle), 1e-9 * diagonal);
    for(double bound : {0.001 * diagonal, 0.01 * diagonal, 0.05 * diagonal}) {
      if(surface.beyond(q, bound)) {
        ASSERT_GT(hit.first, bound) << "query " << q.transpose();
      }
    }
    if(k % 3 == 2) {
      ++far;
      far_beyond += surface.beyond(q, 0.01 * diagonal) ? 1 : 0;
    }
  }
  EXPECT_GT(far_beyond, far / 2);
}

TEST(SurfaceIndex, NearFaceSeesTheSurfaceAcrossLongTriangles)
{
  // the unit square as a fan of 40 slivers from one corner: near that
  // corner the nearest centroids are 0.4 to 0.6 away, on triangles the
  // points are not over, as on the long triangles of a coarse CAD mesh
  typedef sd_test::K::Point_3 P;
  Mesh fan;
  const auto apex = fan.add_vertex(P(0, 0, 0));
  std::vector<Mesh::Vertex_index> rim;
  for(int i = 0; i <= 20; ++i)
    rim.push_back(fan.add_vertex(P(1, i / 20., 0)));
  for(int i = 19; i >= 0; --i)
    rim.push_back(fan.add_vertex(P(i / 20., 1, 0)));
  for(std::size_t k = 0; k + 1 < rim.size(); ++k)
    fan.add_face(apex, rim[k], rim[k + 1]);
  const SD::internal::Surface_index surface(fan, get(CGAL::vertex_point, fan));
  const double bound = 0.01;
  sd_test::Random rnd(5);
  for(int k = 0; k < 200; ++k) {
    const double y = rnd.uniform(0., 1.), x = rnd.uniform(0., 1.); // one draw per statement: see sd_test::Random
    const Eigen::Vector3d on(x, y, 0.);
    const auto hit = surface.near_face(on, bound);
    ASSERT_LE(hit.first, bound) << "point " << on.transpose();
    ASSERT_FALSE(surface.beyond(on, bound)) << "point " << on.transpose(); // 11% with sqrt(area) as margin()
    const Eigen::Vector3d above = on + Eigen::Vector3d(0, 0, 2. * bound);
    ASSERT_GT(surface.near_face(above, bound).first, bound) << "point " << above.transpose();
  }
  // a point beyond the square's corner is as far as that corner
  EXPECT_NEAR(surface.near_face(Eigen::Vector3d(-0.3, -0.4, 0.), 0.6).first, 0.5, 1e-12);
}

TEST(SurfaceIndex, NearFaceIsNotThePlaneOfAFaceBeyondItsEdges)
{
  // a floor (the unit square, two triangles) and a wall 3 high folded up on
  // its edge y = 0: beyond the fold, in the floor's plane, the surface is the
  // fold's distance away, while the floor's large triangle is still the one
  // of nearest centroid, within its area's square root of it
  typedef sd_test::K::Point_3 P;
  Mesh fold;
  const auto a = fold.add_vertex(P(0, 0, 0)), b = fold.add_vertex(P(1, 0, 0)), c = fold.add_vertex(P(1, 1, 0)),
             d = fold.add_vertex(P(0, 1, 0)), e = fold.add_vertex(P(0, 0, 3)), f = fold.add_vertex(P(1, 0, 3));
  fold.add_face(a, b, c);
  fold.add_face(a, c, d);
  fold.add_face(b, a, e);
  fold.add_face(b, e, f);
  const SD::internal::Surface_index surface(fold, get(CGAL::vertex_point, fold));
  EXPECT_NEAR(surface.near_face(Eigen::Vector3d(0.5, -0.3, 0.), 0.05).first, 0.3, 1e-12);
  // on a grid in and above the floor's plane: never nearer than the surface
  // is (the triangles, brute force), and within the bound, not beyond it,
  // where the surface is
  const double bound = 0.05;
  const std::vector<sd_test::K::Triangle_3> triangles = triangles_of(fold);
  for(double z : {0., 0.5 * bound})
    for(int i = 0; i <= 22; ++i)
      for(int j = 0; j <= 24; ++j) {
        const Eigen::Vector3d p(-0.6 + 0.1 * i, -0.8 + 0.1 * j, z);
        double exact = std::numeric_limits<double>::infinity();
        for(const sd_test::K::Triangle_3& t : triangles)
          exact = (std::min)(exact, std::sqrt(CGAL::squared_distance(P(p.x(), p.y(), p.z()), t)));
        const double near = surface.near_face(p, bound).first;
        ASSERT_GE(near, exact - 1e-12) << "point " << p.transpose();
        if(exact <= bound) {
          ASSERT_LE(near, bound) << "point " << p.transpose();
          ASSERT_FALSE(surface.beyond(p, bound)) << "point " << p.transpose();
        }
      }
}

TEST(SurfaceIndex, NearFaceIsWithinTheBoundOnTheSurfaceOfACoarseCadPart)
{
  // CGAL's P.off, an extruded letter of 52 triangles up to 3 units across
  // (1 thick): a point on a cap near a wall lies over a wall triangle whose
  // centroid is the nearest, a sixth of a unit away in its plane. At points
  // of every triangle, and just off them along the normal, near_face() is
  // the distance to the face it names, and within the bound (when it was
  // that wall's distance instead, the exact mirror across the letter's
  // mid-plane mapped 45% of its area, its large faces tested at their inner
  // points)
  Mesh m;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(data_file("meshes/P.off"), m));
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  const SD::internal::Surface_index surface(m, get(CGAL::vertex_point, m));
  typedef sd_test::K K;
  const std::vector<K::Triangle_3> triangles = triangles_of(m);
  const double bound = 0.01;
  sd_test::Random rnd(43);
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 40; ++k) {
      double a = rnd.uniform(0., 1.), b = rnd.uniform(0., 1.);
      if(a + b > 1) {
        a = 1 - a;
        b = 1 - b;
      }
      const K::Triangle_3& t = triangles[f];
      const K::Point_3 on = t[0] + a * (t[1] - t[0]) + b * (t[2] - t[0]);
      const Eigen::Vector3d p = Eigen::Vector3d(on.x(), on.y(), on.z()) + rnd.uniform(-0.5, 0.5) * bound * surface.normal(f);
      const auto hit = surface.near_face(p, bound);
      ASSERT_LE(hit.first, bound) << "face " << f << ", point " << p.transpose();
      ASSERT_NEAR(hit.first, std::sqrt(CGAL::squared_distance(K::Point_3(p.x(), p.y(), p.z()), triangles[hit.second])), 1e-12)
          << "face " << f << ", point " << p.transpose();
      ASSERT_FALSE(surface.beyond(p, bound)) << "face " << f << ", point " << p.transpose();
    }
}

TEST(SurfaceIndex, LargeFacesMapOntoTheSurfaceOnlyWhereTheirInnerPointsDo)
{
  // the unit square (two triangles) moved by 0.5 along x: the centroid of
  // the triangle (0,0) (1,1) (0,1) lands on the square, the point halfway
  // to its corner (1,1) 0.17 beyond its edge. At a tolerance of 0.05 the
  // triangle is more than 16 tolerances squared, and that point beyond 2
  // tolerances: it does not map; at 0.2 the triangle is not that large,
  // and its centroid stands for it
  typedef sd_test::K::Point_3 P;
  Mesh square;
  const auto a = square.add_vertex(P(0, 0, 0)), b = square.add_vertex(P(1, 0, 0)), c = square.add_vertex(P(1, 1, 0)),
             d = square.add_vertex(P(0, 1, 0));
  square.add_face(a, b, c);
  square.add_face(a, c, d);
  const SD::internal::Surface_index surface(square, get(CGAL::vertex_point, square));
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T(0, 3) = 0.5;
  const Eigen::Matrix3d normal_map = Eigen::Matrix3d::Identity();
  std::size_t upper = 0; // the face of centroid (1/3, 2/3)
  if(surface.centroid(1).y() > surface.centroid(0).y())
    upper = 1;
  EXPECT_FALSE(SD::internal::maps_onto(surface, T, normal_map, upper, 0.05));
  EXPECT_TRUE(SD::internal::maps_onto(surface, T, normal_map, upper, 0.2));
  EXPECT_TRUE(SD::internal::maps_onto(surface, Eigen::Matrix4d::Identity(), normal_map, upper, 0.05));
  EXPECT_FALSE(SD::internal::maps_onto(surface, T, normal_map, 1 - upper, 0.05)); // its centroid maps beyond
}

TEST(SurfaceComponents, PartsThatNoSeedReachesJoinWhenTheyMapAsAWhole)
{
  // a blob, its mirror image through the plane x = 1.8, and a copy of the
  // blob above them: the reflection maps the first two onto each other, not
  // the third, and growing from a face of the first reaches neither
  const Mesh shape = sd_test::blob(3);
  Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
  reflection(0, 0) = -1.;
  reflection(0, 3) = 3.6;
  Mesh scene = shape, mirrored = sd_test::transformed(shape, reflection);
  CGAL::Polygon_mesh_processing::reverse_face_orientations(mirrored);
  scene.join(mirrored);
  scene.join(sd_test::transformed(shape, sd_test::translation(Eigen::Vector3d(0., 0., 5.))));
  const SD::internal::Surface_index surface(scene, get(CGAL::vertex_point, scene));
  const SD::internal::Surface_components components(surface);
  ASSERT_EQ(components.size(), 3u);
  const double tolerance = 0.01, third = surface.total_area() / 3.;
  std::vector<std::size_t> region = SD::internal::grow_region(surface, reflection, {0}, tolerance);
  ASSERT_NEAR(SD::internal::area_of(surface, region), third, 0.01 * third);
  SD::internal::add_unreached_components(surface, components, reflection, region, tolerance);
  EXPECT_NEAR(SD::internal::area_of(surface, region), 2. * third, 0.02 * third);
  EXPECT_TRUE(std::is_sorted(region.begin(), region.end()));
  const std::size_t first_of_third = 2 * shape.number_of_faces();
  EXPECT_TRUE(std::none_of(region.begin(), region.end(), [&](std::size_t f) { return f >= first_of_third; }));
}

TEST(SurfaceCells, CoverTheSurfaceOnceAndResolveRegionsLikeTheFineGrowth)
{
  // A torus of 160,000 faces with a bump: a turn about its axis maps it onto
  // itself except at the bump and where the bump lands, so a region's border
  // crosses cells
  const Mesh m = sd_test::parametric_torus(400, 200, [](double u, double v) {
    const double d2 = std::pow(std::remainder(u, 2 * M_PI), 2) + std::pow(std::remainder(v - 1., 2 * M_PI), 2);
    const double r = 0.6 * (1. + 0.4 * std::exp(-d2 / 0.05));
    return Eigen::Vector3d((2. + r * std::cos(v)) * std::cos(u), (2. + r * std::cos(v)) * std::sin(u), r * std::sin(v));
  });
  const SD::internal::Surface_index fine(m, get(CGAL::vertex_point, m));
  const SD::internal::Surface_cells<SD::internal::Surface_index> cells(fine, 4096);
  ASSERT_LE(cells.number_of_faces(), 2u * 4096u);
  ASSERT_GE(cells.number_of_faces(), 3600u);
  double area = 0;
  for(std::size_t c = 0; c < cells.number_of_faces(); ++c)
    area += cells.area(c);
  EXPECT_NEAR(area, fine.total_area(), 1e-9 * fine.total_area()) << "each face in one cell";

  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Eigen::AngleAxisd(1., Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const double tolerance = 0.01;
  const std::size_t seed = 2 * 200 * 200; // at u = pi, far from the bump
  const std::vector<std::size_t> by_faces = SD::internal::grow_region(fine, T, {seed}, tolerance);
  const std::vector<std::size_t> by_cells = cells.resolve(
      T, SD::internal::grow_region(cells, T, {cells.element_of(seed)}, tolerance), tolerance);
  const double fine_area = SD::internal::area_of(fine, by_faces);
  ASSERT_LT(fine_area, 0.97 * fine.total_area()) << "the bump is not mapped";
  ASSERT_GT(fine_area, 0.8 * fine.total_area());
  std::vector<std::size_t> differ;
  std::set_symmetric_difference(by_faces.begin(), by_faces.end(), by_cells.begin(), by_cells.end(),
                                std::back_inserter(differ));
  EXPECT_LT(SD::internal::area_of(fine, differ), 0.002 * fine_area);
  EXPECT_TRUE(std::is_sorted(by_cells.begin(), by_cells.end()));
}

// ---- cancellation -------------------------------------------------------------

// Threads that report their steps as fast as they can: the callback is
// called by one of them at a time, with fractions in the loop's range that
// never decrease, and once it refuses (its 5th call) it is not called
// again and every thread's next step answers false.
TEST(Progress, AsksOneThreadAtATimeAndNeverAfterARefusal)
{
  std::atomic<int> inside{0};
  bool overlapped = false;
  std::vector<double> seen;
  SD::internal::Progress progress([&](double x) {
    overlapped = overlapped || inside.fetch_add(1) != 0;
    seen.push_back(x);
    const bool go = seen.size() < 5;
    inside.fetch_sub(1);
    return go;
  });
  const std::size_t steps = std::size_t(1) << 40;
  SD::internal::Progress::Loop loop(progress, 0.25, 0.75, steps);
  std::atomic<int> stopped{0};
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  std::vector<std::thread> threads;
  for(int t = 0; t < 4; ++t)
    threads.emplace_back([&] {
      while(std::chrono::steady_clock::now() < deadline)
        if(!loop.step()) {
          ++stopped;
          return;
        }
    });
  for(std::thread& t : threads)
    t.join();
  EXPECT_EQ(stopped.load(), 4) << "a thread ran until the deadline";
  EXPECT_TRUE(progress.cancelled());
  EXPECT_FALSE(overlapped);
  ASSERT_EQ(seen.size(), 5u);
  EXPECT_TRUE(std::is_sorted(seen.begin(), seen.end()));
  EXPECT_GE(seen.front(), 0.25);
  EXPECT_LE(seen.back(), 0.75);
  EXPECT_FALSE(progress(0.9));
  EXPECT_FALSE(progress.report(1.));
  EXPECT_EQ(seen.size(), 5u);
}

// Each stage, refused at its first question, returns nothing.
TEST(Progress, EachStageCancelledReturnsNothing)
{
  const Three_copies scene(31);
  const auto refuse = SDP::callback(std::function<bool(double)>([](double) { return false; }));
  EXPECT_TRUE(SD::sample_surface<CGAL::Parallel_if_available_tag>(scene.mesh, refuse).samples.empty());
  const auto samples = SD::sample_surface(scene.mesh);
  ASSERT_FALSE(samples.samples.empty());
  EXPECT_TRUE(SD::pair_samples<CGAL::Parallel_if_available_tag>(samples, refuse).transformations.empty());
  const auto cloud = SD::pair_samples(samples);
  ASSERT_FALSE(cloud.transformations.empty());
  EXPECT_TRUE(SD::cluster_transformations<CGAL::Parallel_if_available_tag>(cloud, refuse).empty());
}
