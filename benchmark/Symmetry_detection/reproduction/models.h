// The inputs of the reproduction: models of CGAL's data set (a mesh, or
// points with normals) normalised to a unit bounding-box diagonal about the
// origin, and scenes of rigid copies of them with their exact ground truth.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_MODELS_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_MODELS_H

#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/sample_surface.h>

#include <CGAL/IO/read_points.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/property_map.h>

#include "ground_truth.h" // the tests' scenes and scoring
#include "test_util.h"

#include <Eigen/Core>

#include <cstdlib>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace reproduction {

typedef sd_test::K K;
typedef sd_test::Mesh Mesh;
typedef std::pair<K::Point_3, K::Vector_3> Point_with_normal;
typedef CGAL::Parallel_if_available_tag Par;

// A mesh or a point set with normals (`is_points`).
struct Model
{
  std::string name;
  bool is_points = false;
  Mesh mesh;
  std::vector<Point_with_normal> points;

  std::vector<Eigen::Vector3d> positions() const
  {
    if(!is_points)
      return sd_test::points_of(mesh);
    std::vector<Eigen::Vector3d> out;
    for(const Point_with_normal& p : points)
      out.emplace_back(p.first.x(), p.first.y(), p.first.z());
    return out;
  }
  Model transformed(const Eigen::Matrix4d& A) const
  {
    Model out = *this;
    if(!is_points) {
      out.mesh = sd_test::transformed(mesh, A);
      return out;
    }
    const Eigen::Matrix3d L = A.topLeftCorner<3, 3>();
    for(Point_with_normal& p : out.points) {
      const Eigen::Vector3d q = (A * Eigen::Vector4d(p.first.x(), p.first.y(), p.first.z(), 1.)).head<3>();
      const Eigen::Vector3d n = (L * Eigen::Vector3d(p.second.x(), p.second.y(), p.second.z())).normalized();
      p = {K::Point_3(q.x(), q.y(), q.z()), K::Vector_3(n.x(), n.y(), n.z())};
    }
    return out;
  }
};

// The model at a unit bounding-box diagonal, centred on its box.
inline Model normalised(Model m)
{
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for(const Eigen::Vector3d& p : m.positions()) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  Eigen::Matrix4d A = Eigen::Matrix4d::Identity();
  A.topLeftCorner<3, 3>() /= (hi - lo).norm();
  A.topRightCorner<3, 1>() = -0.5 * (lo + hi) / (hi - lo).norm();
  return m.transformed(A);
}

// Reads CGAL's data file `file` (meshes/... or points_3/... with normals),
// from CGAL_DATA_DIR, else from the build tree's copy of the data set.
inline Model load_model(const std::string& name, const std::string& file, bool is_points)
{
  Model m;
  m.name = name;
  m.is_points = is_points;
  const char* dir = std::getenv("CGAL_DATA_DIR");
  const std::string path = std::string(dir ? dir : SYMMETRY_DETECTION_DATA_DIR) + "/" + file;
  const bool read = is_points ? CGAL::IO::read_points(path, std::back_inserter(m.points),
                                                      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                                          .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()))
                              : CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, m.mesh);
  if(!read || (is_points ? m.points.empty() : !CGAL::is_triangle_mesh(m.mesh)))
    throw std::runtime_error("cannot read " + path + " (set CGAL_DATA_DIR to CGAL's data set)");
  return normalised(m);
}

// The disjoint union of the model moved by each placement.
inline Model copies(const Model& m, const std::vector<Eigen::Matrix4d>& placements)
{
  Model out;
  out.name = m.name;
  out.is_points = m.is_points;
  for(const Eigen::Matrix4d& P : placements) {
    const Model t = m.transformed(P);
    if(m.is_points)
      out.points.insert(out.points.end(), t.points.begin(), t.points.end());
    else
      out.mesh.join(t.mesh);
  }
  return out;
}

// The samples and the votes of the model (rigid motions, no mirrored copy,
// the votes in the input's coordinates), seeded.
inline CGAL::Symmetry_detection::Transformation_cloud votes_of(
    const Model& m, unsigned seed, CGAL::Symmetry_detection::Sample_set& samples,
    std::size_t n_samples = CGAL::Symmetry_detection::parameters::defaults::number_of_samples)
{
  namespace SD = CGAL::Symmetry_detection;
  const auto pairing = SD::parameters::rigid_only(true, SD::parameters::reflections(false,
                           SD::parameters::normalize_input(false, CGAL::parameters::random_seed(seed))));
  const auto sampling = CGAL::parameters::random_seed(seed).number_of_samples(n_samples);
  if(m.is_points)
    samples = SD::sample_surface<Par>(m.points, sampling.point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                                                    .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  else
    samples = SD::sample_surface<Par>(m.mesh, sampling);
  return SD::pair_samples<Par>(samples, pairing);
}

// A random rigid motion: a rotation by an angle in [0, pi] about a random
// axis, a translation within `reach`.
inline Eigen::Matrix4d random_motion(sd_test::Random& rnd, double reach)
{
  return sd_test::random_similarity(rnd, 1., reach);
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_MODELS_H
