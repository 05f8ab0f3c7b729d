// Consumer of the installed package: the API as an application uses it, on
// a procedural mesh with a 5-fold rotational symmetry (a wavy ring), as a
// Surface_mesh on Epick and on Epeck, a Polyhedron_3, a Point_set_3 and a
// vector of point-normal pairs. Each must find a rotation by a multiple of
// 72 degrees about the ring's axis whose region maps onto the surface, and
// the mesh the orbit of order 5; a custom vertex point map moves the axis
// with the points; a run cancelled before the extraction writes nothing.
#include <CGAL/Symmetry_detection.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <functional>
#include <iostream>
#include <iterator>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Exact_predicates_exact_constructions_kernel EK;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int failures = 0;

void check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok:   " : "FAIL: ") << what << std::endl;
  failures += ok ? 0 : 1;
}

// A ring about the z axis whose tube swells 5 times around it (and is not
// round across, so nothing but the 5 rotations and mirrors maps it).
Mesh wavy_ring()
{
  const int nu = 100, nv = 24;
  const double pi = 3.14159265358979323846;
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      const double u = 2 * pi * i / nu, w = 2 * pi * j / nv;
      const double r = 0.5 + 0.15 * std::cos(5 * u) + 0.1 * std::cos(w) * std::cos(w);
      const double R = 2 + r * std::cos(w);
      v.push_back(m.add_vertex(K::Point_3(R * std::cos(u), R * std::sin(u), 0.7 * r * std::sin(w) + 0.1 * std::cos(w))));
    }
  auto at = [&](int i, int j) { return v[(i % nu) * nv + (j % nv)]; };
  for(int i = 0; i < nu; ++i)
    for(int j = 0; j < nv; ++j) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return m;
}

// whether `s` is a rotation by a multiple of 72 degrees about the z axis
template <class Symmetry>
bool is_ring_rotation(const Symmetry& s)
{
  if(s.kind() != SD::Symmetry_kind::rotation || !s.axis())
    return false;
  const auto d = s.axis()->to_vector();
  const double along = std::abs(CGAL::to_double(d.z())) / std::sqrt(CGAL::to_double(d.squared_length()));
  const double fifths = s.angle() / (2 * 3.14159265358979323846 / 5);
  return along > 0.999 && std::abs(fifths - std::round(fifths)) < 0.01 && std::round(fifths) >= 1;
}

