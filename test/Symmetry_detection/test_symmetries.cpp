// End-to-end tests of detect_symmetries() on scenes with exact ground truth,
// and on their moved, rotated and scaled copies.

#include <CGAL/Symmetry_detection/Euler_angle_map.h>
#include <CGAL/Symmetry_detection/Weighted_euclidean_metric.h>
#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/extract_symmetries.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>
#include <CGAL/Symmetry_detection/orient_normals.h>
#include <CGAL/Symmetry_detection/write_report_SVG.h>

#include "brute_force_group.h"
#include "expect_precondition.h"
#include "ground_truth.h"
#include "results.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace SD = CGAL::Symmetry_detection;
namespace SDP = CGAL::Symmetry_detection::parameters;
using sd_test::Mesh;
typedef CGAL::Parallel_if_available_tag Par;

namespace {

using sd_test::diagonal;
using sd_test::point_error;
using sd_test::points_of;
using sd_test::random_placements;

struct Copies_scene
{
  Mesh shape, mesh;
  std::vector<Eigen::Matrix4d> placements;
  // copy b's placement times copy a's inverse, and the source points (copy a)
  std::vector<std::pair<Eigen::Matrix4d, std::vector<Eigen::Vector3d> > > truth;
  Copies_scene(unsigned seed, const std::vector<Eigen::Matrix4d>& where) : shape(sd_test::blob(seed)), placements(where)
  {
    mesh = sd_test::copies(shape, placements);
    for(std::size_t a = 0; a < placements.size(); ++a)
      for(std::size_t b = a + 1; b < placements.size(); ++b)
        truth.emplace_back(placements[b] * placements[a].inverse(),
                           points_of(sd_test::transformed(shape, placements[a])));
  }
};

// a scan of m: its vertices with the normals of the mesh there
typedef std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> Point_with_normal;
std::vector<Point_with_normal> scan_of(Mesh m)
{
  auto normals = m.add_property_map<Mesh::Vertex_index, sd_test::K::Vector_3>("v:normal").first;
  CGAL::Polygon_mesh_processing::compute_vertex_normals(m, normals);
  std::vector<Point_with_normal> points;
  for(auto v : m.vertices())
    points.emplace_back(m.point(v), normals[v]);
  return points;
}

std::vector<sd_test::Point_symmetry> detect_points(const std::vector<Point_with_normal>& points)
{
  std::vector<sd_test::Point_symmetry> found;
  SD::detect_symmetries<Par>(points, std::back_inserter(found),
                             SDP::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                 .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  return found;
}

// a scan of m without normals, as the program takes one: its vertices, with
// normals estimated by jet fits on 18 neighbours (not oriented)
const auto scan_maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                           .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
std::vector<Point_with_normal> with_estimated_normals(const Mesh& m)
{
  std::vector<Point_with_normal> points;
  for(auto v : m.vertices())
    points.emplace_back(m.point(v), CGAL::NULL_VECTOR);
  CGAL::jet_estimate_normals<Par>(points, 18, scan_maps);
  return points;
}

template <class Symmetry>
std::vector<Eigen::Matrix4d> matrices_of(const std::vector<Symmetry>& found)
{
  std::vector<Eigen::Matrix4d> matrices;
  for(const Symmetry& s : found)
    matrices.push_back(s.matrix());
  return matrices;
}

std::vector<sd_test::Symmetry> detect(const Mesh& m, unsigned seed = 0)
{
  std::vector<sd_test::Symmetry> out;
  SD::detect_symmetries<Par>(m, std::back_inserter(out), SDP::random_seed(seed));
  return out;
}

// The true symmetries are the most-voted ones, each within `tolerance` of the
// scene's diagonal (mean point error over the source copy).
template <class Symmetry>
void expect_top_results_are(const std::vector<Symmetry>& found, const Copies_scene& scene, const Eigen::Matrix4d& F,
                            double tolerance)
{
  const double diag = diagonal(sd_test::transformed(scene.mesh, F));
  ASSERT_GE(found.size(), scene.truth.size());
  for(const auto& truth : scene.truth) {
    const Eigen::Matrix4d T = F * truth.first * F.inverse();
    std::vector<Eigen::Vector3d> source;
    for(const Eigen::Vector3d& p : truth.second)
      source.push_back((F * p.homogeneous()).head<3>());
    double best = 1e300;
    for(std::size_t k = 0; k < scene.truth.size(); ++k)
      best = std::min(best, point_error(found[k].matrix(), T, source));
    EXPECT_LT(best / diag, tolerance) << "true symmetry\n" << T;
  }
}

// The scale of each true similarity (or its inverse) is that of one of the
// top results, within 2%.
template <class Symmetry>
void expect_top_scales_are(const std::vector<Symmetry>& found, const Copies_scene& scene, const std::string& where)
{
  for(const auto& truth : scene.truth) {
    const double w = std::cbrt(truth.first.topLeftCorner<3, 3>().determinant());
    bool seen = false;
    for(std::size_t k = 0; k < scene.truth.size() && k < found.size(); ++k)
      seen |= std::abs(found[k].scale() - w) < 0.02 * w || std::abs(found[k].scale() - 1. / w) < 0.02 / w;
    EXPECT_TRUE(seen) << "scale " << w << ", " << where;
  }
}

} // namespace

TEST(DetectSymmetries, ThreeRigidCopiesUnderRandomSimilarities)
{
  const Copies_scene scene(41, random_placements(42, 3));
  expect_top_results_are(detect(scene.mesh), scene, Eigen::Matrix4d::Identity(), 0.005);
  sd_test::Random rnd(43);
  const double scales[] = {1e-3, 0.2, 1., 30., 1e3};
  for(double w : scales) {
    const Eigen::Matrix4d F = sd_test::random_similarity(rnd, w, 100. * 12.);
    const auto found = detect(sd_test::transformed(scene.mesh, F));
    expect_top_results_are(found, scene, F, 0.005);
    for(std::size_t k = 0; k < 3; ++k)
      EXPECT_NEAR(found[k].scale(), 1., 0.02);
  }
}

TEST(DetectSymmetries, BaselineOfThePaperRunsThroughTheSameEntryPoint)
{
  // The R^7 baseline of Mitra et al. (Euler angles and translation, the
  // weighted Euclidean metric, votes in the input's own coordinates),
  // plugged into detect_symmetries(): on three rigid copies as placed it
  // finds their three symmetries too, and its votes were not normalised
  const Copies_scene scene(41, random_placements(42, 3));
  std::vector<sd_test::Symmetry> baseline;
  SD::Detection_statistics stats;
  SD::detect_symmetries<Par>(
      scene.mesh, std::back_inserter(baseline),
      SDP::lie_algebra_map(SD::Euler_angle_map<>(),
                           SDP::metric(SD::Weighted_euclidean_metric<>(),
                                       SDP::normalize_input(false, SDP::statistics(&stats, SDP::random_seed(1))))));
  EXPECT_EQ(stats.normalization, Eigen::Matrix4d::Identity());
  expect_top_results_are(baseline, scene, Eigen::Matrix4d::Identity(), 0.005);
}

TEST(DetectSymmetries, PluggedMapMetricAndNormalisationEachChangeTheVoting)
{
  // Each of the three named parameters has an effect: the kernel size (a
  // fiftieth of the mean distance between votes) is measured in the map's
  // domain, with the metric, in the coordinates of the votes; on three rigid
  // copies as placed, the true symmetries are found with each
  const Copies_scene scene(41, random_placements(42, 3));
  auto kernel_size = [&](const auto& np, const std::string& what) {
    SCOPED_TRACE(what);
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(found), SDP::statistics(&stats, np));
    expect_top_results_are(found, scene, Eigen::Matrix4d::Identity(), 0.005);
    return stats.kernel_size;
  };
  const double plain = kernel_size(SDP::random_seed(1), "defaults");
  EXPECT_NE(kernel_size(SDP::lie_algebra_map(SD::Euler_angle_map<>(), SDP::random_seed(1)), "Euler angles"), plain);
  EXPECT_NE(kernel_size(SDP::metric(SD::Adjoint_invariant_metric<>(1., 1., 10., 0.02), SDP::random_seed(1)), "gamma 10"),
            plain);
  EXPECT_NE(kernel_size(SDP::normalize_input(false, SDP::random_seed(1)), "input coordinates"), plain);
}

TEST(DetectSymmetries, TheStagesOneByOneGiveWhatThePipelineGives)
{
  // extract_symmetries() after sample_surface(), pair_samples() and
  // cluster_transformations(), with the same named parameters: the same
  // symmetries (matrices, regions, votes) and the same statistics of the
  // extraction as detect_symmetries(), as placed and under a similarity,
  // on a mesh and on a point set
  const Copies_scene scene(41, random_placements(42, 3));
  sd_test::Random rnd(46);
  for(int trial = 0; trial < 2; ++trial) {
    SCOPED_TRACE("trial " + std::to_string(trial));
    const Mesh mesh = sd_test::transformed(scene.mesh, sd_test::trial_placement(rnd, trial, 2., 1000.));
    const auto np = SDP::random_seed(3);
    std::vector<sd_test::Symmetry> at_once, by_stages;
    SD::Detection_statistics all, last;
    SD::detect_symmetries<Par>(mesh, std::back_inserter(at_once), SDP::statistics(&all, np));
    const SD::Sample_set samples = SD::sample_surface<Par>(mesh, np);
    const SD::Transformation_cloud cloud = SD::pair_samples<Par>(samples, np);
    const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Par>(cloud, np);
    SD::extract_symmetries<Par>(mesh, samples, cloud, clusters, std::back_inserter(by_stages), SDP::statistics(&last, np));
    ASSERT_GE(at_once.size(), 3u);
    ASSERT_EQ(by_stages.size(), at_once.size());
    for(std::size_t k = 0; k < at_once.size(); ++k) {
      EXPECT_EQ(by_stages[k].matrix(), at_once[k].matrix());
      EXPECT_EQ(by_stages[k].region(), at_once[k].region());
      EXPECT_EQ(by_stages[k].votes(), at_once[k].votes());
    }
    EXPECT_EQ(last.tolerance, all.tolerance);
    EXPECT_EQ(last.kernel_size, all.kernel_size);
    EXPECT_EQ(last.clusters, all.clusters);
    EXPECT_EQ(last.normalization, all.normalization);
    // the orbits read the stage's statistics as they read the pipeline's
    std::vector<sd_test::Orbit> orbits_at_once, orbits_by_stages;
    SD::detect_orbits(at_once, std::back_inserter(orbits_at_once));
    SD::detect_orbits(by_stages, std::back_inserter(orbits_by_stages));
    EXPECT_EQ(orbits_by_stages.size(), orbits_at_once.size());
  }
  const std::vector<Point_with_normal> points = scan_of(scene.mesh);
  std::vector<sd_test::Point_symmetry> at_once, by_stages;
  SD::detect_symmetries<Par>(points, std::back_inserter(at_once), scan_maps);
  const SD::Sample_set samples = SD::sample_surface<Par>(points, scan_maps);
  const SD::Transformation_cloud cloud = SD::pair_samples<Par>(samples);
  SD::extract_symmetries<Par>(points, samples, cloud, SD::cluster_transformations<Par>(cloud),
                              std::back_inserter(by_stages), scan_maps);
  ASSERT_GE(at_once.size(), 3u);
  ASSERT_EQ(by_stages.size(), at_once.size());
  for(std::size_t k = 0; k < at_once.size(); ++k)
    EXPECT_EQ(by_stages[k].region(), at_once[k].region());
}

TEST(DetectSymmetries, TheToleranceParametersSetTheToleranceAndTheNoiseTest)
{
  // The tolerance is hypot(r s, f nu) for the ratio r, the scale s, the
  // factor f and the noise level nu, and the noise sets it when f nu > r s / 2,
  // which the group stage reads: each parameter has its effect, and the
  // true symmetries hold with each but the noise's term dropped under noise
  const Copies_scene scene(41, random_placements(42, 3));
  const Mesh noisy = sd_test::with_noise(scene.mesh, 0.5, 47);
  auto run = [&](const Mesh& mesh, const auto& np, const std::string& what, bool found_expected = true) {
    SCOPED_TRACE(what);
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(mesh, std::back_inserter(found), SDP::statistics(&stats, np));
    if(found_expected)
      expect_top_results_are(found, scene, Eigen::Matrix4d::Identity(), 0.01);
    EXPECT_GT(stats.scale, 0.);
    return stats;
  };
  const SD::Detection_statistics clean = run(scene.mesh, SDP::random_seed(1), "clean");
  EXPECT_NEAR(clean.tolerance, std::hypot(0.01 * clean.scale, 3. * clean.noise_level), 1e-12 * clean.scale);
  EXPECT_FALSE(clean.noise_sets_tolerance);
  const SD::Detection_statistics wider = run(scene.mesh, SDP::distance_tolerance_ratio(0.02, SDP::random_seed(1)), "ratio 0.02");
  EXPECT_NEAR(wider.tolerance, std::hypot(0.02 * wider.scale, 3. * wider.noise_level), 1e-12 * wider.scale);
  EXPECT_GT(wider.tolerance, 1.5 * clean.tolerance);

  const SD::Detection_statistics rough = run(noisy, SDP::random_seed(1), "half an edge of noise");
  EXPECT_TRUE(rough.noise_sets_tolerance);
  EXPECT_GT(rough.tolerance, 1.5 * clean.tolerance);
  const SD::Detection_statistics unweighted =
      run(noisy, SDP::noise_tolerance_factor(0., SDP::random_seed(1)), "half an edge of noise, factor 0", false);
  EXPECT_FALSE(unweighted.noise_sets_tolerance);
  EXPECT_NEAR(unweighted.tolerance, 0.01 * unweighted.scale, 1e-12 * unweighted.scale);

  const Mesh mesh = sd_test::torus(2, 1, 12, 6);
  std::vector<sd_test::Symmetry> found;
  for(double r : {0., -0.01, 1.5})
    sd_test::expect_precondition(
        [&] { SD::detect_symmetries(mesh, std::back_inserter(found), SDP::distance_tolerance_ratio(r)); },
        "detect_symmetries: distance_tolerance_ratio must be in (0, 1]");
  for(double f : {-1., 1000.})
    sd_test::expect_precondition(
        [&] { SD::detect_symmetries(mesh, std::back_inserter(found), SDP::noise_tolerance_factor(f)); },
        "detect_symmetries: noise_tolerance_factor must be in [0, 100]");
  EXPECT_TRUE(found.empty());
}

