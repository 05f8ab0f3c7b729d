// detect_symmetries: the package's command-line program. Reads a mesh or a
// point set with normals (.xyz/.pwn/.ply, normals estimated if absent), runs
// the stages of CGAL::Symmetry_detection::detect_symmetries() and writes what
// it found as JSON (doc/Symmetry_detection/result-format.md) and as a table
// on standard output; on request, the regions as PLY and a report as SVG.
//
//   detect_symmetries [INPUT] [--json OUT.json] [--regions OUT.ply] [--regions-dir DIR] [--svg OUT.svg]
//                     [--seed N] [--samples N] [--threads N] [--no-reflections] [--no-orbits] [--no-group]
//                     [--rigid] [--quiet]
//
// With no INPUT it runs on a built-in scene and says which.

#include "read_input.h"     // the input, read and checked
#include "allocation_cap.h" // (while reading it)
#include "default_scene.h"  // the built-in input
#include "write_results.h"  // the table and the JSON

#include <CGAL/Symmetry_detection/write_regions_PLY.h>
#include <CGAL/Symmetry_detection/write_report_SVG.h>

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/extract_symmetries.h>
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
#include <filesystem>
#include <functional>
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
  std::string input, json, regions, regions_dir, svg;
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
    } else if(a == "--regions" || a == "--regions-dir") {
      const char* v = next();
      if(!v)
        fail("option " + a + " needs a " + (a == "--regions" ? "file name" : "directory"));
      (a == "--regions" ? o.regions : o.regions_dir) = v;
    } else if(a == "--svg") {
      const char* v = next();
      if(!v)
        fail("option --svg needs a file name");
      o.svg = v;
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
                   "                         [--regions OUT.ply] [--regions-dir DIR] [--svg OUT.svg]\n"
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

// Writes `text` to `path` (- for standard output), never as a partial file:
// aside, then renamed.
void write_file(const std::string& path, const std::string& text)
{
  if(path == "-") {
    std::cout << text;
    return;
  }
  const std::string temporary = path + ".partial";
  {
    std::ofstream out(temporary);
    if(!(out << text) || !out.flush())
      fail("cannot write " + path);
  }
  if(interrupted)
    std::remove(temporary.c_str());
  stop_if_interrupted();
  if(std::rename(temporary.c_str(), path.c_str()) != 0) {
    std::remove(temporary.c_str());
    fail("cannot write " + path);
  }
}

// --regions: the input with the regions coloured (write_regions_PLY());
// --regions-dir: one such file per symmetry, DIR/symmetry_K.ply (its region
// and image only; its property `symmetry` is then 0)
template <class Input, class InputNamedParameters, class Symmetry>
void write_regions(const Input& input, const InputNamedParameters& input_np, const std::vector<Symmetry>& symmetries,
                   const Options& options)
{
  auto ply = [&](const std::vector<Symmetry>& some) {
    std::ostringstream os(std::ios::binary);
    if(!SD::write_regions_PLY(os, input, some, input_np))
      fail("cannot write the regions");
    return os.str();
  };
  if(!options.regions.empty())
    write_file(options.regions, ply(symmetries));
  if(options.regions_dir.empty())
    return;
  std::error_code error;
  std::filesystem::create_directories(options.regions_dir, error);
  if(error)
    fail("cannot create " + options.regions_dir + ": " + error.message());
  for(std::size_t k = 0; k < symmetries.size(); ++k)
    write_file(options.regions_dir + "/symmetry_" + std::to_string(k) + ".ply", ply({symmetries[k]}));
}

double ms_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// The votes and their modes, kept for the report only (the votes of a
// continuum of near-symmetries take hundreds of MB).
struct Voting
{
  SD::Transformation_cloud cloud;
  std::vector<SD::Cluster> clusters;
};

// The four stages of detect_symmetries() one by one, as it chains them (the
// same symmetries and statistics; a test checks it), each reporting its
// progress in its part of [0, 1]. A cancelled stage ends the program. The
// votes and modes are returned if `keep`, else released.
template <class Input, class NamedParameters, class Symmetry>
Voting detect(const Input& input, const NamedParameters& np, const std::function<bool(double)>& progress,
              bool keep, std::vector<Symmetry>& symmetries, SD::Detection_statistics& stats)
{
  typedef CGAL::Parallel_if_available_tag Tag;
  auto part = [&](double a, double b) {
    return std::function<bool(double)>([&progress, a, b](double x) { return progress(a + (b - a) * x); });
  };
  Voting voting;
  auto t = std::chrono::steady_clock::now();
  const SD::Sample_set samples = SD::sample_surface<Tag>(input, np.callback(part(0., 0.2)));
  const double sampling_ms = ms_since(t);
  stop_if_interrupted();
  t = std::chrono::steady_clock::now();
  voting.cloud = SD::pair_samples<Tag>(samples, np.callback(part(0.2, 0.5)));
  const double pairing_ms = ms_since(t);
  stop_if_interrupted();
  t = std::chrono::steady_clock::now();
  voting.clusters = SD::cluster_transformations<Tag>(voting.cloud, np.callback(part(0.5, 0.7)));
  const double clustering_ms = ms_since(t);
  stop_if_interrupted();
  SD::extract_symmetries<Tag>(input, samples, voting.cloud, voting.clusters, std::back_inserter(symmetries),
                              SD::parameters::statistics(&stats, np.callback(part(0.7, 1.))));
  stats.timings_ms[0] = sampling_ms;
  stats.timings_ms[1] = pairing_ms;
  stats.timings_ms[2] = clustering_ms;
  if(!keep)
    voting = Voting();
  return voting;
}

// --svg: the report of write_report_SVG()
template <class Input, class InputNamedParameters, class Symmetry>
void write_report(const Input& input, const InputNamedParameters& input_np, const std::vector<Symmetry>& symmetries,
                  const Voting& voting, const Options& options)
{
  if(options.svg.empty())
    return;
  std::ostringstream os;
  if(!SD::write_report_SVG(os, input, symmetries, voting.cloud, voting.clusters, input_np))
    fail("cannot write the report");
  write_file(options.svg, os.str());
}

// The stages on `input` (a mesh, or a point set with `input_np` naming its
// maps), the orbits and the group, then the table and the JSON.
template <class Symmetry, class Input, class InputNamedParameters>
void run(const Input& input, const InputNamedParameters& input_np, const Options& options,
         Results<Symmetry, SD::Orbit<K> >& r, std::chrono::steady_clock::time_point start)
{
  int shown = -1;
  const std::function<bool(double)> progress = [&](double x) {
    const int percent = static_cast<int>(100 * x + 0.5);
    if(!options.quiet && percent != shown && isatty_stderr())
      std::fprintf(stderr, "\rdetect_symmetries: %3d%%", percent);
    shown = percent;
    return !interrupted;
  };
  const Voting voting =
      detect(input,
             SD::parameters::rigid_only(options.rigid,
                 SD::parameters::reflections(options.reflections,
                     input_np.number_of_samples(options.samples).random_seed(options.seed))),
             progress, !options.svg.empty(), r.symmetries, r.stats);
  stop_if_interrupted();
  const auto orbits_start = std::chrono::steady_clock::now();
  const std::function<bool(double)> not_interrupted = [](double) { return !interrupted; };
  if(options.orbits) // (a signal cancels it: it writes no orbit, and the program ends below)
    SD::detect_orbits(r.symmetries, std::back_inserter(r.orbits),
                      CGAL::parameters::random_seed(options.seed).callback(not_interrupted));
  r.orbits_ms = ms_since(orbits_start);
  stop_if_interrupted();
  // the point group, after the orbits (whose members index the detected
  // symmetries): its composed elements are appended to the symmetries
  // (a signal cancels it too: its search took seconds on CAD parts)
  const auto group_start = std::chrono::steady_clock::now();
  if(options.group)
    r.group = SD::find_symmetry_group<CGAL::Parallel_if_available_tag>(
        input, r.symmetries, r.stats,
        input_np.random_seed(options.seed).callback(not_interrupted));
  r.group_ms = ms_since(group_start);
  stop_if_interrupted();
  if(!options.quiet && isatty_stderr())
    std::fprintf(stderr, "\n");
  r.total_ms = ms_since(start);
  // the table on standard output, or on standard error when the JSON goes
  // there (`--json -`: only the JSON, parseable, on standard output; the
  // table then stays out with --quiet)
  if(options.json != "-")
    print_table(r, stdout);
  else if(!options.quiet)
    print_table(r, stderr);
  if(!options.json.empty())
    write_file(options.json, results_json(r));
  write_regions(input, input_np, r.symmetries, options);
  write_report(input, input_np, r.symmetries, voting, options);
}

template <class R>
void describe(R& r, const std::string& path, const Options& options, int threads)
{
  r.path = path;
  r.seed = options.seed;
  r.samples = options.samples;
  r.rigid = options.rigid;
  r.reflections = options.reflections;
  r.orbits_asked = options.orbits;
  r.group_asked = options.group;
  r.threads = threads;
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

    if(points.empty()) {
      Results<SD::Symmetry<K, Mesh::Face_index>, SD::Orbit<K> > r;
      describe(r, path, options, threads);
      r.vertices = num_vertices(mesh);
      r.faces = num_faces(mesh);
      run(mesh, CGAL::parameters::default_values(), options, r, start);
    } else {
      Results<SD::Symmetry<K, std::size_t>, SD::Orbit<K> > r;
      describe(r, path, options, threads);
      r.points = points.size();
      run(points,
          CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()),
          options, r, start);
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
