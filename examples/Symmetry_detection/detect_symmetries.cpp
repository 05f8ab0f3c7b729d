// detect_symmetries: the package's command-line program. Reads a mesh or a
// point set with normals (.xyz/.pwn/.ply, normals estimated if absent), runs
// CGAL::Symmetry_detection::detect_symmetries() and writes what it found as
// JSON (doc/Symmetry_detection/result-format.md) and as a table on standard output.
//
//   detect_symmetries [INPUT] [--json OUT.json] [--seed N] [--samples N]
//                     [--threads N] [--no-reflections] [--no-orbits] [--no-group] [--rigid] [--quiet]
//
// With no INPUT it runs on a built-in scene and says which.

#include "read_input.h"     // the input, read and checked
#include "allocation_cap.h" // (while reading it)

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>
#include <CGAL/exceptions.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/info.h>
#endif

#include <array>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <limits>
#include <new>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

using namespace detect_symmetries_program;

namespace {

struct Options
{
  std::string input, json;
  unsigned seed = 0;
  std::size_t samples = SD::parameters::defaults::number_of_samples;
  int threads = 0;
  bool reflections = true, orbits = true, group = true, rigid = false, quiet = false;
};

bool isatty_stderr() { return ::isatty(2) == 1; }

// Ctrl-C (SIGINT) or SIGTERM cancels the detection through its callback; the
// program then ends with a one-line message and writes no output. A second
// signal ends it at once (the default action): its output files are written
// aside and renamed, so it leaves none half-written either.
volatile std::sig_atomic_t interrupted = 0;

extern "C" void on_interrupt(int signal)
{
  interrupted = 1;
  std::signal(signal, SIG_DFL);
}

void stop_if_interrupted()
{
  if(!interrupted)
    return;
  std::fprintf(stderr, "%sdetect_symmetries: interrupted, nothing written\n", isatty_stderr() ? "\n" : "");
  std::exit(130);
}

// (C stdio: std::cerr is held back while CGAL's readers run)
[[noreturn]] void fail(const std::string& message)
{
  std::fprintf(stderr, "detect_symmetries: %s\n", message.c_str());
  std::exit(1);
}

// The whole of `text` as a non-negative integer of at most `largest` (the
// stream alone would wrap "-5" to a huge unsigned value).
template <class T>
T number(const std::string& flag, const char* text, T largest = (std::numeric_limits<T>::max)())
{
  const std::string digits = text ? text : "";
  std::istringstream in(digits);
  T value;
  if(digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos || !(in >> value) || !in.eof())
    fail("option " + flag + " needs a non-negative integer");
  if(value > largest)
    fail("option " + flag + " must be at most " + std::to_string(largest));
  return value;
}

Options parse(int argc, char** argv)
{
  Options o;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    if(a == "--json") {
      const char* v = next();
      if(!v)
        fail("option --json needs a file name (or - for standard output)");
      o.json = v;
    } else if(a == "--seed")
      o.seed = number<unsigned>(a, next());
    else if(a == "--samples") // pairing is quadratic in them: 10,000 took 39 s on an 89k-face mesh
      o.samples = number<std::size_t>(a, next(), 100000);
    else if(a == "--threads") // 0: as many as the machine has
      o.threads = number<int>(a, next(), 1024);
    else if(a == "--no-reflections")
      o.reflections = false;
    else if(a == "--no-orbits")
      o.orbits = false;
    else if(a == "--no-group")
      o.group = false;
    else if(a == "--rigid")
      o.rigid = true;
    else if(a == "--quiet")
      o.quiet = true;
    else if(a == "--help" || a == "-h") {
      std::cout << "usage: detect_symmetries [INPUT.off|.ply|.obj|.stl|.xyz|.pwn] [--json OUT.json|-] [--seed N] [--samples N]\n"
                   "                         [--threads N] [--no-reflections] [--no-orbits] [--no-group] [--rigid] [--quiet]\n";
      std::exit(0);
    } else if(!a.empty() && a[0] == '-')
      fail("unknown option " + a + " (see --help)");
    else if(o.input.empty())
      o.input = a;
    else
      fail("more than one input given");
  }
  if(o.samples < 10)
    fail("--samples must be at least 10");
  return o;
}