namespace {

// a blob placed by A and its image under T (reversed if T reverses
// orientation): one symmetry, T, from the first copy to the second
sd_test::Scene pair_scene(unsigned seed, const Eigen::Matrix4d& A, const Eigen::Matrix4d& T)
{
  const Mesh shape = sd_test::transformed(sd_test::blob(seed), A);
  Mesh image = sd_test::transformed(shape, T);
  if(T.topLeftCorner<3, 3>().determinant() < 0)
    CGAL::Polygon_mesh_processing::reverse_face_orientations(image);
  sd_test::Scene s;
  s.mesh = shape;
  s.mesh.join(image);
  s.add_truth(T, points_of(shape));
  return s;
}

Eigen::Matrix4d linear(const Eigen::Matrix3d& Q, const Eigen::Vector3d& t = Eigen::Vector3d::Zero())
{
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  T.topLeftCorner<3, 3>() = Q;
  T.topRightCorner<3, 1>() = t;
  return T;
}

} // namespace

TEST(DetectSymmetries, EveryKindOfSymmetryIsFoundAsItsKind)
{
  // Two copies of a blob, the second the first's image under a transformation
  // of each kind: it is found, as that kind, with the geometry of its kind
  // (plane, axis, angle, scale, translation, centre), as placed and under a
  // random similarity (conjugated)
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d Rz = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const Eigen::Matrix3d Mx = Eigen::Vector3d(-1, 1, 1).asDiagonal(), My = Eigen::Vector3d(1, -1, 1).asDiagonal(),
                        Mz = Eigen::Vector3d(1, 1, -1).asDiagonal();
  const Eigen::Matrix3d Ry = Eigen::AngleAxisd(M_PI / 3, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  struct Case { SD::Symmetry_kind kind; Eigen::Matrix4d placement, T; };
  const Eigen::Matrix4d at_origin = Eigen::Matrix4d::Identity();
  const std::vector<Case> cases = {
      {SD::Symmetry_kind::reflection, at_origin, linear(Mx, Eigen::Vector3d(4, 0, 0))},
      {SD::Symmetry_kind::rotation, at_origin, linear(Rz, Eigen::Vector3d(2, 2, 0) - Rz * Eigen::Vector3d(2, 2, 0))},
      {SD::Symmetry_kind::translation, at_origin, linear(I, Eigen::Vector3d(4, 0, 0))},
      {SD::Symmetry_kind::screw, at_origin, linear(Rx, Eigen::Vector3d(4, 0, 0))},
      {SD::Symmetry_kind::glide_reflection, at_origin, linear(My, Eigen::Vector3d(4, 0, 0))},
      {SD::Symmetry_kind::rotoreflection, sd_test::translation(Eigen::Vector3d(3, 0, 1)), linear(Mz * Rz)},
      {SD::Symmetry_kind::point_reflection, sd_test::translation(Eigen::Vector3d(2.5, 0.5, 0.3)), linear(-I)},
      {SD::Symmetry_kind::similarity, at_origin, linear(1.5 * Ry, Eigen::Vector3d(5, 0, 0))}};
  sd_test::Random rnd(48);
  for(const Case& c : cases) {
    const sd_test::Scene scene = pair_scene(49, c.placement, c.T);
    for(int trial = 0; trial < 2; ++trial) {
      SCOPED_TRACE(SD::to_string(c.kind) + ", trial " + std::to_string(trial));
      const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 1000.);
      const sd_test::Scene moved = scene.transformed_by(F);
      const auto found = detect(moved.mesh);
      const sd_test::Truth& truth = moved.truth.front();
      const double diag = diagonal(moved.mesh);
      const sd_test::Symmetry* match = nullptr;
      for(const sd_test::Symmetry& s : found)
        if(!match && point_error(s.matrix(), truth.matrix, truth.source) < 0.005 * diag)
          match = &s;
      ASSERT_NE(match, nullptr) << found.size() << " symmetries";
      EXPECT_EQ(match->kind(), c.kind);
      EXPECT_GT(match->area_ratio(), 0.25);
      const double w = std::cbrt(std::abs(F.topLeftCorner<3, 3>().determinant()));
      const Eigen::Matrix3d R = F.topLeftCorner<3, 3>() / w;
      auto image = [&](const Eigen::Vector3d& p) { return Eigen::Vector3d((F * p.homogeneous()).head<3>()); };
      switch(c.kind) {
      case SD::Symmetry_kind::reflection:
      case SD::Symmetry_kind::glide_reflection: {
        ASSERT_TRUE(match->plane());
        const Eigen::Vector3d n = R * (c.kind == SD::Symmetry_kind::reflection ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitY());
        EXPECT_GT(std::abs(sd_test::plane_normal(*match).dot(n)), 0.999);
        const Eigen::Vector3d on_plane = image(c.kind == SD::Symmetry_kind::reflection ? Eigen::Vector3d(2, 0, 0) : Eigen::Vector3d::Zero());
        EXPECT_LT(std::abs((sd_test::plane_point(*match) - on_plane).dot(n)), 0.005 * diag);
        const double slide = sd_test::eigen(match->translation()).norm();
        EXPECT_NEAR(slide, c.kind == SD::Symmetry_kind::reflection ? 0. : 4. * w, 0.01 * diag);
        break;
      }
      case SD::Symmetry_kind::rotation:
      case SD::Symmetry_kind::screw:
      case SD::Symmetry_kind::rotoreflection: {
        ASSERT_TRUE(match->axis());
        const Eigen::Vector3d d = R * (c.kind == SD::Symmetry_kind::screw ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ());
        EXPECT_GT(std::abs(sd_test::axis_direction(*match).dot(d)), 0.999);
        EXPECT_NEAR(match->angle(), M_PI / 2, 0.01);
        const Eigen::Vector3d on_axis = image(c.kind == SD::Symmetry_kind::rotation ? Eigen::Vector3d(2, 2, 0) : Eigen::Vector3d::Zero());
        const Eigen::Vector3d off = sd_test::axis_point(*match) - on_axis;
        EXPECT_LT((off - off.dot(d) * d).norm(), 0.005 * diag);
        if(c.kind == SD::Symmetry_kind::screw) {
          EXPECT_NEAR(std::abs(sd_test::eigen(match->translation()).dot(d)), 4. * w, 0.01 * diag);
        }
        break;
      }
      case SD::Symmetry_kind::translation: {
        const Eigen::Vector3d t = sd_test::eigen(match->translation()), v = w * R * Eigen::Vector3d(4, 0, 0);
        EXPECT_LT(std::min((t - v).norm(), (t + v).norm()), 0.005 * diag); // T or its inverse
        break;
      }
      case SD::Symmetry_kind::point_reflection:
        ASSERT_TRUE(match->center());
        EXPECT_LT((sd_test::eigen(*match->center()) - image(Eigen::Vector3d::Zero())).norm(), 0.005 * diag);
        break;
      default:
        EXPECT_NEAR(std::max(match->scale(), 1. / match->scale()), 1.5, 0.02);
        break;
      }
    }
  }
}

TEST(DetectSymmetries, EachParameterOfTheStagesHasItsEffect)
{
  // The parameters that no other test varies, on three rigid copies and a
  // mirror pair: each changes what it names
  const Copies_scene scene(41, random_placements(42, 3));
  auto run = [&](const Mesh& mesh, const auto& np) {
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(mesh, std::back_inserter(found), SDP::statistics(&stats, np));
    return std::make_pair(found, stats);
  };
  const auto plain = run(scene.mesh, SDP::random_seed(1));
  ASSERT_GE(plain.first.size(), 3u);
  // the most reported
  EXPECT_EQ(run(scene.mesh, SDP::maximum_number_of_symmetries(2, SDP::random_seed(1))).first.size(), 2u);
  // the smallest region kept: each copy is a third of the area
  for(const sd_test::Symmetry& s : run(scene.mesh, SDP::minimum_area_ratio(0.5, SDP::random_seed(1))).first)
    EXPECT_GE(s.area_ratio(), 0.5);
  // the curvature test of the pairing: fewer votes when tighter
  const auto tight = run(scene.mesh, SDP::curvature_tolerance(0.03, SDP::random_seed(1)));
  EXPECT_LT(tight.second.transformations, plain.second.transformations);
  EXPECT_EQ(tight.second.samples, plain.second.samples);
  // the flatness pruning of the sampling: fewer samples kept when higher
  EXPECT_LT(run(scene.mesh, SDP::flatness_threshold(1., SDP::random_seed(1))).second.samples, plain.second.samples);
  // the mirrored copy: a mirror pair's reflection, or none without it
  const sd_test::Scene mirror = sd_test::mirror_scene(43);
  auto reverses = [](const std::vector<sd_test::Symmetry>& found) {
    return std::count_if(found.begin(), found.end(),
                         [](const sd_test::Symmetry& s) { return s.matrix().topLeftCorner<3, 3>().determinant() < 0; });
  };
  EXPECT_GT(reverses(run(mirror.mesh, SDP::random_seed(1)).first), 0);
  EXPECT_EQ(reverses(run(mirror.mesh, SDP::reflections(false, SDP::random_seed(1))).first), 0);
  // the kernel of the results: another one than the points', the same transformations
  typedef CGAL::Simple_cartesian<double> Other;
  std::vector<SD::Symmetry<Other, Mesh::Face_index> > in_other;
  SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(in_other), SDP::geom_traits(Other()).random_seed(1));
  ASSERT_EQ(in_other.size(), plain.first.size());
  for(std::size_t k = 0; k < in_other.size(); ++k) {
    const Other::Aff_transformation_3 A = in_other[k].transformation();
    for(int i = 0; i < 3; ++i)
      for(int j = 0; j < 4; ++j)
        EXPECT_DOUBLE_EQ(A.m(i, j), plain.first[k].matrix()(i, j)) << "symmetry " << k;
    EXPECT_EQ(in_other[k].region(), plain.first[k].region());
  }
}

TEST(FindSymmetryGroup, TheGlobalAreaRatioIsTheSmallestRegionOfAnElement)
{
  // six copies of a ring of eight: the turn by 45 degrees maps five of them
  // onto others (83% of the area), its powers at least four (67%), so the
  // default 85% gives no group, and 60% gives C8 about the ring's axis
  sd_test::Random rnd(56);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(10.);
  const Mesh ring = sd_test::copies(sd_test::blob(57), sd_test::powers(sd_test::screw(axis, c, 2 * M_PI / 8, 0), 6,
                                                                        sd_test::rigid(rnd.rotation(), c + axis.unitOrthogonal() * 4.)));
  std::vector<sd_test::Symmetry> found;
  SD::Detection_statistics stats;
  SD::detect_symmetries<Par>(ring, std::back_inserter(found), SDP::statistics(&stats));
  std::vector<sd_test::Symmetry> given = found;
  EXPECT_EQ(SD::find_symmetry_group<Par>(ring, given, stats).name(), "C1");
  given = found;
  const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(ring, given, stats, SDP::global_area_ratio(0.6));
  EXPECT_EQ(group.name(), "C8");
  const Eigen::Vector3d off = sd_test::eigen(group.center()) - c;
  EXPECT_LT((off - off.dot(axis) * axis).norm(), 0.01 * diagonal(ring));
}

// three copies of a shape at scales 1, 1.15 and 1.3, randomly turned and placed
Copies_scene scaled_copies()
{
  std::vector<Eigen::Matrix4d> placements = random_placements(44, 3);
  for(int k = 0; k < 3; ++k)
    placements[k].topLeftCorner<3, 3>() *= 1. + 0.15 * k;
  return Copies_scene(41, placements);
}

