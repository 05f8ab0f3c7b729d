// How soon detect_symmetries() returns once its `callback` asks it to stop
// (all threads, default settings). For each input: one run that records
// every call of the callback (the largest gap between two calls, and the
// progress where it ends, bound the wait for the next chance to stop), then
// runs cancelled at 5%, 15%, ..., 95% of the uncancelled run's time (every
// call of the callback from that moment on returns false): the latency is
// the time from that moment to the function's return, and the symmetries
// the cancelled runs output (those extracted before the request: none
// before the extraction). Inputs: a CGAL mesh (default refined_elephant.off, 89k
// faces), a ring of 8 copies of a blob, and a wavy height field of 1M faces.
// Then the same for find_symmetry_group() after a detection, on CGAL meshes
// whose group takes long (pinion.off, cube-meshed.off): the output of a
// cancelled search is its elements and the composed symmetries it appended.
// Usage: benchmark_cancellation [mesh.off | --groups]   (--groups: the group rows only)
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>

#include "results.h" // the tests' view of the results
#include "scenes.h" // the tests' procedural meshes
#include "wavy_height_field.h"
#include "test_util.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

using sd_test::Mesh;
namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Parallel_if_available_tag Par;
typedef std::chrono::steady_clock Clock;

static double ms(Clock::time_point a, Clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// one uncancelled run of `run` (a call given a callback): the callback's
// calls (time, progress) and the total
template <class Run>
static double record(const Run& run, std::vector<std::pair<double, double> >& calls)
{
  const auto t0 = Clock::now();
  run(std::function<bool(double)>([&](double x) {
    calls.emplace_back(ms(t0, Clock::now()), x);
    return true;
  }));
  return ms(t0, Clock::now());
}

// one run cancelled after `after` ms: the time from then to the return (0 if
// it ended before), and whether it was refused
template <class Run>
static double latency(const Run& run, double after, bool& refused)
{
  const auto t0 = Clock::now();
  refused = false;
  run(std::function<bool(double)>([&](double) {
    refused = refused || ms(t0, Clock::now()) >= after;
    return !refused;
  }));
  return (std::max)(0., ms(t0, Clock::now()) - after);
}

// one row of the table: `record` is an uncancelled run, `latency` one
// cancelled after some ms (and what it output)
template <class Record, class Latency>
static void print_row(const std::string& name, const Mesh& m, const Record& record, const Latency& latency)
{
  std::vector<std::pair<double, double> > calls;
  const double total = record(calls);
  double gap = calls.empty() ? total : calls.front().first, gap_at = 0.;
  for(std::size_t k = 1; k < calls.size(); ++k)
    if(calls[k].first - calls[k - 1].first > gap) {
      gap = calls[k].first - calls[k - 1].first;
      gap_at = calls[k].second;
    }
  std::vector<double> waits;
  std::size_t leaked = 0;
  for(int k = 0; k < 10; ++k) {
    std::size_t found = 0;
    waits.push_back(latency(total * (0.05 + 0.1 * k), found));
    leaked += found;
  }
  std::sort(waits.begin(), waits.end());
  std::printf("%-26s %9zu %9.0f %7zu %9.1f %6.2f %9.1f %9.1f %7zu\n", name.c_str(),
              static_cast<std::size_t>(num_faces(m)), total, calls.size(), gap, gap_at, waits[waits.size() / 2],
              waits.back(), leaked);
}

static void row(const std::string& name, const Mesh& m)
{
  std::vector<sd_test::Symmetry> found;
  auto run = [&](const std::function<bool(double)>& callback) {
    found.clear();
    SD::detect_symmetries<Par>(m, std::back_inserter(found), CGAL::parameters::callback(callback));
  };
  print_row(name, m, [&](std::vector<std::pair<double, double> >& calls) { return record(run, calls); },
            [&](double after, std::size_t& output) {
              bool refused;
              const double wait = latency(run, after, refused);
              output = refused ? found.size() : 0;
              return wait;
            });
}

static void group_row(const std::string& file)
{
  Mesh m;
  if(!CGAL::IO::read_polygon_mesh(std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/" + file, m) || is_empty(m)) {
    std::fprintf(stderr, "benchmark_cancellation: cannot read %s\n", file.c_str());
    return;
  }
  std::vector<sd_test::Symmetry> detected;
  SD::Detection_statistics stats;
  SD::detect_symmetries<Par>(m, std::back_inserter(detected), SD::parameters::statistics(&stats));
  std::vector<sd_test::Symmetry> symmetries;
  sd_test::Symmetry_group group;
  auto run = [&](const std::function<bool(double)>& callback) {
    symmetries = detected;
    group = SD::find_symmetry_group<Par>(m, symmetries, stats, CGAL::parameters::callback(callback));
  };
  print_row(file + " (group)", m, [&](std::vector<std::pair<double, double> >& calls) { return record(run, calls); },
            [&](double after, std::size_t& output) {
              bool refused;
              const double wait = latency(run, after, refused);
              output = refused ? group.elements().size() + (symmetries.size() - detected.size()) : 0;
              return wait;
            });
}

int main(int argc, char** argv)
{
  const bool groups_only = argc > 1 && std::string(argv[1]) == "--groups";
  const std::string path = argc > 1 && !groups_only ? argv[1] : std::string(SYMMETRY_DETECTION_DATA_DIR) + "/meshes/refined_elephant.off";
  Mesh input;
  if(!groups_only && (!CGAL::IO::read_polygon_mesh(path, input) || is_empty(input))) {
    std::fprintf(stderr, "benchmark_cancellation: cannot read %s\n", path.c_str());
    return 1;
  }
  std::printf("%-26s %9s %9s %7s %9s %6s %9s %9s %7s\n", "input", "faces", "run ms", "calls", "gap ms", "at",
              "median ms", "worst ms", "output");
  const char* const group_files[] = {"pinion.off", "cube-meshed.off"};
  if(groups_only) {
    for(const char* file : group_files)
      group_row(file);
    return 0;
  }
  row(path.substr(path.find_last_of('/') + 1), input);
  sd_test::Random rnd(48);
  row("ring of 8 blobs", sd_test::copies(sd_test::blob(49, 96, 48),
                                         sd_test::powers(sd_test::screw(Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, 0),
                                                                        M_PI / 4, 0),
                                                         8, sd_test::rigid(rnd.rotation(), Eigen::Vector3d(4, 0, 0)))));
  row("wavy 707x707", wavy_height_field(707));
  for(const char* file : group_files)
    group_row(file);
  return 0;
}