// The built-in scene: an asymmetric bumpy ball (a sphere densely covered with
// random smooth bumps, so no piece of it is symmetric to another), a copy
// moved by a screw, and a mirror image: a screw and a reflection to find.
Mesh default_scene()
{
  const int nu = 128, nv = 64;
  std::mt19937_64 gen(2016);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> height(0.1, 0.3);
  std::vector<std::pair<Eigen::Vector3d, double> > bumps;
  for(int k = 0; k < 80; ++k)
    bumps.emplace_back(Eigen::Vector3d(normal(gen), normal(gen), normal(gen)).normalized(),
                       height(gen) * (k % 2 ? 1. : -0.6));
  auto ball_point = [&](double theta, double phi) {
    const Eigen::Vector3d x(std::cos(phi) * std::cos(theta), std::cos(phi) * std::sin(theta), std::sin(phi));
    double r = 1.;
    for(const auto& b : bumps)
      r += b.second * std::exp(-(x - b.first).squaredNorm() / 0.12);
    return Eigen::Vector3d(r * x);
  };
  const Eigen::Matrix3d R = Eigen::AngleAxisd(1.1, Eigen::Vector3d(1, 2, 2).normalized()).toRotationMatrix();
  Mesh scene;
  for(int copy = 0; copy < 3; ++copy) {
    auto place = [&](Eigen::Vector3d p) {
      if(copy == 1)
        p = R * p + Eigen::Vector3d(4, 1, 0);
      if(copy == 2)
        p = Eigen::Vector3d(p.x(), -p.y() - 4, p.z()); // mirror image through y = -2
      return scene.add_vertex(K::Point_3(p.x(), p.y(), p.z()));
    };
    const bool flip = copy == 2; // keep the mirror image's normals outward
    auto face = [&](Mesh::Vertex_index a, Mesh::Vertex_index b, Mesh::Vertex_index c) {
      flip ? scene.add_face(a, c, b) : scene.add_face(a, b, c);
    };
    const Mesh::Vertex_index south = place(Eigen::Vector3d(ball_point(0, -CGAL_PI / 2)));
    std::vector<Mesh::Vertex_index> ring;
    for(int j = 1; j < nv; ++j)
      for(int i = 0; i < nu; ++i)
        ring.push_back(place(ball_point(2 * CGAL_PI * i / nu, -CGAL_PI / 2 + CGAL_PI * j / nv)));
    const Mesh::Vertex_index north = place(Eigen::Vector3d(ball_point(0, CGAL_PI / 2)));
    auto at = [&](int j, int i) { return ring[(j - 1) * nu + (i % nu)]; };
    for(int i = 0; i < nu; ++i) {
      face(south, at(1, i + 1), at(1, i));
      face(north, at(nv - 1, i), at(nv - 1, i + 1));
    }
    for(int j = 1; j < nv - 1; ++j)
      for(int i = 0; i < nu; ++i) {
        face(at(j, i), at(j, i + 1), at(j + 1, i + 1));
        face(at(j, i), at(j + 1, i + 1), at(j + 1, i));
      }
  }
  return scene;
}

// ---- JSON ---------------------------------------------------------------------

std::string num(double x)
{
  if(!std::isfinite(x))
    return "null";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", x);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) { return "[" + num(v.x()) + ", " + num(v.y()) + ", " + num(v.z()) + "]"; }

std::string matrix(const Eigen::Matrix4d& m)
{
  std::string s = "[";
  for(int i = 0; i < 4; ++i) {
    s += i ? ", [" : "[";
    for(int j = 0; j < 4; ++j)
      s += (j ? ", " : "") + num(i == 3 ? (j == 3 ? 1. : 0.) : m(i, j));
    s += "]";
  }
  return s + "]";
}

std::string quoted(const std::string& text)
{
  std::string s = "\"";
  for(char c : text) {
    if(c == '"' || c == '\\')
      s += '\\';
    if(static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      s += buffer;
    } else
      s += c;
  }
  return s + "\"";
}

} // namespace