TEST(DetectSymmetries, ScaledCopiesAreSimilaritiesUnderRandomSimilarities)
{
  // three copies at scales 1, 1.15 and 1.3, randomly turned and placed, as
  // is and under two random similarities: the three similarities between
  // them are the most voted, with the right scale (or its inverse) within 2%.
  const Copies_scene scene = scaled_copies();
  sd_test::Random rnd(45);
  for(int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 3., 100. * 12.);
    const auto found = detect(sd_test::transformed(scene.mesh, F));
    expect_top_results_are(found, scene, F, 0.005);
    expect_top_scales_are(found, scene, "trial " + std::to_string(trial));
  }
}

TEST(DetectSymmetries, CopiesUpToSixteenTimesApartInSizeAreSimilarities)
{
  // three copies of a blob at scales drawn log-uniformly in [1/4, 4] (ratios
  // up to 16), 16 apart, as is and under a random similarity: the three
  // similarities between them are the most voted (or composed), each with
  // its scale (or its inverse) within 2%
  sd_test::Random draw(77), rnd(78);
  for(int scene_id = 0; scene_id < 2; ++scene_id) {
    std::vector<Eigen::Matrix4d> placements = random_placements(44 + scene_id, 3);
    for(Eigen::Matrix4d& P : placements) {
      P.topLeftCorner<3, 3>() *= std::exp(draw.uniform(std::log(0.25), std::log(4.)));
      P.topRightCorner<3, 1>() *= 4.;
    }
    const Copies_scene scene(41 + scene_id, placements);
    for(int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100. * 12.);
      const auto found = detect(sd_test::transformed(scene.mesh, F), scene_id);
      expect_top_results_are(found, scene, F, 0.005);
      expect_top_scales_are(found, scene, "scene " + std::to_string(scene_id) + ", trial " + std::to_string(trial));
    }
  }
  // Two draws of the scratch runs that missed. Draw 16 (scales 2.56, 0.25
  // and 2.04): a copy of 0.6% of the area, whose two similarities (of 10.2
  // and 8.15) were missed, the copy being under minimum_area_ratio (its own
  // votes were not clustered, and its modes would have been rejected).
  // Draw 2 (scales 3.70, 0.31 and 0.27): nothing was found, the two small
  // copies having 56 and 29 samples for the large one's 1,617, until
  // sampling followed their triangles.
  struct Draw { int id, blob; const char* what; };
  for(const Draw& d : {Draw{16, 42, "a copy of 0.6% of the area"}, Draw{2, 43, "a copy 12 and 14 times the others"}}) {
    sd_test::Random small_draw(500 + d.id);
    std::vector<Eigen::Matrix4d> placements = random_placements(600 + d.id, 3);
    for(Eigen::Matrix4d& P : placements) {
      P.topLeftCorner<3, 3>() *= std::exp(small_draw.uniform(std::log(0.25), std::log(4.)));
      P.topRightCorner<3, 1>() *= 4.;
    }
    const Copies_scene scene(d.blob, placements);
    for(int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100. * 12.);
      const auto found = detect(sd_test::transformed(scene.mesh, F));
      expect_top_results_are(found, scene, F, 0.005);
      expect_top_scales_are(found, scene, std::string(d.what) + ", trial " + std::to_string(trial));
    }
  }
}

TEST(DetectSymmetries, SmallCopiesFarApartHaveNoRoughTurns)
{
  // three copies of a blob at scales 0.54, 0.44 and 0.57, 16 apart (draw 32
  // of the scales above): the input's tolerance is a quarter of a copy's
  // radius, and rough turns of one copy onto another passed it (48 results
  // for the 3 similarities). Judged at the copies' size, every result is one
  // of the 3, within 1% of the diagonal, as is and under a random similarity.
  sd_test::Random draw(532), rnd(79);
  std::vector<Eigen::Matrix4d> placements = random_placements(632, 3);
  for(Eigen::Matrix4d& P : placements) {
    P.topLeftCorner<3, 3>() *= std::exp(draw.uniform(std::log(0.25), std::log(4.)));
    P.topRightCorner<3, 1>() *= 4.;
  }
  const Copies_scene scene(43, placements);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100. * 12.);
    const auto found = detect(sd_test::transformed(scene.mesh, F));
    expect_top_results_are(found, scene, F, 0.005);
    const double diag = diagonal(sd_test::transformed(scene.mesh, F));
    for(const auto& s : found) {
      double best = 1e300;
      for(const auto& truth : scene.truth) {
        const Eigen::Matrix4d T = F * truth.first * F.inverse();
        std::vector<Eigen::Vector3d> source;
        for(const Eigen::Vector3d& p : truth.second)
          source.push_back((F * p.homogeneous()).head<3>());
        best = std::min({best, point_error(s.matrix(), T, source), point_error(s.matrix().inverse(), T, source)});
      }
      EXPECT_LT(best / diag, 0.01) << "trial " << trial << ", scale " << s.scale() << ", votes " << s.votes();
    }
  }
}

TEST(DetectSymmetries, PointSetOfThreeCopiesUnderRandomSimilarities)
{
  // the vertices of the three-copies scene with their normals: the same
  // three symmetries, regions of points
  const Copies_scene scene(41, random_placements(42, 3));
  sd_test::Random rnd(55);
  for(int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 3., 100. * 12.);
    const std::vector<Point_with_normal> points = scan_of(sd_test::transformed(scene.mesh, F));
    const std::vector<sd_test::Point_symmetry> found = detect_points(points);
    expect_top_results_are(found, scene, F, 0.005);
    for(std::size_t k = 0; k < 3 && k < found.size(); ++k) {
      EXPECT_NEAR(found[k].area_ratio(), 1. / 3., 0.03);
      for(std::size_t id : found[k].region())
        ASSERT_LT(id, points.size());
    }
  }
}

TEST(DetectSymmetries, PointSetOfSeparateCopiesWithEstimatedNormals)
{
  // the three copies' vertices without normals, as a scan of separate objects
  // gives them: normals estimated by jet fits and oriented per component.
  // CGAL::mst_orient_normals() alone orients part of one copy; here every
  // point is oriented, outward (as the mesh's normal there), and the three
  // symmetries are found, as is and under a random similarity.
  const Copies_scene scene(41, random_placements(42, 3));
  const auto& np = scan_maps;
  sd_test::Random rnd(57);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 3., 100. * 12.);
    const std::vector<Point_with_normal> scan = scan_of(sd_test::transformed(scene.mesh, F));
    std::map<sd_test::K::Point_3, sd_test::K::Vector_3> outward(scan.begin(), scan.end());
    std::vector<Point_with_normal> points = with_estimated_normals(sd_test::transformed(scene.mesh, F));
    std::vector<Point_with_normal> by_mst = points;
    EXPECT_LT(std::distance(by_mst.begin(), CGAL::mst_orient_normals(by_mst, 18, np)), std::ptrdiff_t(points.size() / 2));
    std::vector<Point_with_normal> in_sequence = points;
    ASSERT_TRUE(SD::orient_normals_per_component<Par>(points, 18, np) == points.end()) << "trial " << trial;
    ASSERT_TRUE(SD::orient_normals_per_component(in_sequence, 18, np) == in_sequence.end());
    ASSERT_TRUE(points == in_sequence) << "the result depends on the threads";
    // of the normals that the jet fits estimate within 60 degrees of the
    // mesh's (not at the blobs' poles, whose neighbourhoods are rows of
    // points), the outward ones
    std::size_t estimated = 0, agree = 0;
    for(const Point_with_normal& p : points) {
      const sd_test::K::Vector_3 n = outward.at(p.first);
      const double c = p.second * n / std::sqrt(n.squared_length());
      estimated += std::abs(c) >= 0.5;
      agree += c >= 0.5;
    }
    EXPECT_GT(estimated, 0.95 * points.size()) << "trial " << trial;
    EXPECT_GT(agree, 0.99 * estimated) << "trial " << trial;
    const std::vector<sd_test::Point_symmetry> found = detect_points(points);
    expect_top_results_are(found, scene, F, 0.005);
  }
}

TEST(DetectSymmetries, OrientingNormalsCountsCopiesOfAPointOnce)
{
  // a torus scan, and the same with 100,000 copies of one of its points
  // (with the normal of that point, either way): the scan's points are
  // oriented as without the copies, and each copy as its point
  const std::vector<Point_with_normal> scan = with_estimated_normals(sd_test::torus(2, 1, 48, 24));
  std::vector<Point_with_normal> alone = scan, with_copies = scan;
  ASSERT_TRUE(SD::orient_normals_per_component<Par>(alone, 18, scan_maps) == alone.end());
  for(int k = 0; k < 100000; ++k)
    with_copies.emplace_back(scan[5].first, k % 2 == 0 ? scan[5].second : -scan[5].second);
  ASSERT_TRUE(SD::orient_normals_per_component<Par>(with_copies, 18, scan_maps) == with_copies.end());
  for(std::size_t i = 0; i < scan.size(); ++i)
    ASSERT_TRUE(with_copies[i] == alone[i]) << "point " << i;
  for(std::size_t i = scan.size(); i < with_copies.size(); ++i)
    ASSERT_TRUE(with_copies[i] == alone[5]) << "copy " << i;
}

TEST(DetectSymmetries, PointSetNeedsValidNormals)
{
  typedef std::pair<sd_test::K::Point_3, sd_test::K::Vector_3> Point_with_normal;
  std::vector<Point_with_normal> points;
  const auto np = SDP::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  std::vector<sd_test::Point_symmetry> found;
  const auto detect = [&] { SD::detect_symmetries(points, std::back_inserter(found), np); };
  sd_test::expect_precondition(detect, "sample_surface: the point set is empty");
  for(int k = 0; k < 100; ++k)
    points.emplace_back(sd_test::K::Point_3(k, k % 7, k % 3), sd_test::K::Vector_3(0, 0, k % 2));
  sd_test::expect_precondition(detect, "sample_surface: a point has a zero normal");
  points.assign(100, Point_with_normal(sd_test::K::Point_3(1, 2, 3), sd_test::K::Vector_3(0, 0, 1)));
  sd_test::expect_precondition(detect, "sample_surface: the points span no area");
}

TEST(DetectSymmetries, RejectsParametersOutOfRange)
{
  // before any work: the parameters of the detection and of the group stage
  const Mesh mesh = sd_test::torus(2, 1, 12, 6);
  std::vector<sd_test::Symmetry> found;
  for(double ratio : {-0.1, 1.5, std::nan("")})
    sd_test::expect_precondition(
        [&] { SD::detect_symmetries(mesh, std::back_inserter(found), SDP::minimum_area_ratio(ratio)); },
        "detect_symmetries: minimum_area_ratio must be in [0, 1]");
  EXPECT_TRUE(found.empty());
  SD::Detection_statistics stats;
  stats.tolerance = 0.01;
  for(double ratio : {0., 1.5})
    sd_test::expect_precondition([&] { SD::find_symmetry_group(mesh, found, stats, SDP::global_area_ratio(ratio)); },
                                 "find_symmetry_group: global_area_ratio must be in (0, 1]");
  std::vector<sd_test::Symmetry> one(1);
  sd_test::expect_precondition([&] { SD::find_symmetry_group(mesh, one, SD::Detection_statistics()); },
                               "find_symmetry_group: the statistics of detect_symmetries() are needed");
}

TEST(DetectSymmetries, MirrorPairIsOneReflection)
{
  sd_test::Random rnd(46);
  for(int trial = 0; trial < 3; ++trial) {
    const Eigen::Vector3d n = rnd.unit_vector();
    const double d = 1.8 + trial;
    Eigen::Matrix4d reflection = Eigen::Matrix4d::Identity();
    reflection.topLeftCorner<3, 3>() -= 2. * n * n.transpose();
    reflection.topRightCorner<3, 1>() = 2. * d * n;
    const Mesh blob = sd_test::transformed(sd_test::blob(47 + trial), sd_test::rigid(rnd.rotation(), Eigen::Vector3d::Zero()));
    Mesh mirrored = sd_test::transformed(blob, reflection);
    CGAL::Polygon_mesh_processing::reverse_face_orientations(mirrored);
    Mesh scene = blob;
    scene.join(mirrored);
    const auto found = detect(scene);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found[0].kind(), SD::Symmetry_kind::reflection);
    EXPECT_GT(std::abs(sd_test::plane_normal(found[0]).dot(n)), std::cos(M_PI / 180.)) << "trial " << trial;
    EXPECT_NEAR(std::abs(sd_test::plane_point(found[0]).dot(n)), d, 0.01 * diagonal(scene));
    EXPECT_GT(found[0].area_ratio(), 0.9);
  }
}

TEST(DetectSymmetries, MirrorPlaneNormalToTheLeastPrincipalAxisIsTheTopResult)
{
  // Its mirror plane is the plane of the reference reflection, so its
  // mirrored votes are near the identity: they were dropped as trivial, and
  // the plane came out with the votes at the mode's edge (this shape: 185;
  // now 1,407).
  sd_test::Random rnd(50);
  const Mesh shape = sd_test::bilateral_blob(51);
  for(int trial = 0; trial < 3; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    const Eigen::Matrix3d R = F.topLeftCorner<3, 3>() / std::cbrt(F.topLeftCorner<3, 3>().determinant());
    const Mesh moved = sd_test::transformed(shape, F);
    const auto found = detect(moved);
    ASSERT_FALSE(found.empty());
    EXPECT_EQ(found[0].kind(), SD::Symmetry_kind::reflection) << "trial " << trial;
    EXPECT_GT(std::abs(sd_test::plane_normal(found[0]).dot(R * Eigen::Vector3d::UnitZ())), std::cos(M_PI / 180.)) << "trial " << trial;
    EXPECT_LT(std::abs((sd_test::plane_point(found[0]) - F.topRightCorner<3, 1>()).dot(R * Eigen::Vector3d::UnitZ())),
              0.01 * diagonal(moved));
    EXPECT_GT(found[0].area_ratio(), 0.95);
    EXPECT_GE(found[0].votes(), 400u) << "trial " << trial;
  }
}