// the largest distance from the image of a region point to the ring
// (`point(e)` gives a point of element e of the region)
template <class Symmetry, class PointOf>
double region_error(const Symmetry& s, const Mesh& ring, const PointOf& point)
{
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;
  const Tree tree(faces(ring).first, faces(ring).second, ring);
  const auto A = s.transformation();
  double worst = 0;
  for(const auto& e : s.region()) {
    const auto q = A.transform(point(e));
    const K::Point_3 image(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
    worst = (std::max)(worst, std::sqrt(tree.squared_distance(image)));
  }
  return worst;
}

// the first ring rotation of `found`, checked: its region maps onto the ring
template <class Symmetry, class PointOf>
void check_found(const std::vector<Symmetry>& found, const Mesh& ring, const PointOf& point, const std::string& input)
{
  const Symmetry* rotation = nullptr;
  for(const Symmetry& s : found)
    if(!rotation && is_ring_rotation(s))
      rotation = &s;
  check(rotation != nullptr, input + ": a rotation by a multiple of 72 degrees about z (" +
                                 std::to_string(found.size()) + " symmetries)");
  if(!rotation)
    return;
  check(rotation->area_ratio() > 0.9 && !rotation->region().empty() && rotation->votes() > 0,
        input + ": it holds on " + std::to_string(rotation->region().size()) + " elements, " +
            std::to_string(100 * rotation->area_ratio()) + "% of the area");
  check(region_error(*rotation, ring, point) < 0.01, input + ": its region maps onto the surface");
  check(!rotation->plane() && std::abs(rotation->scale() - 1) < 1e-6 && rotation->rms_error() < 0.01,
        input + ": no plane, scale 1, small RMS error");
}

int main()
{
  const Mesh ring = wavy_ring();

  // Surface_mesh on Epick, with the statistics and the orbits
  typedef boost::graph_traits<Mesh>::face_descriptor face_descriptor;
  std::vector<SD::Symmetry<K, face_descriptor> > symmetries;
  SD::Detection_statistics stats;
  SD::detect_symmetries(ring, std::back_inserter(symmetries),
                        SD::parameters::statistics(&stats, CGAL::parameters::random_seed(1)));
  check(stats.samples > 0 && stats.tolerance > 0, "Surface_mesh<Epick>: statistics received");
  auto centroid = [&](face_descriptor f) {
    const auto h = halfedge(f, ring);
    return CGAL::centroid(ring.point(source(h, ring)), ring.point(target(h, ring)),
                          ring.point(target(next(h, ring), ring)));
  };
  check_found(symmetries, ring, centroid, "Surface_mesh<Epick>");
  std::vector<SD::Orbit<K> > orbits;
  SD::detect_orbits(symmetries, std::back_inserter(orbits));
  bool order5 = false;
  for(const SD::Orbit<K>& o : orbits)
    order5 |= o.kind() == SD::Orbit_kind::rotational && o.order() == 5 && !o.is_continuous() &&
              o.generators().size() == 1 && !o.members().empty();
  check(order5, "Surface_mesh<Epick>: a rotational orbit of order 5 (" + std::to_string(orbits.size()) + " orbits)");
  const SD::Symmetry_group<K> group = SD::find_symmetry_group(ring, symmetries, stats);
  check(group.name() == "C5v" || group.name() == "D5h" || group.name() == "D5" || group.name() == "C5",
        "Surface_mesh<Epick>: point group " + group.name());
  const K::Point_3 center = group.center();
  for(const SD::Symmetry_group<K>::Element& e : group.elements()) {
    const K::Aff_transformation_3 A = e.transformation();
    check(CGAL::squared_distance(A(center), center) < 1e-6 * stats.bbox_diagonal * stats.bbox_diagonal,
          "Surface_mesh<Epick>: a group element fixes the group's center");
    check(e.symmetry() < symmetries.size(), "Surface_mesh<Epick>: a group element indexes the symmetries");
  }

  // a custom vertex_point_map: the ring moved by 5 along x, as a property of the mesh
  Mesh with_moved = ring;
  auto moved = with_moved.add_property_map<Mesh::Vertex_index, K::Point_3>("v:moved").first;
  for(auto v : vertices(with_moved))
    moved[v] = with_moved.point(v) + K::Vector_3(5, 0, 0);
  std::vector<SD::Symmetry<K, face_descriptor> > on_moved;
  SD::detect_symmetries(with_moved, std::back_inserter(on_moved), CGAL::parameters::vertex_point_map(moved));
  bool axis_moved = false;
  for(const auto& s : on_moved)
    axis_moved |= is_ring_rotation(s) && std::abs(s.axis()->point().x() - 5) < 0.01 && std::abs(s.axis()->point().y()) < 0.01;
  check(axis_moved, "vertex_point_map: the rotation's axis is that of the moved points (through x = 5)");

  // Surface_mesh on Epeck
  CGAL::Surface_mesh<EK::Point_3> exact_ring;
  CGAL::copy_face_graph(ring, exact_ring);
  std::vector<SD::Symmetry<EK, CGAL::Surface_mesh<EK::Point_3>::Face_index> > exact;
  SD::detect_symmetries(exact_ring, std::back_inserter(exact), CGAL::parameters::random_seed(1));
  check_found(exact, ring, [&](CGAL::Surface_mesh<EK::Point_3>::Face_index f) {
    const auto h = halfedge(f, exact_ring);
    return CGAL::centroid(exact_ring.point(source(h, exact_ring)), exact_ring.point(target(h, exact_ring)),
                          exact_ring.point(target(next(h, exact_ring), exact_ring)));
  }, "Surface_mesh<Epeck>");

  // Polyhedron_3
  typedef CGAL::Polyhedron_3<K> Polyhedron;
  Polyhedron polyhedron;
  CGAL::copy_face_graph(ring, polyhedron);
  std::vector<SD::Symmetry<K, boost::graph_traits<Polyhedron>::face_descriptor> > on_polyhedron;
  SD::detect_symmetries(polyhedron, std::back_inserter(on_polyhedron));
  check_found(on_polyhedron, ring, [](boost::graph_traits<Polyhedron>::face_descriptor f) {
    const auto h = f->halfedge();
    return CGAL::centroid(h->vertex()->point(), h->next()->vertex()->point(), h->next()->next()->vertex()->point());
  }, "Polyhedron_3");

  // Point_set_3 with its normal map: found without named parameters
  typedef CGAL::Point_set_3<K::Point_3> Point_set;
  Point_set points(true);
  for(auto v : vertices(ring))
    points.insert(ring.point(v), CGAL::Polygon_mesh_processing::compute_vertex_normal(v, ring));
  std::vector<SD::Symmetry<K, Point_set::Index> > on_points;
  SD::detect_symmetries(points, std::back_inserter(on_points));
  check_found(on_points, ring, [&](Point_set::Index i) { return points.point(i); }, "Point_set_3");

  // a vector of point-normal pairs with its maps: regions are positions in it
  typedef std::pair<K::Point_3, K::Vector_3> PWN;
  std::vector<PWN> pairs;
  for(Point_set::Index i : points)
    pairs.emplace_back(points.point(i), points.normal(i));
  std::vector<SD::Symmetry<K, std::size_t> > on_pairs;
  SD::detect_symmetries(pairs, std::back_inserter(on_pairs),
                        CGAL::parameters::point_map(CGAL::First_of_pair_property_map<PWN>())
                            .normal_map(CGAL::Second_of_pair_property_map<PWN>()));
  check_found(on_pairs, ring, [&](std::size_t i) { return pairs[i].first; }, "vector of pairs");

  // cancellation through CGAL's callback
  std::vector<SD::Symmetry<K, face_descriptor> > cancelled;
  double reached = 0;
  SD::detect_symmetries(ring, std::back_inserter(cancelled),
                        CGAL::parameters::callback(std::function<bool(double)>([&](double x) {
                          reached = x;
                          return x < 0.3;
                        })));
  check(cancelled.empty() && reached >= 0.3, "cancelled at " + std::to_string(reached) + ": nothing written");

  std::cout << (failures ? "consumer: FAILED" : "consumer: all passed") << std::endl;
  return failures ? 1 : 0;
}