int main(int argc, char** argv)
{
  const Options options = parse(argc, argv);
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  const auto start = std::chrono::steady_clock::now();
  try {
    Mesh mesh;
    Point_set points;
    std::string path = options.input;
    if(path.empty()) {
      path = "built-in: an asymmetric bumpy ball, a copy moved by a screw, and a mirror image through y = -2";
      if(!options.quiet)
        std::cerr << "detect_symmetries: no input given, running on the " << path << std::endl;
      mesh = default_scene();
    } else {
      read_input(path, mesh, points, options.quiet);
      check_extent(path, mesh, points);
    }
    stop_if_interrupted();

    int threads = options.threads > 0 ? options.threads
                                      : static_cast<int>((std::max)(1u, std::thread::hardware_concurrency()));
#ifdef CGAL_LINKED_WITH_TBB
    if(options.threads == 0)
      threads = tbb::info::default_concurrency();
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
#else
    threads = 1; // built without TBB: the stages run sequentially
#endif

    int shown = -1;
    const std::function<bool(double)> progress = [&](double x) {
      const int percent = static_cast<int>(100 * x + 0.5);
      if(!options.quiet && percent != shown && isatty_stderr())
        std::fprintf(stderr, "\rdetect_symmetries: %3d%%", percent);
      shown = percent;
      return !interrupted;
    };
    std::vector<SD::Symmetry> symmetries;
    SD::Detection_statistics stats;
    const auto np = SD::parameters::rigid_only(
        options.rigid, SD::parameters::reflections(options.reflections, CGAL::parameters::number_of_samples(options.samples)
                                                                              .random_seed(options.seed)
                                                                              .callback(progress)));
    if(points.empty())
      SD::detect_symmetries<CGAL::Parallel_if_available_tag>(mesh, std::back_inserter(symmetries), np, &stats);
    else
      SD::detect_symmetries<CGAL::Parallel_if_available_tag>(
          points, std::back_inserter(symmetries),
          np.point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()),
          &stats);
    stop_if_interrupted();
    std::vector<SD::Orbit> orbits;
    const auto orbits_start = std::chrono::steady_clock::now();
    if(options.orbits)
      SD::find_orbits(symmetries, stats, std::back_inserter(orbits), CGAL::parameters::random_seed(options.seed));
    const double orbits_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - orbits_start).count();
    // the point group, after the orbits (whose members index the detected
    // symmetries): its composed elements are appended to the symmetries
    // (a signal cancels it too: its search took seconds on CAD parts)
    SD::Symmetry_group group;
    const auto group_start = std::chrono::steady_clock::now();
    const auto group_np = CGAL::parameters::random_seed(options.seed).callback(
        std::function<bool(double)>([](double) { return !interrupted; }));
    if(options.group && points.empty())
      group = SD::find_symmetry_group<CGAL::Parallel_if_available_tag>(mesh, symmetries, stats, group_np);
    else if(options.group)
      group = SD::find_symmetry_group<CGAL::Parallel_if_available_tag>(
          points, symmetries, stats,
          group_np.point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
    const double group_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - group_start).count();
    stop_if_interrupted();
    if(!options.quiet && isatty_stderr())
      std::fprintf(stderr, "\n");
    const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();

    // ---- summary table
    const std::string size = points.empty() ? std::to_string(num_vertices(mesh)) + " vertices, " +
                                                  std::to_string(num_faces(mesh)) + " faces"
                                            : std::to_string(points.size()) + " points";
    std::printf("%s: %s; %zu samples (%zu at corners), %zu votes, %zu clusters, %.0f ms\n", path.c_str(), size.c_str(),
                stats.samples, stats.corner_samples, stats.transformations, stats.clusters, total_ms);
    std::printf("noise level %.2e of the diagonal (jet fits on %zu points), tolerance %.2e\n",
                stats.bbox_diagonal > 0 ? stats.noise_level / stats.bbox_diagonal : 0., stats.number_of_neighbors,
                stats.bbox_diagonal > 0 ? stats.tolerance / stats.bbox_diagonal : 0.);
    std::printf("%3s  %-16s %6s %9s %8s  %s\n", "id", "type", "votes", "rms_rel", "area", "axis / plane / vector");
    for(std::size_t k = 0; k < symmetries.size(); ++k) {
      const SD::Symmetry& s = symmetries[k];
      char geometry[200] = "";
      if(s.has_plane)
        std::snprintf(geometry, sizeof geometry, "plane n=(%.3f %.3f %.3f) through (%.3g %.3g %.3g)", s.plane_normal.x(),
                      s.plane_normal.y(), s.plane_normal.z(), s.plane_point.x(), s.plane_point.y(), s.plane_point.z());
      else if(s.has_axis)
        std::snprintf(geometry, sizeof geometry, "axis d=(%.3f %.3f %.3f) through (%.3g %.3g %.3g), %.1f deg",
                      s.axis_direction.x(), s.axis_direction.y(), s.axis_direction.z(), s.axis_point.x(),
                      s.axis_point.y(), s.axis_point.z(), s.angle * 180 / CGAL_PI);
      else
        std::snprintf(geometry, sizeof geometry, "vector (%.3g %.3g %.3g)", s.vector.x(), s.vector.y(), s.vector.z());
      std::printf("%3zu  %-16s %6s %9.2e %7.1f%%  %s%s\n", k, SD::to_string(s.kind).c_str(),
                  s.composed ? "comp." : std::to_string(s.votes).c_str(), s.rms_error_rel, 100 * s.area_rel, geometry,
                  std::abs(s.scale - 1) > 1e-2 ? (" scale " + std::to_string(s.scale)).c_str() : "");
    }
    if(symmetries.empty())
      std::printf("no symmetry found\n");
    if(options.orbits) {
      std::printf("%3s  %-13s %3s %6s %6s  %s\n", "id", "orbit", "dim", "order", "votes", "generator / members");
      for(std::size_t k = 0; k < orbits.size(); ++k) {
        const SD::Orbit& o = orbits[k];
        char geometry[200] = "";
        if(o.kind == SD::Orbit_kind::rotational || o.kind == SD::Orbit_kind::helical)
          std::snprintf(geometry, sizeof geometry, "axis d=(%.3f %.3f %.3f) through (%.3g %.3g %.3g), %s%.2f deg",
                        o.axis_direction.x(), o.axis_direction.y(), o.axis_direction.z(), o.axis_point.x(),
                        o.axis_point.y(), o.axis_point.z(), o.continuous ? "continuous, " : "", o.angle * 180 / CGAL_PI);
        else
          std::snprintf(geometry, sizeof geometry, "step (%.3g %.3g %.3g)%s", o.step.x(), o.step.y(), o.step.z(),
                        o.dimension > 1 ? " and more" : "");
        std::string members;
        for(std::size_t m : o.members)
          members += (members.empty() ? "" : ",") + std::to_string(m);
        std::printf("%3zu  %-13s %3zu %6s %6zu  %s; members %s\n", k, SD::to_string(o.kind).c_str(), o.dimension,
                    o.continuous ? "-" : std::to_string(o.order).c_str(), o.votes, geometry, members.c_str());
      }
      if(orbits.empty())
        std::printf("no orbit found\n");
    }

    if(options.group) {
      std::string generators;
      for(std::size_t g : group.generators)
        generators += (generators.empty() ? "" : ",") + std::to_string(g);
      std::size_t composed = 0;
      for(const SD::Symmetry& s : symmetries)
        composed += s.composed ? 1 : 0;
      std::printf("group %s: %s%zu elements about (%.3g %.3g %.3g), generators %s; %zu found by composition (comp.)\n",
                  group.name.c_str(), group.continuous ? "continuous, " : "", group.order, group.center.x(),
                  group.center.y(), group.center.z(), generators.empty() ? "none" : generators.c_str(), composed);
    }

    if(options.json.empty())
      return 0;
    // ---- JSON (result-format.md)
    std::ostringstream j;
    // the metric the detection clusters with (its weights and regulariser)
    const SD::Adjoint_invariant_metric<> metric(1, 1, SD::parameters::defaults::clustering_gamma, SD::parameters::defaults::clustering_epsilon);
    j << "{\n  \"input\": {\"path\": " << quoted(path) << ", \"vertices\": " << num_vertices(mesh)
      << ", \"faces\": " << num_faces(mesh) << ", \"points\": " << points.size() << ", \"bbox_diagonal\": " << num(stats.bbox_diagonal)
      << "},\n";
    j << "  \"parameters\": {\"seed\": " << options.seed << ", \"samples\": " << options.samples
      << ", \"alpha\": " << num(metric.alpha()) << ", \"beta\": " << num(metric.beta()) << ", \"gamma\": "
      << num(metric.gamma()) << ", \"epsilon\": " << num(SD::parameters::defaults::clustering_epsilon) << ", \"kernel_size\": "
      << num(stats.kernel_size) << ", \"kernel_size_ratio\": " << num(SD::parameters::defaults::kernel_size_ratio)
      << ", \"rigid_only\": " << (options.rigid ? "true" : "false")
      << ", \"reflections\": " << (options.reflections ? "true" : "false") << ", \"orbits\": "
      << (options.orbits ? "true" : "false") << ", \"group\": " << (options.group ? "true" : "false")
      << ", \"global_area_ratio\": " << num(SD::parameters::defaults::global_area_ratio)
      << ", \"umbilic_ratio\": " << num(SD::parameters::defaults::umbilic_ratio)
      << ", \"flatness_threshold\": " << num(SD::parameters::defaults::flatness_threshold)
      << ", \"number_of_neighbors\": " << stats.number_of_neighbors
      << ", \"curvature_tolerance\": " << num(SD::parameters::defaults::curvature_tolerance)
      << ", \"alignment_tolerance\": " << num(SD::parameters::defaults::alignment_tolerance)
      << ", \"minimum_area_ratio\": " << num(SD::parameters::defaults::minimum_area_ratio)
      << ", \"input_scale\": " << num(stats.scale) << ", \"noise_level\": " << num(stats.noise_level)
      << ", \"tolerance\": " << num(stats.tolerance)
      << ", \"reference_reflection\": " << matrix(stats.reference_reflection) << "},\n";
    j << "  \"statistics\": {\"samples\": " << stats.samples << ", \"corner_samples\": " << stats.corner_samples
      << ", \"pairs\": " << stats.pairs
      << ", \"transformations\": " << stats.transformations << ", \"clusters\": " << stats.clusters
      << ", \"threads\": " << threads << "},\n";
    j << "  \"timings_ms\": {\"sampling\": " << num(stats.timings_ms[0]) << ", \"pairing\": " << num(stats.timings_ms[1])
      << ", \"clustering\": " << num(stats.timings_ms[2]) << ", \"orbits\": " << num(orbits_ms) << ", \"group\": " << num(group_ms) << ", \"extraction\": "
      << num(stats.timings_ms[3]) << ", \"total\": " << num(total_ms) << "},\n";
    j << "  \"symmetries\": [";
    for(std::size_t k = 0; k < symmetries.size(); ++k) {
      const SD::Symmetry& s = symmetries[k];
      j << (k ? ",\n" : "\n") << "    {\"id\": " << k << ", \"type\": " << quoted(SD::to_string(s.kind))
        << ", \"matrix\": " << matrix(s.matrix) << ", \"log\": [";
      for(int i = 0; i < 7; ++i)
        j << (i ? ", " : "") << num(s.log[i]);
      j << "], \"scale\": " << num(s.scale) << ", \"votes\": " << s.votes << ", \"rms_error_rel\": "
        << num(s.rms_error_rel) << ", \"region\": {\"faces\": " << s.region_faces.size() << ", \"area_rel\": "
        << num(s.area_rel) << "}, \"composed\": " << (s.composed ? "true" : "false");
      if(s.has_axis)
        j << ", \"axis\": {\"point\": " << vec(s.axis_point) << ", \"direction\": " << vec(s.axis_direction)
          << ", \"angle_deg\": " << num(s.angle * 180 / CGAL_PI) << "}";
      if(s.has_plane)
        j << ", \"plane\": {\"point\": " << vec(s.plane_point) << ", \"normal\": " << vec(s.plane_normal) << "}";
      if(s.kind == SD::Symmetry_kind::translation || s.kind == SD::Symmetry_kind::screw ||
         s.kind == SD::Symmetry_kind::glide_reflection || s.kind == SD::Symmetry_kind::point_reflection)
        j << ", \"vector\": " << vec(s.vector);
      j << "}";
    }
    j << (symmetries.empty() ? "" : "\n  ") << "],\n  \"orbits\": [";
    for(std::size_t k = 0; k < orbits.size(); ++k) {
      const SD::Orbit& o = orbits[k];
      j << (k ? ",\n" : "\n") << "    {\"id\": " << k << ", \"kind\": " << quoted(SD::to_string(o.kind))
        << ", \"dimension\": " << o.dimension << ", \"generators\": [";
      for(std::size_t g = 0; g < o.generators.size(); ++g)
        j << (g ? ", " : "") << matrix(o.generators[g]);
      j << "], \"order\": " << (o.continuous ? std::string("null") : std::to_string(o.order))
        << ", \"continuous\": " << (o.continuous ? "true" : "false") << ", \"members\": [";
      for(std::size_t m = 0; m < o.members.size(); ++m)
        j << (m ? ", " : "") << o.members[m];
      j << "], \"coefficients\": [";
      for(std::size_t m = 0; m < o.coefficients.size(); ++m) {
        j << (m ? ", [" : "[");
        for(std::size_t c = 0; c < o.coefficients[m].size(); ++c)
          j << (c ? ", " : "") << o.coefficients[m][c];
        j << "]";
      }
      j << "], \"votes\": " << o.votes << ", \"angle_deg\": " << num(o.angle * 180 / CGAL_PI);
      if(o.kind == SD::Orbit_kind::rotational || o.kind == SD::Orbit_kind::helical)
        j << ", \"axis\": {\"point\": " << vec(o.axis_point) << ", \"direction\": " << vec(o.axis_direction) << "}";
      j << ", \"step\": " << vec(o.step) << "}";
    }
    j << (orbits.empty() ? "" : "\n  ") << "]";
    if(options.group) {
      j << ",\n  \"group\": {\"name\": " << quoted(group.name) << ", \"order\": " << group.order
        << ", \"continuous\": " << (group.continuous ? "true" : "false") << ", \"center\": " << vec(group.center)
        << ", \"generators\": [";
      for(std::size_t g = 0; g < group.generators.size(); ++g)
        j << (g ? ", " : "") << group.generators[g];
      j << "], \"elements\": [";
      for(std::size_t e = 0; e < group.elements.size(); ++e) {
        const SD::Symmetry_group::Element& x = group.elements[e];
        j << (e ? ",\n" : "\n") << "    {\"symmetry\": " << x.symmetry << ", \"inverse\": " << (x.inverse ? "true" : "false")
          << ", \"type\": " << quoted(SD::to_string(symmetries[x.symmetry].kind)) << ", \"matrix\": " << matrix(x.matrix) << "}";
      }
      j << (group.elements.empty() ? "" : "\n  ") << "]}";
    }
    j << "\n}\n";
    if(options.json == "-") {
      std::cout << j.str();
    } else {
      // never a partial file: write aside, then rename
      const std::string temporary = options.json + ".partial";
      {
        std::ofstream out(temporary);
        if(!(out << j.str()) || !out.flush())
          fail("cannot write " + options.json);
      }
      if(interrupted)
        std::remove(temporary.c_str());
      stop_if_interrupted();
      if(std::rename(temporary.c_str(), options.json.c_str()) != 0) {
        std::remove(temporary.c_str());
        fail("cannot write " + options.json);
      }
    }
  } catch(const std::bad_alloc&) {
    fail("out of memory (fewer --samples need less)");
  } catch(const CGAL::Failure_exception& e) {
    // a debug build's precondition (what() spans five lines)
    fail(e.message().empty() ? "CGAL " + e.expression() + " failed" : e.message());
  } catch(const std::exception& e) {
    fail(e.what());
  }
  return 0;
}