TEST(DetectSymmetries, RingOfEightCopiesGivesTheFourRotations)
{
  // 8 copies about an axis through c: rotations by k 45 degrees, k = 1..4
  // (k and 8 - k are inverses).
  sd_test::Random rnd(48);
  const Eigen::Vector3d axis = rnd.unit_vector(), c = rnd.in_ball(10.);
  const Eigen::Matrix4d base = sd_test::rigid(rnd.rotation(), c + axis.unitOrthogonal() * 4.);
  std::vector<Eigen::Matrix4d> placements;
  for(int k = 0; k < 8; ++k) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(k * M_PI / 4, axis).toRotationMatrix();
    placements.push_back(sd_test::rigid(R, c - R * c) * base);
  }
  const Copies_scene scene(49, placements);
  const auto found = detect(scene.mesh);
  ASSERT_GE(found.size(), 4u);
  for(int k = 1; k <= 4; ++k) {
    bool seen = false;
    for(std::size_t m = 0; m < std::min<std::size_t>(found.size(), 8); ++m)
      seen |= found[m].kind() == SD::Symmetry_kind::rotation && std::abs(found[m].angle() - k * M_PI / 4) < M_PI / 180. &&
              std::abs(sd_test::axis_direction(found[m]).dot(axis)) > std::cos(M_PI / 180.);
    EXPECT_TRUE(seen) << "rotation by " << 45 * k << " degrees";
  }
}

TEST(DetectSymmetries, NecklaceOfThirtyTwoLinksListsItsPairsUnderASimilarity)
{
  // 496 distinct symmetries, about 7 true votes each among 300,000: the
  // voted ones span the links, their products through the shared links give
  // the rest (no fixed number of modes), and a link that no voted one
  // reaches gets its own votes clustered. With two kinds of links
  // alternating, 2 x 120 symmetries, and no product across kinds.
  sd_test::Random rnd(9);
  for(int trial = 0; trial < 3; ++trial) {
    const int kinds = trial < 2 ? 1 : 2;
    const sd_test::Scene clean = sd_test::necklace_scene(7, 32, kinds);
    ASSERT_EQ(clean.truth.size(), kinds == 1 ? 496u : 240u);
    const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                         : sd_test::random_similarity(rnd, trial == 1 ? 30. : 0.05, 100.);
    const sd_test::Scene scene = clean.transformed_by(F);
    const std::vector<sd_test::Symmetry> found = detect(scene.mesh, 1);
    const sd_test::Score score = sd_test::score(matrices_of(found), scene);
    EXPECT_GE(score.recall(), 0.9) << "trial " << trial << ": " << score.found << " of " << score.truths;
    EXPECT_GE(score.precision(), 0.95) << "trial " << trial;
    std::size_t composed = 0;
    for(const sd_test::Symmetry& s : found)
      composed += s.is_composed() ? 1 : 0;
    EXPECT_GT(composed, found.size() / 2) << "trial " << trial;
  }
}

// Fraction of the vertices of m that T maps within 1e-3 of the diagonal of
// the surface: a brute-force check of a symmetry, independent of the package.
double fraction_mapped(const Mesh& m, const Eigen::Matrix4d& T)
{
  typedef CGAL::AABB_tree<CGAL::AABB_traits<sd_test::K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;
  const Tree tree(faces(m).first, faces(m).second, m);
  std::size_t ok = 0;
  const std::vector<Eigen::Vector3d> points = points_of(m);
  for(const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d q = (T * p.homogeneous()).head<3>();
    ok += tree.squared_distance(sd_test::K::Point_3(q.x(), q.y(), q.z())) < std::pow(1e-3 * diagonal(m), 2) ? 1 : 0;
  }
  return double(ok) / points.size();
}

TEST(DetectSymmetries, RealGearFromCgalDataSet)
{
  // CGAL's pinion.off, a spur gear with 10 teeth. Its axis is the principal
  // axis of the vertices with the distinct eigenvalue; verified here by brute
  // force, not by the package: the rotation by 36 degrees about it maps every
  // vertex onto the surface, the rotation by 18 degrees does not. Every
  // global rotation or reflection reported is checked the same way.
  const std::string path = std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/pinion.off";
  Mesh gear;
  ASSERT_TRUE(CGAL::IO::read_polygon_mesh(path, gear)) << "missing " << path << ": install libcgal-demo and re-run cmake";
  const std::vector<Eigen::Vector3d> points = points_of(gear);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for(const Eigen::Vector3d& p : points)
    c += p / points.size();
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(const Eigen::Vector3d& p : points)
    covariance += (p - c) * (p - c).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(covariance);
  const Eigen::Vector3d axis = eigen.eigenvectors().col(2); // the two others are equal
  ASSERT_GT(eigen.eigenvalues()[2], 1.2 * eigen.eigenvalues()[1]);
  auto about_axis = [&](double angle) {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    return sd_test::rigid(R, c - R * c);
  };
  ASSERT_EQ(fraction_mapped(gear, about_axis(M_PI / 5)), 1.);
  ASSERT_LT(fraction_mapped(gear, about_axis(M_PI / 10)), 0.5);

  sd_test::Random rnd(57);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                         : sd_test::random_similarity(rnd, 30., 100.);
    const Eigen::Vector3d a = (F.topLeftCorner<3, 3>() * axis).normalized(), o = (F * c.homogeneous()).head<3>();
    const Mesh moved = sd_test::transformed(gear, F);
    const double diag = diagonal(moved);
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(moved, std::back_inserter(found), SDP::statistics(&stats));
    bool rotation = false;
    std::size_t global = 0;
    for(const sd_test::Symmetry& s : found) {
      rotation |= s.kind() == SD::Symmetry_kind::rotation && std::abs(s.angle() - M_PI / 5) < M_PI / 360 &&
                  std::abs(sd_test::axis_direction(s).dot(a)) > std::cos(M_PI / 180) &&
                  (sd_test::axis_point(s) - o).cross(a).norm() < 0.01 * diag && s.area_ratio() > 0.95;
      if((s.kind() == SD::Symmetry_kind::rotation || s.kind() == SD::Symmetry_kind::reflection) && s.area_ratio() > 0.95) {
        ++global;
        EXPECT_GT(fraction_mapped(moved, s.matrix()), 0.95) << SD::to_string(s.kind()) << ", trial " << trial;
      }
    }
    EXPECT_TRUE(rotation) << "rotation by 36 degrees, trial " << trial;
    EXPECT_GE(global, 10u) << "trial " << trial;
    std::vector<sd_test::Orbit> orbits;
    SD::detect_orbits(found, std::back_inserter(orbits));
    bool order10 = false;
    for(const sd_test::Orbit& orbit : orbits)
      order10 |= orbit.kind() == SD::Orbit_kind::rotational && !orbit.is_continuous() && orbit.order() == 10 &&
                 std::abs(sd_test::axis_direction(orbit).dot(a)) > std::cos(M_PI / 180);
    EXPECT_TRUE(order10) << "rotational orbit of order 10, trial " << trial;
    // the group closes what the votes found: 10 rotations, 10 two-fold axes,
    // 11 mirror planes, the inversion and the rotoreflections
    const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(moved, found, stats);
    EXPECT_EQ(group.name(), "D10h") << "trial " << trial;
    EXPECT_EQ(group.order(), 40u) << "trial " << trial;
    for(const sd_test::Symmetry_group::Element& e : group.elements())
      EXPECT_GT(fraction_mapped(moved, e.matrix()), 0.95) << SD::to_string(found[e.symmetry()].kind()) << ", trial " << trial;
  }
}

TEST(DetectSymmetries, AsymmetricShapeHasNoLargeSymmetry)
{
  // dense bumps: no bare piece of sphere is left to be partially symmetric
  for(unsigned seed : {50u, 51u}) {
    const auto found = detect(sd_test::blob(seed, 160, 80, 80));
    for(const sd_test::Symmetry& s : found)
      EXPECT_LT(s.area_ratio(), 0.2) << SD::to_string(s.kind()) << " votes " << s.votes();
  }
}

// n points uniform in the unit cube, each with a random unit normal
std::vector<Point_with_normal> scattered_points(std::size_t n, unsigned seed)
{
  sd_test::Random rnd(seed);
  std::vector<Point_with_normal> points;
  for(std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3d normal = rnd.unit_vector();
    const double x = rnd.uniform(), y = rnd.uniform(), z = rnd.uniform();
    points.emplace_back(sd_test::K::Point_3(x, y, z), sd_test::K::Vector_3(normal.x(), normal.y(), normal.z()));
  }
  return points;
}

TEST(DetectSymmetries, PointsScatteredInAVolumeShowNoNoiseAndNoSymmetry)
{
  // Points filling a volume are no surface: their fits' residuals grow with
  // the neighbourhood (like its radius), which is no noise. The fixed test
  // (noise if a residual grows by less than a quarter over a doubling) sat on
  // a volume's growth, 2^(1/3): seed 5 of 3000 points and seed 20 of 5000 got
  // a noise level of 7-8% of the scale, a tolerance of a point spacing, and
  // partial similarities everywhere (10k points of the worst-case benchmark:
  // 24 of them). Every draw now has none, as is and under a similarity.
  for(std::size_t n : {3000u, 5000u})
    for(unsigned seed = 1; seed <= 24; ++seed) {
      const SD::Sample_set samples = SD::sample_surface<Par>(scattered_points(n, seed), scan_maps);
      EXPECT_EQ(samples.noise.level, 0.) << n << " points, seed " << seed;
    }
  sd_test::Random rnd(58);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 3., 100.);
    std::vector<Point_with_normal> points = scattered_points(3000, 5);
    for(Point_with_normal& p : points) {
      const Eigen::Vector4d x = F * Eigen::Vector4d(p.first.x(), p.first.y(), p.first.z(), 1.);
      const Eigen::Vector3d n =
          (F.topLeftCorner<3, 3>() * Eigen::Vector3d(p.second.x(), p.second.y(), p.second.z())).normalized();
      p = Point_with_normal(sd_test::K::Point_3(x.x(), x.y(), x.z()), sd_test::K::Vector_3(n.x(), n.y(), n.z()));
    }
    EXPECT_TRUE(detect_points(points).empty()) << "trial " << trial;
  }
}

// The elements of an SVG (XML) tree named `name` whose attribute `class` is
// `cls` (any class if empty), at any depth.
void collect_svg(const boost::property_tree::ptree& tree, const std::string& name, const std::string& cls,
                 std::vector<const boost::property_tree::ptree*>& out)
{
  for(const auto& child : tree) {
    if(child.first == name && (cls.empty() || child.second.get<std::string>("<xmlattr>.class", "") == cls))
      out.push_back(&child.second);
    collect_svg(child.second, name, cls, out);
  }
}

std::size_t count_svg(const boost::property_tree::ptree& tree, const std::string& name)
{
  std::vector<const boost::property_tree::ptree*> found;
  collect_svg(tree, name, "", found);
  return found.size();
}

// The report of `symmetries` parses as XML and holds, for each symmetry in
// order, one group of its colour with its legend line and its votes (a
// detected symmetry's votes are in the cloud) and, for each symmetry with a
// plane or an axis, that plane's polygon or that axis's segment in a view.
template <class Symmetry>
void expect_report_of(const std::string& svg, const std::vector<Symmetry>& symmetries)
{
  boost::property_tree::ptree tree;
  std::istringstream is(svg);
  ASSERT_NO_THROW(boost::property_tree::read_xml(is, tree));
  std::vector<const boost::property_tree::ptree*> groups;
  collect_svg(tree, "g", "symmetry", groups);
  ASSERT_EQ(groups.size(), symmetries.size());
  for(std::size_t k = 0; k < groups.size(); ++k) {
    const boost::property_tree::ptree& g = *groups[k];
    EXPECT_EQ(g.get<std::string>("<xmlattr>.id"), "symmetry-" + std::to_string(k));
    const CGAL::IO::Color c = SD::internal::region_color(k, false);
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%02x%02x%02x", c.red(), c.green(), c.blue());
    EXPECT_EQ(g.get<std::string>("<xmlattr>.fill"), hex);
    EXPECT_EQ(count_svg(g, "text"), 1u) << k;
    if(!symmetries[k].is_composed()) {
      EXPECT_GT(count_svg(g, "circle"), 0u) << "no votes drawn for symmetry " << k;
    }
    if(symmetries[k].plane()) {
      EXPECT_GE(count_svg(g, "polygon"), 1u) << k;
    }
    if(symmetries[k].axis()) {
      EXPECT_GE(count_svg(g, "line"), 1u) << k;
    }
  }
  // the three views and the cluster curve
  EXPECT_GE(count_svg(tree, "clipPath"), 3u);
  EXPECT_EQ(count_svg(tree, "polyline"), 1u);
}

