// The inputs that make the detection work hardest, at growing sizes (all
// threads, default settings): a continuum of exact symmetries (a flat
// square sheet, a sphere, an open cylinder: every pair of samples agrees),
// near-symmetries everywhere (a wavy height field), nothing to find (random
// points with random normals, a soup of random triangles). Each run is a
// child process, so that its peak memory is its own (wait4's maximum
// resident set); it prints the wall time of each stage, the votes and what
// was found, and is stopped after `limit` seconds.
// Usage: benchmark_worst_cases [MAX_FACES (default 1000000)] [LIMIT_SECONDS (default 600)]
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "results.h" // the tests' view of the results
#include "scenes.h" // the tests' procedural meshes
#include "wavy_height_field.h" // and height_field()

#include <CGAL/property_map.h>

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <random>
#include <string>
#include <vector>

using sd_test::K;
using sd_test::Mesh;
namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;
typedef std::pair<K::Point_3, K::Vector_3> Point_with_normal;

namespace {

// an n x n grid of the unit square, flat: 2 n^2 triangles
Mesh flat_sheet(int n)
{
  return height_field(n, [](double, double) { return 0.; });
}

// an open cylinder of radius 1 and height 2, nu around by nv along: 2 nu nv triangles
Mesh open_cylinder(int nu, int nv)
{
  Mesh m;
  std::vector<Mesh::Vertex_index> v;
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const double a = 2 * M_PI * i / nu;
      v.push_back(m.add_vertex(K::Point_3(std::cos(a), std::sin(a), -1. + 2. * j / nv)));
    }
  for(int j = 0; j < nv; ++j)
    for(int i = 0; i < nu; ++i) {
      const int a = j * nu + i, b = j * nu + (i + 1) % nu, c = a + nu, d = b + nu;
      m.add_face(v[a], v[b], v[d]);
      m.add_face(v[a], v[d], v[c]);
    }
  return m;
}

// A vector of three draws of `d` (sd_test::random_vector(): the same under every compiler).
template <class Distribution>
K::Vector_3 random_vector(Distribution& d, std::mt19937& rng)
{
  const Eigen::Vector3d v = sd_test::random_vector(d, rng);
  return K::Vector_3(v.x(), v.y(), v.z());
}

// n random triangles in the unit cube, each of its own three vertices
Mesh triangle_soup(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  Mesh m;
  for(int k = 0; k < n; ++k) {
    const K::Point_3 a = CGAL::ORIGIN + random_vector(u, rng);
    const K::Vector_3 e = random_vector(u, rng) - K::Vector_3(0.5, 0.5, 0.5);
    const K::Vector_3 f = random_vector(u, rng) - K::Vector_3(0.5, 0.5, 0.5);
    const auto vf = m.add_vertex(a + 0.05 * f), ve = m.add_vertex(a + 0.05 * e), va = m.add_vertex(a); // (GCC's order)
    m.add_face(va, ve, vf);
  }
  return m;
}

// n random points in the unit cube with random unit normals
std::vector<Point_with_normal> random_points(int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0., 1.);
  std::normal_distribution<double> g;
  std::vector<Point_with_normal> points;
  for(int k = 0; k < n; ++k) {
    K::Vector_3 normal = random_vector(g, rng);
    normal = normal / std::sqrt(normal.squared_length());
    points.emplace_back(CGAL::ORIGIN + random_vector(u, rng), normal);
  }
  return points;
}

struct Run
{
  std::size_t symmetries = 0, global = 0;
  SD::Detection_statistics stats;
};

template <class Input, class NamedParameters>
Run detect(const Input& input, const NamedParameters& np)
{
  Run run;
  std::vector<typename sd_test::Symmetry_of<Input>::type> found;
  SD::detect_symmetries<Par>(input, std::back_inserter(found), SD::parameters::statistics(&run.stats, np));
  run.symmetries = found.size();
  for(const auto& s : found)
    run.global += s.area_ratio() >= 0.85;
  return run;
}

// runs `work` in a child process, stopped after `limit` seconds; prints its line
void measure(const std::string& name, std::size_t size, const std::function<Run()>& work, unsigned limit)
{
  std::fflush(stdout);
  const auto t0 = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if(pid == 0) {
    alarm(limit);
    const Run r = work();
    const auto& t = r.stats.timings_ms;
    std::printf("%-16s %9zu %9.0f %9.0f %9.0f %9.0f %9.0f %10zu %5zu %5zu", name.c_str(), size, t[0], t[1], t[2], t[3],
                t[0] + t[1] + t[2] + t[3], r.stats.transformations, r.symmetries, r.global);
    std::fflush(stdout);
    std::_Exit(0);
  }
  int status = 0;
  struct rusage usage;
  wait4(pid, &status, 0, &usage);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(WIFSIGNALED(status))
    std::printf("%-16s %9zu  stopped after %.0f s (signal %d)", name.c_str(), size, wall, WTERMSIG(status));
  std::printf(" %8.1f %7.0f\n", wall, usage.ru_maxrss / 1024.);
}

} // namespace

int main(int argc, char** argv)
{
  const std::size_t max_faces = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 1000000;
  const unsigned limit = argc > 2 ? static_cast<unsigned>(std::strtoul(argv[2], nullptr, 10)) : 600;
  std::printf("(ms per stage of detect_symmetries; wall s of the child, building its input included; peak MB)\n");
  std::printf("%-16s %9s %9s %9s %9s %9s %9s %10s %5s %5s %8s %7s\n", "input", "size", "sampling", "pairing",
              "clustering", "extraction", "total", "votes", "found", "glob.", "wall", "MB");
  const auto np = CGAL::parameters::default_values();
  const auto pnp = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                       .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  for(std::size_t faces = 10000; faces <= max_faces; faces *= 10) {
    const int n = static_cast<int>(std::lround(std::sqrt(faces / 2.)));
    measure("flat sheet", 2 * n * n, [&] { return detect(flat_sheet(n), np); }, limit);
    const int nv = static_cast<int>(std::lround(std::sqrt(faces / 2. / M_PI)));
    const int nu = static_cast<int>(std::lround(faces / 2. / nv));
    measure("open cylinder", 2 * nu * nv, [&] { return detect(open_cylinder(nu, nv), np); }, limit);
    const int su = static_cast<int>(std::lround(std::sqrt(double(faces)))); // sphere(r, nu, nv): about 2 nu nv triangles
    measure("sphere", 2 * su * (su / 2), [&] { return detect(sd_test::sphere(1., su, su / 2), np); }, limit);
    measure("wavy sheet", 2 * n * n, [&] { return detect(wavy_height_field(n), np); }, limit);
    measure("triangle soup", faces, [&] { return detect(triangle_soup(static_cast<int>(faces), 1), np); }, limit);
    measure("random points", faces, [&] { return detect(random_points(static_cast<int>(faces), 2), pnp); }, limit);
  }
  return 0;
}