TEST(WriteReportSVG, PlanesCutTheBoxInConvexPolygonsInOrder)
{
  // a mirror plane is drawn as its cut with a box: a square across it, a
  // hexagon through its centre normal to a diagonal, nothing where it only
  // touches a corner (cut three times at one point, whose order around
  // itself was undefined)
  const Eigen::Vector3d lo(-1, -1, -1), hi(1, 1, 1), c(0, 0, 0);
  auto convex_in_order = [](const std::vector<Eigen::Vector3d>& p, const Eigen::Vector3d& n) {
    for(std::size_t i = 0; i < p.size(); ++i) {
      const Eigen::Vector3d a = p[i], b = p[(i + 1) % p.size()], d = p[(i + 2) % p.size()];
      if((b - a).cross(d - b).dot(n) <= 1e-12)
        return false;
    }
    return true;
  };
  EXPECT_EQ(SD::internal::plane_in_box(c, Eigen::Vector3d::UnitZ(), lo, hi).size(), 4u);
  const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 1, 1).normalized();
  const auto hexagon = SD::internal::plane_in_box(c, diagonal, lo, hi);
  EXPECT_EQ(hexagon.size(), 6u);
  EXPECT_TRUE(convex_in_order(hexagon, diagonal) || convex_in_order(hexagon, -diagonal));
  EXPECT_TRUE(SD::internal::plane_in_box(lo, diagonal, lo, hi).empty());
  EXPECT_TRUE(SD::internal::plane_in_box(hi, diagonal, lo, hi).empty());
}

TEST(WriteReportSVG, ThreeCopiesAsMeshAndAsPointSet)
{
  // the stages on the three copies (a mesh, then its vertices with normals):
  // the report has a group for each of the three symmetries
  const Copies_scene scene(41, random_placements(42, 3));
  {
    const SD::Sample_set samples = SD::sample_surface<Par>(scene.mesh);
    const SD::Transformation_cloud cloud = SD::pair_samples<Par>(samples);
    const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Par>(cloud);
    std::vector<sd_test::Symmetry> found;
    SD::extract_symmetries<Par>(scene.mesh, samples, cloud, clusters, std::back_inserter(found));
    ASSERT_GE(found.size(), 3u);
    std::ostringstream os;
    ASSERT_TRUE(SD::write_report_SVG(os, scene.mesh, found, cloud, clusters));
    expect_report_of(os.str(), found);
    // the views draw at most 8,000 triangles each (the 48k of the scene decimated)
    boost::property_tree::ptree tree;
    std::istringstream is(os.str());
    boost::property_tree::read_xml(is, tree);
    EXPECT_GT(count_svg(tree, "polygon"), 3000u);
    EXPECT_LT(count_svg(tree, "polygon"), 3 * 8000u + 100);
  }
  const std::vector<Point_with_normal> points = scan_of(scene.mesh);
  const SD::Sample_set samples = SD::sample_surface<Par>(points, scan_maps);
  const SD::Transformation_cloud cloud = SD::pair_samples<Par>(samples);
  const std::vector<SD::Cluster> clusters = SD::cluster_transformations<Par>(cloud);
  std::vector<sd_test::Point_symmetry> found;
  SD::extract_symmetries<Par>(points, samples, cloud, clusters, std::back_inserter(found), scan_maps);
  ASSERT_GE(found.size(), 3u);
  std::ostringstream os;
  ASSERT_TRUE(SD::write_report_SVG(os, points, found, cloud, clusters, scan_maps));
  expect_report_of(os.str(), found);
}

TEST(DetectSymmetries, DeterministicForSeedAndThreads)
{
  const Copies_scene scene(52, random_placements(53, 3));
  std::vector<sd_test::Symmetry> a, b, c;
  SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(a), SDP::random_seed(7));
  SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(b), SDP::random_seed(7));
  SD::detect_symmetries<CGAL::Sequential_tag>(scene.mesh, std::back_inserter(c), SDP::random_seed(7));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_EQ(a.size(), c.size());
  for(std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].matrix(), b[k].matrix());
    EXPECT_EQ(a[k].matrix(), c[k].matrix());
    EXPECT_EQ(a[k].region(), c[k].region());
  }
}

// The callback is asked from inside the stages' parallel loops (pairing
// takes long enough on any machine to be asked within it), one thread at a
// time, with fractions that never decrease, up to 1; refusing at any of its
// calls, from the first to the last, ends the run with nothing written, and
// it is not asked again.
TEST(DetectSymmetries, CallbackIsAskedInsideTheStagesAndCancelsAtAnyCall)
{
  const Copies_scene scene(54, random_placements(55, 3));
  std::vector<double> reported;
  std::atomic<int> inside{0};
  bool overlapped = false;
  const std::size_t never = std::numeric_limits<std::size_t>::max();
  auto run = [&](std::size_t refuse_at, std::size_t& calls_after) {
    reported.clear();
    calls_after = 0;
    std::vector<sd_test::Symmetry> out;
    SD::detect_symmetries<Par>(scene.mesh, std::back_inserter(out), SDP::callback(std::function<bool(double)>([&](double x) {
      overlapped = overlapped || inside.fetch_add(1) != 0;
      reported.push_back(x);
      calls_after += reported.size() > refuse_at + 1;
      inside.fetch_sub(1);
      // (a cancelled run may be asked fewer times than the full one: it is
      // refused at its end if not before)
      return refuse_at == never || (reported.size() <= refuse_at && x < 1.);
    })));
    return out;
  };
  std::size_t after = 0;
  const std::vector<sd_test::Symmetry> all = run(never, after);
  ASSERT_FALSE(all.empty());
  const std::vector<double> full = reported;
  EXPECT_FALSE(overlapped);
  ASSERT_GE(full.size(), 4u);
  EXPECT_EQ(full.back(), 1.);
  EXPECT_TRUE(std::is_sorted(full.begin(), full.end()));
  EXPECT_TRUE(std::any_of(full.begin(), full.end(), [](double x) { return x > 0.2 && x < 0.5; }))
      << "no call from inside the pairing stage";
  // A cancelled run writes the symmetries extracted until then (none before
  // the extraction, at 70% of the progress), each one of the full run's:
  // it maps the corners of the scene's box where that one does
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(scene.mesh);
  const double diag = diagonal(scene.mesh);
  auto near = [&](const Eigen::Matrix4d& A, const Eigen::Matrix4d& B) {
    double worst = 0;
    for(int c = 0; c < 8; ++c) {
      const Eigen::Vector4d p(c & 1 ? box.xmax() : box.xmin(), c & 2 ? box.ymax() : box.ymin(),
                              c & 4 ? box.zmax() : box.zmin(), 1.);
      worst = std::max(worst, ((A - B) * p).norm());
    }
    return worst < 0.005 * diag;
  };
  for(std::size_t k : {std::size_t(0), full.size() / 4, full.size() / 2, 3 * full.size() / 4, full.size() - 1}) {
    const std::vector<sd_test::Symmetry> part = run(k, after);
    const double refused_at = reported[std::min(k, reported.size() - 1)];
    EXPECT_EQ(after, 0u) << "asked again after refusing at call " << k;
    if(refused_at < 0.7) {
      EXPECT_TRUE(part.empty()) << "refused at call " << k << " of " << full.size() << ", at " << refused_at;
    }
    EXPECT_LE(part.size(), all.size());
    for(const sd_test::Symmetry& s : part) {
      EXPECT_TRUE(std::any_of(all.begin(), all.end(), [&](const sd_test::Symmetry& t) {
        return near(s.matrix(), t.matrix()) || near(s.matrix(), t.matrix().inverse());
      })) << "refused at " << refused_at << ": a symmetry the full run does not have";
    }
  }
}

// ---- noise ------------------------------------------------------------------

namespace {

// The placements of the noisy scenes, as trials of sd_test::trial_placement()
// (0 the input as is, then random similarities): one random similarity,
// each scene's noise levels under different ones (the as-is trial and a
// second similarity made these tests two thirds of the suite's time, and
// the suite CI's), or all three if the environment sets
// SYMMETRY_DETECTION_ALL_PLACEMENTS.
std::vector<int> noise_trials()
{
  if(std::getenv("SYMMETRY_DETECTION_ALL_PLACEMENTS") != nullptr)
    return {0, 1, 2};
  return {1};
}

// The scene with Gaussian vertex noise of `edges` mean edge lengths in the
// placements above (random similarities: scales 1e-2 to 1e2): the recall
// of the true symmetries within 1% of the diagonal must reach `recall` each
// time, and the most-voted results must be true ones (precision over the
// top |truth|).
void expect_recall_under_noise(const sd_test::Scene& clean, double edges, double recall, unsigned seed,
                               double precision = 0.7)
{
  const sd_test::Scene noisy = clean.with_noise(edges, seed);
  sd_test::Random rnd(seed);
  for(int trial : noise_trials()) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    const sd_test::Scene scene = noisy.transformed_by(F);
    const sd_test::Score score = sd_test::score(matrices_of(detect(scene.mesh)), scene);
    EXPECT_GE(score.recall(), recall) << edges << " edges of noise, trial " << trial << ": " << score.found << " of "
                                      << score.truths;
    EXPECT_GE(score.precision(), precision) << edges << " edges of noise, trial " << trial;
  }
}

} // namespace

TEST(DetectSymmetriesUnderNoise, ThreeRigidCopies)
{
  const sd_test::Scene scene = sd_test::copies_scene(sd_test::blob(41), random_placements(42, 3));
  expect_recall_under_noise(scene, 0.25, 0.9, 101);
  expect_recall_under_noise(scene, 0.5, 0.9, 102);
  expect_recall_under_noise(scene, 1., 0.7, 103);
}

TEST(DetectSymmetriesUnderNoise, RingOfEight)
{
  const sd_test::Scene scene = sd_test::ring_scene(48, 8);
  expect_recall_under_noise(scene, 0.25, 0.9, 104);
  expect_recall_under_noise(scene, 0.5, 0.9, 105);
  expect_recall_under_noise(scene, 1., 0.7, 106);
}

TEST(DetectSymmetriesUnderNoise, MirrorPair)
{
  const sd_test::Scene scene = sd_test::mirror_scene(46);
  expect_recall_under_noise(scene, 0.25, 0.9, 107);
  expect_recall_under_noise(scene, 0.5, 0.9, 108);
  expect_recall_under_noise(scene, 1., 0.7, 109);
}

TEST(DetectSymmetriesUnderNoise, GearAtAQuarterEdge)
{
  // 18 teeth a few edges wide: the fits of face samples see teeth, not
  // noise, and only the vertices' fits measure it (without them: no rotation
  // found). At least 7 of its 9 distinct rotations, below the 0.9 asked of
  // the other scenes.
  expect_recall_under_noise(sd_test::gear_scene(18), 0.25, 7. / 9. - 1e-9, 7);
}

TEST(DetectSymmetriesUnderNoise, GearAtHalfAndOneEdge)
{
  // Refined and measured on the denoised surface, the rotations keep their
  // axis (before: 0 of 9 at 1 edge, the axes tilted by up to 8 degrees). On
  // the clean gear, its saw teeth break its mirror planes by at most 0.9
  // edge, less than the noise: the reflections that then hold are not
  // counted as true, hence the low precision asked.
  const sd_test::Scene gear = sd_test::gear_scene(18);
  expect_recall_under_noise(gear, 0.5, 6. / 9. - 1e-9, 8, 0.3);
  expect_recall_under_noise(gear, 1., 4. / 9. - 1e-9, 9, 0.2);
}

namespace {

// The point groups of the scene with `edges` mean edge lengths of noise in
// the placements of noise_trials(), each with its similarity and scene,
// and the symmetries once the group is found.
struct Group_under_noise
{
  sd_test::Symmetry_group group;
  Eigen::Matrix4d placement;
  sd_test::Scene scene;
  std::vector<sd_test::Symmetry> symmetries;
};

std::vector<Group_under_noise> groups_under_noise(const sd_test::Scene& clean, double edges, unsigned seed)
{
  const sd_test::Scene noisy = clean.with_noise(edges, seed);
  sd_test::Random rnd(seed);
  std::vector<Group_under_noise> out;
  for(int trial : noise_trials()) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    Group_under_noise result{sd_test::Symmetry_group(), F, noisy.transformed_by(F), {}};
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(result.scene.mesh, std::back_inserter(result.symmetries), SDP::statistics(&stats));
    result.group = SD::find_symmetry_group<Par>(result.scene.mesh, result.symmetries, stats);
    out.push_back(std::move(result));
  }
  return out;
}

// whether any of the symmetries is a screw or a glide reflection
bool has_slides(const std::vector<sd_test::Symmetry>& symmetries)
{
  for(const sd_test::Symmetry& s : symmetries)
    if(s.kind() == SD::Symmetry_kind::screw || s.kind() == SD::Symmetry_kind::glide_reflection)
      return true;
  return false;
}

} // namespace

TEST(DetectSymmetriesUnderNoise, GroupsOfRingAndGearHoldOnlyTheirElements)
{
  // A ring of 8 asymmetric blobs is C8. Clean, it was C8v: the group's
  // probes, a face every stride, fell on 9 of the 288 triangles of each
  // row of the blobs, where mirrors mapped 85% of them and 61% of the
  // surface. Under noise that sets the tolerance, the group holds its
  // elements to the detection's noise floor: it was C8v, its mirrors
  // mapping 78% at 5.5 times the rotations' RMS error.
  for(double edges : {0., 0.5})
    for(const Group_under_noise& result : groups_under_noise(sd_test::ring_scene(48, 8), edges, 105))
      EXPECT_EQ(result.group.name(), "C8") << edges << " edges";
  // A mirror pair is Cs, with no slide: at one edge it was C2v, beside a
  // glide reflection, its mirror read at the origin (far away) and not at
  // its region, which the group then took for another element.
  for(const Group_under_noise& result : groups_under_noise(sd_test::mirror_scene(46), 1., 3)) {
    EXPECT_EQ(result.group.name(), "Cs");
    EXPECT_FALSE(has_slides(result.symmetries));
  }
  {
    // the probes follow `random_seed`; the group does not depend on it
    const Mesh ring = sd_test::ring_scene(48, 8).mesh;
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(ring, std::back_inserter(found), SDP::statistics(&stats));
    for(unsigned seed : {1u, 2u}) {
      std::vector<sd_test::Symmetry> symmetries = found;
      EXPECT_EQ(SD::find_symmetry_group<Par>(ring, symmetries, stats, CGAL::parameters::random_seed(seed)).name(), "C8")
          << "seed " << seed;
    }
  }
  // The egg-shaped gear has its 17 turns and no element that reverses its
  // axis (before: D18h at half an edge, its equator a mirror at 2.8 times
  // the floor, and Dinfh at one edge). The mirrors through its axis that
  // the detection keeps (see above) may be there. At one edge, three draws
  // of the noise and placement: under seeds 10 and 11 it was Cinfv, with
  // 0 and 20 elements (its rotations, refined, all slid along the axis by a
  // fraction of the noise and were no candidates; 76.50 and 41.30 degrees
  // were snapped to 7/33 and 3/26 of a turn). Its symmetries, made exact
  // by the group, are its 9 distinct turns within 1% of the diagonal (a
  // voted one was 1.02% off), and none slides: read at the origin, every
  // rotation was a screw and most mirrors glide reflections.
  const std::pair<double, unsigned> draws[] = {{0.5, 110}, {1., 110}, {1., 10}, {1., 11}};
  for(const auto& [edges, seed] : draws)
    for(const Group_under_noise& result : groups_under_noise(sd_test::gear_scene(18), edges, seed)) {
      const sd_test::Symmetry_group& group = result.group;
      EXPECT_FALSE(has_slides(result.symmetries)) << edges << " edges, seed " << seed;
      std::vector<Eigen::Matrix4d> matrices;
      for(const sd_test::Symmetry& s : result.symmetries)
        matrices.push_back(s.matrix());
      EXPECT_EQ(sd_test::score(matrices, result.scene).found, 9u) << edges << " edges, seed " << seed;
      const Eigen::Matrix3d L = result.placement.topLeftCorner<3, 3>();
      const Eigen::Vector3d axis = (L * Eigen::Vector3d::UnitZ()).normalized();
      EXPECT_FALSE(group.is_continuous()) << edges << " edges, seed " << seed;
      std::vector<char> turns(18, 0);
      for(const sd_test::Symmetry_group::Element& e : group.elements()) {
        const Eigen::Matrix3d Q = e.matrix().topLeftCorner<3, 3>();
        EXPECT_GT((Q * axis).dot(axis), 0.999) << edges << " edges, seed " << seed << ", " << group.name();
        for(int k = 1; k < 18; ++k)
          if((Q - Eigen::AngleAxisd(2 * M_PI * k / 18, axis).toRotationMatrix()).norm() < 0.05)
            turns[k] = 1;
      }
      EXPECT_EQ(std::count(turns.begin(), turns.end(), 1), 17) << edges << " edges, seed " << seed << ", " << group.name();
    }
}

TEST(DetectSymmetriesUnderNoise, NoiseLevelIsMeasured)
{
  // the measured noise level follows the added noise, and a clean mesh's
  // is its tessellation's (far below the 1% tolerance of the extraction)
  const sd_test::Scene scene = sd_test::copies_scene(sd_test::blob(41), random_placements(42, 3));
  const double edge = sd_test::mean_edge_length(scene.mesh);
  const SD::Sample_set clean = SD::sample_surface<Par>(scene.mesh);
  EXPECT_LT(clean.noise.level, 0.1 * 0.01 * clean.scale);
  EXPECT_EQ(clean.noise.number_of_neighbors, SDP::defaults::number_of_neighbors);
  double previous = clean.noise.level;
  for(double edges : {0.25, 0.5, 1.}) {
    const SD::Sample_set noisy = SD::sample_surface<Par>(sd_test::with_noise(scene.mesh, edges, 7));
    // the support points lie on the noisy triangles: about 0.6 of the vertex noise
    EXPECT_GT(noisy.noise.level, 0.4 * edges * edge) << edges;
    EXPECT_LT(noisy.noise.level, 0.8 * edges * edge) << edges;
    EXPECT_GT(noisy.noise.level, previous);
    EXPECT_GT(noisy.noise.number_of_neighbors, SDP::defaults::number_of_neighbors) << edges;
    previous = noisy.noise.level;
  }
}

TEST(DetectSymmetriesUnderNoise, PointSetOfThreeCopies)
{
  // a noisy scan: the vertices of the copies with 0.5 mean edge of noise and
  // the normals of the noisy mesh, in the placements of noise_trials()
  const sd_test::Scene noisy =
      sd_test::copies_scene(sd_test::blob(41), random_placements(42, 3)).with_noise(0.5, 110);
  sd_test::Random rnd(111);
  for(int trial : noise_trials()) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    const sd_test::Scene scene = noisy.transformed_by(F);
    const std::vector<sd_test::Point_symmetry> found = detect_points(scan_of(scene.mesh));
    const sd_test::Score score = sd_test::score(matrices_of(found), scene);
    EXPECT_GE(score.recall(), 0.9) << "trial " << trial;
    EXPECT_GE(score.precision(), 0.7) << "trial " << trial;
  }
}

TEST(DetectSymmetriesUnderNoise, PointSetOfGearHasUnbiasedAngles)
{
  // the vertices of the 18-tooth gear with 0.5 mean edge of noise, and the
  // noisy mesh's normals, in the placements of noise_trials(): at least 6
  // rotations about its axis, whose angles err by less than 0.15 degree on
  // average (signed, about the axis) and 0.4 at most. Measured on the
  // smoothed points but found nearest among the input's, they were all
  // 0.4 to 0.8 degree off the same way (the saw teeth make the smoothing
  // shift points along the rim); now 0.3 at most, either way.
  const sd_test::Scene noisy = sd_test::gear_scene(18).with_noise(0.5, 110);
  sd_test::Random rnd(111);
  for(int trial : noise_trials()) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    const Eigen::Vector3d axis = F.topLeftCorner<3, 3>().col(2).normalized();
    const std::vector<sd_test::Point_symmetry> found = detect_points(scan_of(noisy.transformed_by(F).mesh));
    std::vector<double> errors;
    for(const sd_test::Point_symmetry& s : found) {
      const Eigen::Matrix3d L = s.matrix().topLeftCorner<3, 3>();
      const double scale = std::cbrt(L.determinant());
      if(!(scale > 0))
        continue;
      const Eigen::AngleAxisd r(Eigen::Matrix3d(L / scale));
      if(std::abs(r.axis().dot(axis)) < std::cos(2 * M_PI / 180) || r.angle() > M_PI - 0.1)
        continue;
      const double degrees = (r.axis().dot(axis) > 0 ? 1. : -1.) * r.angle() * 180 / M_PI;
      errors.push_back(std::remainder(degrees, 20.));
    }
    ASSERT_GE(errors.size(), 6u) << "trial " << trial;
    double sum = 0;
    for(double e : errors) {
      sum += e;
      EXPECT_LT(std::abs(e), 0.4) << "trial " << trial;
    }
    EXPECT_LT(std::abs(sum / errors.size()), 0.15) << "trial " << trial;
  }
}

TEST(DetectSymmetriesUnderNoise, ScanOfGearAtAQuarterEdge)
{
  // the noisy gear's vertices without normals, estimated and oriented as the
  // program does it, in the placements of noise_trials(): the fits of the
  // samples see its teeth and measured no noise, and no rotation was found;
  // measured at the points as at a mesh's vertices, 7 of its 9 at least
  const sd_test::Scene noisy = sd_test::gear_scene(18).with_noise(0.25, 7);
  sd_test::Random rnd(112);
  for(int trial : noise_trials()) {
    const Eigen::Matrix4d F = sd_test::trial_placement(rnd, trial, 2., 100.);
    const sd_test::Scene scene = noisy.transformed_by(F);
    std::vector<Point_with_normal> points = with_estimated_normals(scene.mesh);
    points.erase(SD::orient_normals_per_component<Par>(points, 18, scan_maps), points.end());
    const sd_test::Score score = sd_test::score(matrices_of(detect_points(points)), scene);
    EXPECT_GE(score.recall(), 7. / 9. - 1e-9) << "trial " << trial;
  }
}

// ---- point groups of CGAL's meshes ---------------------------------------

namespace {

// What a Schoenflies group holds, from the textbook (not from the package):
// mirror planes, rotation axes by order, inversion.
struct Group_elements
{
  std::size_t planes;
  std::map<int, std::size_t> axes; // order -> number of axes of that (largest) order
  bool inversion;
};

const Group_elements& textbook(const std::string& name)
{
  static const std::map<std::string, Group_elements> table{
      {"C1", {0, {}, false}},
      {"Cs", {1, {}, false}},
      {"C2", {0, {{2, 1}}, false}},
      {"C2v", {2, {{2, 1}}, false}},
      {"C4v", {4, {{4, 1}}, false}},
      {"D2", {0, {{2, 3}}, false}},
      {"D3", {0, {{3, 1}, {2, 3}}, false}},
      {"D4", {0, {{4, 1}, {2, 4}}, false}},
      {"D2h", {3, {{2, 3}}, true}},
      {"D4h", {5, {{4, 1}, {2, 4}}, true}},
      {"D5h", {6, {{5, 1}, {2, 5}}, false}},
      {"D10h", {11, {{10, 1}, {2, 10}}, true}},
      {"Oh", {9, {{4, 3}, {3, 4}, {2, 6}}, true}},
      {"Ih", {15, {{5, 6}, {3, 10}, {2, 15}}, true}}};
  return table.at(name);
}

struct Cgal_mesh_case
{
  const char* file;
  const char* group;       // the Schoenflies name, checked against the brute force
  double tolerance = 2e-3; // of the brute force, over the diagonal (coarse tessellations need more)
};

std::ostream& operator<<(std::ostream& out, const Cgal_mesh_case& c) { return out << c.file; }

class PointGroupOfCgalMesh : public ::testing::TestWithParam<Cgal_mesh_case>
{};

Mesh read_cgal_mesh(const std::string& file)
{
  const std::string path = std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/" + file;
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(path, m) || m.is_empty())
    ADD_FAILURE() << "missing " << path << ": install libcgal-demo and re-run cmake";
  CGAL::Polygon_mesh_processing::triangulate_faces(m);
  return m;
}

// Whether an element of the group is the reflection through the plane of
// normal n, or the rotation by 2 pi / order about d (read from the
// element's matrix, not from the package's classification).
bool has_plane(const sd_test::Symmetry_group& group, const Eigen::Vector3d& n)
{
  const Eigen::Matrix3d mirror = Eigen::Matrix3d::Identity() - 2 * n * n.transpose();
  for(const sd_test::Symmetry_group::Element& e : group.elements())
    if((e.matrix().topLeftCorner<3, 3>() - mirror).norm() < 0.05)
      return true;
  return false;
}

bool has_rotation(const sd_test::Symmetry_group& group, const Eigen::Vector3d& d, int order)
{
  const Eigen::Matrix3d R = Eigen::AngleAxisd(2 * M_PI / order, d).toRotationMatrix();
  for(const sd_test::Symmetry_group::Element& e : group.elements())
    for(const Eigen::Matrix3d& Q : {R, Eigen::Matrix3d(R.transpose())})
      if((e.matrix().topLeftCorner<3, 3>() - Q).norm() < 0.05)
        return true;
  return false;
}

// The brute force finds what the textbook says `group` holds on `mesh`, and
// the detector finds that group, each of its planes and axes, and nothing the
// brute force rejects, on the mesh as is and under a random similarity.
void expect_brute_force_group_is_found(const Mesh& mesh, const std::string& name, double tolerance)
{
  const sd_test::Brute_force_group truth = sd_test::Brute_force_group_finder(mesh, tolerance).find();
  const Group_elements& expected = textbook(name);
  ASSERT_EQ(truth.planes.size(), expected.planes);
  ASSERT_EQ(truth.inversion, expected.inversion);
  std::map<int, std::size_t> axes;
  for(const auto& a : truth.axes)
    ++axes[a.second];
  ASSERT_EQ(axes, expected.axes);

  sd_test::Random rnd(61);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                         : sd_test::random_similarity(rnd, 0.01, 100., 100.);
    const Eigen::Matrix3d R = F.topLeftCorner<3, 3>() / std::cbrt(F.topLeftCorner<3, 3>().determinant());
    const Mesh moved = sd_test::transformed(mesh, F);
    std::vector<sd_test::Symmetry> found;
    SD::Detection_statistics stats;
    SD::detect_symmetries<Par>(moved, std::back_inserter(found), SDP::statistics(&stats));
    const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(moved, found, stats);
    EXPECT_EQ(group.name(), name) << "trial " << trial;
    EXPECT_EQ(group.elements().size() + 1, group.order());
    if(group.order() > 1) {
      EXPECT_LT((sd_test::eigen(group.center()) - (F * truth.center.homogeneous()).head<3>()).norm(), 0.01 * diagonal(moved))
          << "trial " << trial;
    }
    for(const Eigen::Vector3d& n : truth.planes)
      EXPECT_TRUE(has_plane(group, R * n)) << "plane " << n.transpose() << ", trial " << trial;
    for(const auto& a : truth.axes)
      EXPECT_TRUE(has_rotation(group, R * a.first, a.second))
          << a.second << "-fold axis " << a.first.transpose() << ", trial " << trial;
    // and every element claimed maps the input onto itself, by the brute force's check
    const sd_test::Brute_force_group_finder check(moved, tolerance);
    for(const sd_test::Symmetry_group::Element& e : group.elements())
      EXPECT_TRUE(check.holds(e.matrix())) << SD::to_string(found[e.symmetry()].kind()) << ", trial " << trial;
  }
}

} // namespace

TEST_P(PointGroupOfCgalMesh, BruteForceGroupIsFoundAsIsAndUnderASimilarity)
{
  const Cgal_mesh_case c = GetParam();
  const Mesh mesh = read_cgal_mesh(c.file);
  ASSERT_FALSE(mesh.is_empty());
  expect_brute_force_group_is_found(mesh, c.group, c.tolerance);
}

INSTANTIATE_TEST_SUITE_P(
    CgalDataSet, PointGroupOfCgalMesh,
    ::testing::Values(Cgal_mesh_case{"cube-meshed.off", "Oh"}, Cgal_mesh_case{"cheese-box.off", "Oh"},
                      Cgal_mesh_case{"octahedron.off", "Oh"}, Cgal_mesh_case{"star.off", "Oh"},
                      Cgal_mesh_case{"icosahedron.off", "Ih"}, Cgal_mesh_case{"beam.off", "D4h"},
                      Cgal_mesh_case{"cross.off", "D4h"}, Cgal_mesh_case{"torus_quad.off", "D5h"},
                      Cgal_mesh_case{"fandisk-box.off", "D2h"}, Cgal_mesh_case{"ellipe0.003.off", "D2h"},
                      Cgal_mesh_case{"knot.off", "D4"}, Cgal_mesh_case{"eight.off", "D2", 5e-3},
                      Cgal_mesh_case{"knot2.off", "C2"}, Cgal_mesh_case{"open_cube.off", "C4v"},
                      Cgal_mesh_case{"handle.off", "C2v"}, Cgal_mesh_case{"corner_poly.off", "C2v"},
                      Cgal_mesh_case{"double-torus-example.off", "C2v", 5e-3},
                      Cgal_mesh_case{"triceratops.off", "Cs"}, Cgal_mesh_case{"cow.off", "Cs"},
                      Cgal_mesh_case{"camel.off", "Cs"}, Cgal_mesh_case{"homer.off", "Cs"},
                      Cgal_mesh_case{"anchor.off", "Cs"},
                      // a CAD model of 122 separate patches, long triangles, unevenly mirrored
                      Cgal_mesh_case{"boeing.off", "Cs"},
                      // flat, open and coarse: no sample survives pruning on the first
                      // three, and only the boundary tells their near-symmetries apart
                      Cgal_mesh_case{"plane.off", "D4h"}, Cgal_mesh_case{"quad.off", "D4h"},
                      Cgal_mesh_case{"triangle.off", "C2v"}, Cgal_mesh_case{"corner.off", "C2v"},
                      Cgal_mesh_case{"corner_with_hole.off", "Cs"}, Cgal_mesh_case{"hedra_open.off", "C2v"},
                      // asymmetric controls: no global symmetry claimed
                      Cgal_mesh_case{"bunny00.off", "C1"}, Cgal_mesh_case{"elephant.off", "C1"},
                      Cgal_mesh_case{"fandisk.off", "C1"}),
    [](const ::testing::TestParamInfo<Cgal_mesh_case>& info) {
      std::string name = info.param.file;
      name = name.substr(0, name.find('.'));
      for(char& ch : name)
        if(!std::isalnum(static_cast<unsigned char>(ch)))
          ch = '_';
      return name;
    });

// Coarse regular polytopes (4 to 20 faces): the centroids of their faces lie
// on the sphere the faces touch, so a rotation about the centre moves them
// along their faces and they alone cannot tell a rotation 0.2 degree off
// (which the brute force's tolerance accepts). Every global symmetry found
// maps each vertex onto a vertex, to 1e-5 of the diagonal (it was 2e-3 to
// 9e-3 when the refinement saw the centroids only), as is and under a
// random similarity.
// find_symmetry_group() asks the callback during its search, with
// fractions that never decrease, up to 1, and gives the same group;
// refused at any of its calls, from the first to the last, it returns C1
// with no element, leaves the symmetries as given (no composed element
// appended), and does not ask again.
TEST(FindSymmetryGroup, CallbackCancelsAtAnyCallAndLeavesTheSymmetries)
{
  const Mesh mesh = read_cgal_mesh("cheese-box.off"); // Oh: most of its 47 elements are composed
  ASSERT_FALSE(mesh.is_empty());
  SD::Detection_statistics stats;
  std::vector<sd_test::Symmetry> detected;
  SD::detect_symmetries<Par>(mesh, std::back_inserter(detected), SDP::statistics(&stats, CGAL::parameters::random_seed(1)));
  std::vector<sd_test::Symmetry> completed = detected;
  const sd_test::Symmetry_group expected = SD::find_symmetry_group<Par>(mesh, completed, stats);
  ASSERT_EQ(expected.name(), "Oh");
  ASSERT_GT(completed.size(), detected.size());
  std::vector<double> reported;
  const std::size_t never = std::numeric_limits<std::size_t>::max();
  std::vector<sd_test::Symmetry> symmetries;
  auto run = [&](std::size_t refuse_at, std::size_t& calls_after) {
    reported.clear();
    calls_after = 0;
    symmetries = detected;
    return SD::find_symmetry_group<Par>(mesh, symmetries, stats, CGAL::parameters::callback(std::function<bool(double)>([&](double x) {
      reported.push_back(x);
      calls_after += reported.size() > refuse_at + 1;
      // (a cancelled run may be asked fewer times: it is refused at its end if not before)
      return refuse_at == never || (reported.size() <= refuse_at && x < 1.);
    })));
  };
  std::size_t after = 0;
  const sd_test::Symmetry_group full_group = run(never, after);
  EXPECT_EQ(full_group.name(), expected.name());
  EXPECT_EQ(full_group.order(), expected.order());
  EXPECT_EQ(full_group.elements().size(), expected.elements().size());
  EXPECT_EQ(symmetries.size(), completed.size());
  const std::vector<double> full = reported;
  ASSERT_GE(full.size(), 1u);
  EXPECT_EQ(full.back(), 1.);
  EXPECT_TRUE(std::is_sorted(full.begin(), full.end()));
  for(std::size_t k : {std::size_t(0), full.size() / 2, full.size() - 1}) {
    const sd_test::Symmetry_group group = run(k, after);
    EXPECT_EQ(group.name(), "C1") << "refused at call " << k << " of " << full.size();
    EXPECT_TRUE(group.elements().empty()) << "refused at call " << k;
    EXPECT_EQ(symmetries.size(), detected.size()) << "refused at call " << k;
    EXPECT_EQ(after, 0u) << "asked again after refusing at call " << k;
  }
}

TEST(DetectSymmetries, CoarsePolytopesGetExactSymmetries)
{
  sd_test::Random rnd(71);
  for(const char* file : {"tetrahedron.off", "pyramid.off", "octahedron.off", "icosahedron.off"}) {
    const Mesh mesh = read_cgal_mesh(file);
    ASSERT_FALSE(mesh.is_empty());
    for(int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                           : sd_test::random_similarity(rnd, 0.01, 100., 100.);
      const Mesh moved = sd_test::transformed(mesh, F);
      std::vector<Eigen::Vector3d> vertices;
      for(auto v : moved.vertices())
        vertices.emplace_back(moved.point(v).x(), moved.point(v).y(), moved.point(v).z());
      std::size_t global = 0;
      for(const sd_test::Symmetry& s : detect(moved, 1)) {
        if(s.area_ratio() < 0.99)
          continue;
        ++global;
        double worst = 0;
        for(const Eigen::Vector3d& p : vertices) {
          const Eigen::Vector3d q = (s.matrix() * p.homogeneous()).head<3>();
          double nearest = std::numeric_limits<double>::infinity();
          for(const Eigen::Vector3d& w : vertices)
            nearest = (std::min)(nearest, (q - w).norm());
          worst = (std::max)(worst, nearest);
        }
        EXPECT_LT(worst, 1e-5 * diagonal(moved)) << file << ", " << SD::to_string(s.kind()) << ", trial " << trial;
      }
      EXPECT_GE(global, 1u) << file << ", trial " << trial; // not vacuous
    }
  }
}

// A CAD part with flat faces only (no curvature sample survives the flatness
// pruning, its 12 corners carry samples), remeshed so that its two halves
// are tessellated differently, its sharp edges kept: the axes of its inertia
// give its planes and axis.
typedef CGAL::AABB_tree<CGAL::AABB_traits<sd_test::K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Face_tree;

// The fraction of the centroids of the faces `region` of m that T maps
// within `tolerance` of m (brute force, on the AABB tree of m's faces).
double fraction_of_region_mapped(const Mesh& m, const Face_tree& tree, const std::vector<std::size_t>& region,
                                 const Eigen::Matrix4d& T, double tolerance)
{
  std::size_t ok = 0;
  for(std::size_t f : region) {
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    int n = 0;
    for(Mesh::Vertex_index v : vertices_around_face(halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f)), m), m)) {
      c += Eigen::Vector3d(m.point(v).x(), m.point(v).y(), m.point(v).z());
      ++n;
    }
    const Eigen::Vector3d q = (T * (c / n).homogeneous()).head<3>();
    ok += tree.squared_distance(sd_test::K::Point_3(q.x(), q.y(), q.z())) < tolerance * tolerance ? 1 : 0;
  }
  return region.empty() ? 0. : double(ok) / region.size();
}

// A similarity's scale belongs to the shape only where its region resists a
// change of it: a flat or gently curved region shrunk within itself lies on
// the surface at any scale near it (and the curvature ratio that gives the
// votes their scale is noise there). CGAL's patch-13.off, a curved 100 x 50
// patch, had 13 such similarities of 97-100% of its area, which all hold
// rescaled. Every similarity reported maps its region onto the surface, and
// rescaled about the region's image so as to move it by 4 tolerances it does
// not (brute force), as is and under a random similarity; three copies at
// scales 1, 1.15 and 1.3 keep theirs.
TEST(DetectSymmetries, SimilaritiesAreHeldAtTheirScale)
{
  const Copies_scene copies = scaled_copies();
  sd_test::Random rnd(73);
  const Mesh patch = read_cgal_mesh("patch-13.off");
  std::size_t held = 0;
  for(const Mesh* mesh : {&patch, &copies.mesh}) {
    for(int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                           : sd_test::random_similarity(rnd, 0.1, 10., 100.);
      const Mesh moved = sd_test::transformed(*mesh, F);
      std::vector<sd_test::Symmetry> found;
      SD::Detection_statistics stats;
      SD::detect_symmetries<Par>(moved, std::back_inserter(found), SDP::statistics(&stats));
      const double tolerance = 1.5 * stats.tolerance;
      const Face_tree tree(faces(moved).first, faces(moved).second, moved);
      for(const sd_test::Symmetry& s : found) {
        if(s.kind() != SD::Symmetry_kind::similarity)
          continue;
        EXPECT_GE(fraction_of_region_mapped(moved, tree, sd_test::region_indices(s), s.matrix(), tolerance), 0.9) << "trial " << trial;
        std::vector<Eigen::Vector3d> image;
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        for(std::size_t f : s.region()) {
          const auto& p = moved.point(target(halfedge(Mesh::Face_index(static_cast<Mesh::size_type>(f)), moved), moved));
          image.push_back((s.matrix() * Eigen::Vector3d(p.x(), p.y(), p.z()).homogeneous()).head<3>());
          g += image.back() / s.region().size();
        }
        double r2 = 0;
        for(const Eigen::Vector3d& q : image)
          r2 += (q - g).squaredNorm() / image.size();
        // x -> k (x - g) + g after s, which moves the image by 4 tolerances (RMS)
        for(double k : {1 - 4 * tolerance / std::sqrt(r2), 1 + 4 * tolerance / std::sqrt(r2)}) {
          const Eigen::Matrix4d rescaled = sd_test::similarity(k, Eigen::Matrix3d::Identity(), (1 - k) / k * g) * s.matrix();
          EXPECT_LT(fraction_of_region_mapped(moved, tree, sd_test::region_indices(s), rescaled, tolerance), 0.5)
              << "trial " << trial << ": a similarity of scale " << s.scale() << " holds at " << k << " times it";
        }
        held += mesh == &copies.mesh ? 1 : 0;
      }
    }
  }
  EXPECT_GE(held, 4u); // the copies' similarities, in both trials
}

TEST(DetectSymmetries, RemeshedFlatFacedBracketGetsItsPlanesAndAxis)
{
  Mesh mesh = sd_test::bracket(3., 0.5, 2.);
  auto is_sharp = get(CGAL::edge_is_feature, mesh);
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, 60., is_sharp);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(mesh), 0.2, mesh, CGAL::parameters::edge_is_constrained_map(is_sharp));
  ASSERT_GT(mesh.number_of_faces(), 1000u);
  expect_brute_force_group_is_found(mesh, "C2v", 2e-3);
}

// Copies of a flat-faced part, each remeshed its own way (sharp edges kept):
// no curvature sample survives on the flat faces, and the transformations
// between the copies, and the copies' mirror planes, come from the samples
// at their corners. As is and under a similarity; ground truth from the
// placements.
TEST(DetectSymmetries, CopiesOfAFlatFacedPartAreFoundFromTheirCorners)
{
  const Mesh part = sd_test::stepped_bracket();
  Eigen::Matrix4d mirror = Eigen::Matrix4d::Identity();
  mirror(2, 2) = -1;
  const std::vector<Eigen::Matrix4d> P = sd_test::random_placements(31, 3);
  sd_test::Scene clean;
  for(std::size_t a = 0; a < P.size(); ++a) {
    Mesh copy = sd_test::transformed(part, P[a]);
    auto is_sharp = get(CGAL::edge_is_feature, copy);
    CGAL::Polygon_mesh_processing::detect_sharp_edges(copy, 60., is_sharp);
    CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(copy), 0.1 + 0.03 * a, copy,
                                                       CGAL::parameters::edge_is_constrained_map(is_sharp));
    copy.collect_garbage();
    clean.mesh.join(copy);
    for(std::size_t b = 0; b < P.size(); ++b) {
      const std::vector<Eigen::Vector3d> source = points_of(sd_test::transformed(part, P[a]));
      if(a != b)
        clean.add_truth(P[b] * P[a].inverse(), source);
      clean.add_truth(P[b] * mirror * P[a].inverse(), source);
    }
  }
  ASSERT_EQ(clean.truth.size(), 9u); // 3 motions, 3 mirror planes, 3 mirrored motions
  sd_test::Random rnd(32);
  for(int trial = 0; trial < 2; ++trial) {
    const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity() : sd_test::random_similarity(rnd, 0.1, 100.);
    const sd_test::Scene scene = clean.transformed_by(F);
    const sd_test::Score score = sd_test::score(matrices_of(detect(scene.mesh, 1)), scene);
    EXPECT_GE(score.found, 8u) << "trial " << trial << ": " << score.found << " of " << score.truths;
    EXPECT_GE(score.precision(), 0.6) << "trial " << trial;
  }
}

TEST(DetectSymmetries, SurfacesOfRevolutionHaveContinuousGroups)
{
  // Every vertical plane of the vase is a mirror, and no horizontal one is:
  // Cinfv, as is and under a similarity. Its mirror normals map the surface
  // at every direction of the circle searched, which is then followed by
  // doubling steps (testing each direction took 8 s on a noisy gear). A
  // torus adds the horizontal mirror, and the 2-fold axes across: Dinfh
  // (named Cinfh when the vertical mirrors had no room in the 240 elements
  // of the finite part, beside the 128 of C64h its turns made).
  const std::pair<Mesh, std::string> cases[] = {{sd_test::vase(), "Cinfv"}, {sd_test::torus(2., 0.6), "Dinfh"}};
  sd_test::Random rnd(62);
  for(const auto& c : cases)
    for(int trial = 0; trial < 2; ++trial) {
      const Eigen::Matrix4d F = trial == 0 ? Eigen::Matrix4d::Identity()
                                           : sd_test::random_similarity(rnd, 0.01, 100., 100.);
      const Mesh moved = sd_test::transformed(c.first, F);
      std::vector<sd_test::Symmetry> found;
      SD::Detection_statistics stats;
      SD::detect_symmetries<Par>(moved, std::back_inserter(found), SDP::statistics(&stats));
      const sd_test::Symmetry_group group = SD::find_symmetry_group<Par>(moved, found, stats);
      EXPECT_EQ(group.name(), c.second) << "trial " << trial;
      EXPECT_TRUE(group.is_continuous()) << "trial " << trial;
      const Eigen::Vector3d axis = (F.topLeftCorner<3, 3>() * Eigen::Vector3d::UnitZ()).normalized();
      for(const sd_test::Symmetry_group::Element& e : group.elements()) {
        const sd_test::Symmetry& s = found[e.symmetry()];
        if(s.plane()) { // vertical, or (the torus) horizontal
          EXPECT_TRUE(std::abs(sd_test::plane_normal(s).dot(axis)) < 0.01 || std::abs(sd_test::plane_normal(s).dot(axis)) > 0.9999)
              << c.second << ", trial " << trial;
        }
        if(s.axis() && s.kind() == SD::Symmetry_kind::rotation && s.angle() < M_PI - 0.01) {
          EXPECT_GT(std::abs(sd_test::axis_direction(s).dot(axis)), 0.9999) << c.second << ", trial " << trial;
        }
      }
    }
}

// ---- point groups from ideal generators ------------------------------------

namespace {

Eigen::Matrix3d rotation_about(const Eigen::Vector3d& d, double angle)
{
  return Eigen::AngleAxisd(angle, d.normalized()).toRotationMatrix();
}

Eigen::Matrix3d mirror(const Eigen::Vector3d& n)
{
  return Eigen::Matrix3d::Identity() - 2 * n.normalized() * n.normalized().transpose();
}

std::vector<Eigen::Matrix3d> generated(const std::vector<Eigen::Matrix3d>& generators)
{
  std::vector<Eigen::Matrix3d> elements{Eigen::Matrix3d::Identity()};
  EXPECT_TRUE(SD::internal::close_group(elements, generators, 240));
  return elements;
}

} // namespace

TEST(PointGroup, SchoenfliesNamesOfTextbookGroups)
{
  // every family, generated from textbook generators in a random frame
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  const double phi = (1 + std::sqrt(5.)) / 2;
  const std::vector<std::pair<std::string, std::vector<Eigen::Matrix3d> > > cases{
      {"C1", {}},
      {"Cs", {mirror(z)}},
      {"Ci", {-I}},
      {"C5", {rotation_about(z, 2 * M_PI / 5)}},
      {"C3v", {rotation_about(z, 2 * M_PI / 3), mirror(x)}},
      {"C4h", {rotation_about(z, M_PI / 2), mirror(z)}},
      {"C3h", {rotation_about(z, 2 * M_PI / 3), mirror(z)}},
      {"S4", {Eigen::Matrix3d(mirror(z) * rotation_about(z, M_PI / 2))}},
      {"S6", {Eigen::Matrix3d(mirror(z) * rotation_about(z, M_PI / 3))}},
      {"D3", {rotation_about(z, 2 * M_PI / 3), rotation_about(x, M_PI)}},
      {"D2h", {rotation_about(z, M_PI), rotation_about(x, M_PI), -I}},
      {"D3h", {rotation_about(z, 2 * M_PI / 3), rotation_about(x, M_PI), mirror(z)}},
      {"D3d", {rotation_about(z, 2 * M_PI / 3), rotation_about(x, M_PI), -I}},
      {"D2d", {rotation_about(z, M_PI), rotation_about(x, M_PI), mirror(x - y)}},
      {"D10h", {rotation_about(z, M_PI / 5), rotation_about(x, M_PI), mirror(z)}},
      {"T", {rotation_about(z, M_PI), rotation_about(x + y + z, 2 * M_PI / 3)}},
      {"Td", {rotation_about(z, M_PI), rotation_about(x + y + z, 2 * M_PI / 3), mirror(x - y)}},
      {"Th", {rotation_about(z, M_PI), rotation_about(x + y + z, 2 * M_PI / 3), -I}},
      {"O", {rotation_about(z, M_PI / 2), rotation_about(x + y + z, 2 * M_PI / 3)}},
      {"Oh", {rotation_about(z, M_PI / 2), rotation_about(x + y + z, 2 * M_PI / 3), -I}},
      {"I", {rotation_about(Eigen::Vector3d(0, 1, phi), 2 * M_PI / 5), rotation_about(z, M_PI)}},
      {"Ih", {rotation_about(Eigen::Vector3d(0, 1, phi), 2 * M_PI / 5), rotation_about(z, M_PI), -I}}};
  const std::map<std::string, std::size_t> orders{{"C1", 1},  {"Cs", 2},   {"Ci", 2},  {"C5", 5},  {"C3v", 6},
                                                  {"C4h", 8}, {"C3h", 6},  {"S4", 4},  {"S6", 6},  {"D3", 6},
                                                  {"D2h", 8}, {"D3h", 12}, {"D3d", 12}, {"D2d", 8}, {"D10h", 40},
                                                  {"T", 12},  {"Td", 24},  {"Th", 24}, {"O", 24}, {"Oh", 48},
                                                  {"I", 60},  {"Ih", 120}};
  sd_test::Random rnd(71);
  for(const auto& c : cases) {
    const Eigen::Matrix3d W = rnd.rotation();
    std::vector<Eigen::Matrix3d> generators;
    for(const Eigen::Matrix3d& g : c.second)
      generators.push_back(W * g * W.transpose());
    const std::vector<Eigen::Matrix3d> elements = generated(generators);
    EXPECT_EQ(elements.size(), orders.at(c.first)) << c.first;
    EXPECT_EQ(SD::internal::schoenflies_name(elements), c.first);
  }
}

TEST(PointGroup, ContinuousGroupsAreNamedFromAnyTwoOfTheirElementsAcross)
{
  // about the axis z, from finite parts found (in a random frame): a mirror
  // containing the axis (v), one across it or the inversion (h), a 2-fold
  // axis across it; any two of v, h and the 2-fold axis make Dinfh (CGAL's
  // pipe.off gave a mirror and a 2-fold axis, and was named Cinfv)
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity(), turn = rotation_about(z, 2 * M_PI / 7);
  const Eigen::Matrix3d v = mirror(x + 0.3 * y), h = mirror(z), across = rotation_about(y - 0.2 * x, M_PI);
  const std::vector<std::pair<std::string, std::vector<Eigen::Matrix3d> > > cases{
      {"Cinf", {turn}},           {"Cinfv", {turn, v}},         {"Cinfh", {turn, h}},
      {"Cinfh", {turn, -I}},      {"Dinf", {turn, across}},     {"Dinfh", {turn, v, across}},
      {"Dinfh", {turn, v, h}},    {"Dinfh", {turn, across, h}}, {"Dinfh", {turn, across, -I}}};
  sd_test::Random rnd(72);
  for(const auto& c : cases) {
    const Eigen::Matrix3d W = rnd.rotation();
    std::vector<Eigen::Matrix3d> elements{I};
    for(const Eigen::Matrix3d& g : c.second)
      elements.push_back(W * g * W.transpose());
    EXPECT_EQ(SD::internal::continuous_group_name(elements, W * z), c.first) << c.second.size() << " elements";
  }
}

TEST(PointGroup, AveragingMakesAnApproximateGroupExact)
{
  // Oh from generators off by half a degree: the closure holds within its
  // tolerance, and after the averaging every product is an element to 1e-9
  sd_test::Random rnd(72);
  auto off = [&](const Eigen::Matrix3d& Q) { return Eigen::Matrix3d(rotation_about(rnd.unit_vector(), M_PI / 360) * Q); };
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(), z = Eigen::Vector3d::UnitZ();
  std::vector<Eigen::Matrix3d> elements =
      generated({off(rotation_about(z, M_PI / 2)), off(rotation_about(x + y + z, 2 * M_PI / 3)), off(mirror(x))});
  ASSERT_EQ(elements.size(), 48u);
  double worst = 0;
  for(const Eigen::Matrix3d& g : elements)
    for(const Eigen::Matrix3d& h : elements) {
      const Eigen::Matrix3d gh = g * h;
      worst = std::max(worst, (elements[SD::internal::nearest_element(elements, gh)] - gh).norm());
    }
  EXPECT_GT(worst, 1e-3);
  SD::internal::make_exact_group(elements);
  worst = 0;
  for(const Eigen::Matrix3d& g : elements) {
    EXPECT_LT((g.transpose() * g - Eigen::Matrix3d::Identity()).norm(), 1e-12);
    for(const Eigen::Matrix3d& h : elements) {
      const Eigen::Matrix3d gh = g * h;
      worst = std::max(worst, (elements[SD::internal::nearest_element(elements, gh)] - gh).norm());
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(SD::internal::schoenflies_name(elements), "Oh");
}
