// Reproduces the experiments of Shi, Alliez, Desbrun, Bao and Huang (SGP
// 2016) with this package, side by side with the R^7 baseline of Mitra et
// al. 2006, and writes the tables (Markdown) and plots (SVG) into one
// directory, with a README.md that puts each next to the paper's claim:
//   reproduce_paper [--quick] [--out DIR] [--only K]
// (default DIR: reproduction). --quick runs a small configuration of every
// experiment (fewer scenes, sizes and levels), writing the same files;
// --only K runs the K-th experiment alone (1 to 5), writes its plots and
// prints its results instead of the README. The models come from CGAL's
// data set (CGAL_DATA_DIR) or are generated.
#include "reproduction/copies_experiment.h"
#include "reproduction/necklace_experiment.h"
#include "reproduction/noise_experiment.h"
#include "reproduction/orbit_experiment.h"
#include "reproduction/output.h"
#include "reproduction/sampling_experiment.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <exception>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace R = reproduction;

namespace {

struct Configuration
{
  bool quick = false;
  std::string out = "reproduction";
  std::size_t only = 0; // 0: all
  int copies_scenes = 30;
  int necklace_links = 32, necklace_placements = 3;
  std::size_t necklace_samples = 4000; // 69,000 votes (the paper's: 45,845)
  std::size_t necklace_seeds = 8000;   // mean-shift seeds: more than the default, for 496 symmetries
  std::vector<double> kernel_ratios = {0.0025, 0.005, 0.01, 0.02, 0.04, 0.08, 0.16};
  std::vector<std::size_t> sample_counts = {100, 250, 500, 2000};
  std::vector<double> noise_levels = {0, 0.25, 0.5, 1, 2};
  std::vector<int> noise_scenes = {0, 1, 2, 3}; // the copies, the ring, the mirror pair, the gear

  void make_quick()
  {
    quick = true;
    copies_scenes = 2;
    necklace_links = 8;
    necklace_samples = 1000;
    necklace_seeds = 2000;
    necklace_placements = 2;
    kernel_ratios = {0.01, 0.04};
    sample_counts = {100, 500};
    noise_levels = {0.5};
    noise_scenes = {0, 3};
  }
};

// One section of the README: its title, the paper's claim, what was run, the results.
struct Section
{
  std::string title, paper, method;
  std::function<std::string(const Configuration&, std::vector<std::string>&)> run;
};

std::string path(const Configuration& c, const std::string& file) { return c.out + "/" + file; }

std::string copies_section(const Configuration& c, std::vector<std::string>& files)
{
  const R::Model models[] = {R::load_model("fandisk", "meshes/fandisk.off", false),
                             R::load_model("bunny", "meshes/bunny00.off", false),
                             R::load_model("kitten (points)", "points_3/kitten.xyz", true)};
  R::Table table({"model", "scenes", "clusters", "votes per scene", "assigned", "Lie algebra wins", "R^7 wins", "ties",
                  "median peak of tau, Lie algebra", "median peak of tau, R^7"});
  for(const R::Model& m : models) {
    const R::Copies_tally t = R::tally_scenes(m, c.copies_scenes);
    table.add({m.name, std::to_string(c.copies_scenes), std::to_string(t.clusters),
               std::to_string(t.votes / c.copies_scenes), R::percent(double(t.assigned) / double(t.votes)),
               std::to_string(t.lie_wins), std::to_string(t.r7_wins), std::to_string(t.ties),
               R::number(R::median(t.lie_peaks)), R::number(R::median(t.r7_peaks))});
  }
  files.push_back(path(c, "fig5_radial_distribution.svg"));
  const std::string fig5 = R::placements_figure(models[0], files.back());
  return table.markdown() + "\nFig. 5 (fandisk, the cluster of T2 T1^-1, three placements of the scene):\n\n" + fig5 +
         "\n![Fig. 5](fig5_radial_distribution.svg)\n";
}

std::string necklace_section(const Configuration& c, std::vector<std::string>& files)
{
  files.push_back(path(c, "fig7_necklace.svg"));
  return R::necklace_figure(c.necklace_links, c.necklace_samples, c.necklace_seeds, c.kernel_ratios, c.necklace_placements, files.back()) +
         "\n![Fig. 7](fig7_necklace.svg)\n";
}

std::string orbit_section(const Configuration& c, std::vector<std::string>& files)
{
  const std::size_t first = files.size();
  std::string out = R::orbit_figures(path(c, "fig8_9_orbit_"), files) + "\n";
  for(std::size_t k = first; k < files.size(); ++k) {
    const std::string name = std::filesystem::path(files[k]).filename().string();
    out += "![" + name + "](" + name + ")\n";
  }
  return out;
}

std::string sampling_section(const Configuration& c, std::vector<std::string>&)
{
  return R::sampling_table(c.sample_counts);
}

std::string noise_section(const Configuration& c, std::vector<std::string>& files)
{
  files.push_back(path(c, "fig13_noise.svg"));
  return R::noise_figure(c.noise_levels, c.noise_scenes, files.back()) + "\n![Fig. 13](fig13_noise.svg)\n";
}

const Section sections[] = {
    {"Sec. 5.2: the log space against R^7, three random copies",
     "\"In our tests, the logarithmic space systematically outvotes the R^7 space by at least 50%\" (30 scenes of three "
     "random copies of Kitty, Fandisk and Bunny). Fig. 5: \"a typical cluster's radial spatial distribution in our "
     "logarithmic space does not change if the scene is rotated and translated in space, [...] the R^7 mapping space "
     "behaves unreliably.\"",
     "Three rigid copies of the model (unit diagonal, 4 apart, random rotations); CGAL's kitten is taken as points "
     "with their normals. The package's sampling and pairing (rigid motions, no mirrored copy, votes in the input's "
     "coordinates); each vote is assigned to the truth T_b T_a^-1 or its inverse that moves the copy its source is on "
     "most like it does (mean distance of their images of 64 of the copy's points), and dropped above 1% of the "
     "scene's diagonal (the paper's criterion is the local ICP error of each truth; the votes are not refined, and "
     "are the same in both spaces). Each truth's votes are a cluster, centred "
     "on the truth's image; a cluster votes for the space where its radial distribution tau(r) peaks higher (then: the "
     "larger r_max / r_min). Metrics with the paper's parameters: alpha = beta = 1, gamma = 10, epsilon = 1e-6.",
     copies_section},
    {"Sec. 5.3 and Fig. 7: a necklace of identical links",
     "The necklace of 32 links: \"Our method produces identical results for all positions, while the R^7 approach "
     "exhibits very different behaviors [...] the R^7 method fails to detect some of ground truth symmetries no matter "
     "how the cluster kernel size is tuned\" (two of three positions); \"correctly all the 992 significant symmetries "
     "of the necklace model from 45845 sampled transformations\".",
     "The tests' necklace (links: a stretched asymmetric blob, 2.6 apart on a wavy circle, each turned at random; the "
     "paper's necklace model is not available), in three placements (as given, then turned and moved up to 3 "
     "diagonals), sampled at 4,000 samples for about the paper's number of votes. Its votes (rigid, no mirrored copy, input coordinates) are clustered by the package's mean shift in "
     "each space for each kernel-size ratio; E(G) is the mean distance between S x and G x over the source link, S the "
     "mode nearest to G, over the diagonal; sum over the distinct truths (one per pair of links; the paper counts the "
     "inverses too). The kernel size is in units of the least distance between two truths, as in the paper. Then "
     "detect_symmetries() with its defaults.",
     necklace_section},
    {"Fig. 8 and 9: orbits are lines in the Lie algebra",
     "Fig. 8: \"Our transformation domain [...] always exhibits clear linear structures when orbits are present, while "
     "an Euler-angle based domain is unreliable.\"",
     "Each vote assigned to a power of the orbit's generator (or, for the vase, to a rotation about its axis by a "
     "multiple of 5 degrees) is drawn along the best line through the origin of the truths' images and off it. The "
     "axis and the direction of the row are random, as in a scan.",
     orbit_section},
    {"Fig. 12: sampling rate",
     "\"The 2 pi / 18 symmetry of the corrugated teapot in Fig. 12 may be missed if too few transformation samples are "
     "used\"; \"the linear structure of the rotational orbit of the model only becomes clear when the number of "
     "samples is high enough, at the cost of an increased computation time as well.\"",
     "The paper's teapot is not in CGAL's data set: the stand-in is the tests' 18-tooth gear (saw teeth on an "
     "egg-shaped body, group C18). detect_symmetries() with number_of_samples, then detect_orbits().",
     sampling_section},
    {"Fig. 13: noise",
     "On the corrugated teapot with Gaussian noise, at 500 samples: \"Since transformations computed from local frame "
     "alignment become unreliable, the underlying linear structure of the rotational orbit is less crisp (b), but "
     "increasing neighboring patch size for the sampling points reduces this issue (c).\"",
     "Recall within 1% of the diagonal on scenes with exact truth (the gear stands for the teapot), Gaussian vertex "
     "noise in mean edge lengths, default sampling (2000). The package enlarges its jet fits with the noise it "
     "measures (sample_surface()); the two settings start that from 32 points (the default) and from 96.",
     noise_section},
};

int run(const Configuration& c)
{
  std::filesystem::create_directories(c.out);
  std::string readme = "# Reproducing Shi et al. 2016 with CGAL Symmetry_detection\n\n"
                       "Written by `benchmark/Symmetry_detection/reproduce_paper" +
                       std::string(c.quick ? " --quick" : "") +
                       "` (2 cores); every table and plot below is regenerated by it. The R^7 baseline is "
                       "`Euler_angle_map` with `Weighted_euclidean_metric`, the log space `Sim3_log_map` with "
                       "`Adjoint_invariant_metric` (alpha = beta = 1, gamma = 10, epsilon = 1e-6). Sec. 5.2 and "
                       "Fig. 5, 7, 8 and 9 give both the same votes: the package's sampling and pairing of rigid "
                       "motions, in the input's coordinates (`parameters::normalize_input(false)`). Fig. 12, Fig. 13 "
                       "and the necklace's count of symmetries run `detect_symmetries()` with its defaults.\n\n";
  R::Table timings({"experiment", "wall time"});
  std::size_t index = 0;
  for(const Section& s : sections) {
    if(c.only != 0 && ++index != c.only)
      continue;
    std::printf("%s ...\n", s.title.c_str());
    std::fflush(stdout);
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> files;
    const std::string results = s.run(c, files);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    readme += "## " + s.title + "\n\n**The paper.** " + s.paper + "\n\n**Here.** " + s.method + "\n\n" + results +
              "\nWall time: " + R::number(seconds) + " s.\n\n";
    timings.add({s.title, R::number(seconds) + " s"});
    std::printf("  %.1f s\n", seconds);
    if(c.only != 0)
      std::printf("%s\n", results.c_str());
  }
  if(c.only != 0)
    return 0;
  readme += "## Timings\n\n" + timings.markdown();
  if(!R::write_text(readme, path(c, "README.md"))) {
    std::fprintf(stderr, "reproduce_paper: cannot write %s\n", path(c, "README.md").c_str());
    return 1;
  }
  std::printf("wrote %s\n", path(c, "README.md").c_str());
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Configuration c;
  for(int k = 1; k < argc; ++k) {
    if(std::strcmp(argv[k], "--quick") == 0)
      c.make_quick();
    else if(std::strcmp(argv[k], "--out") == 0 && k + 1 < argc)
      c.out = argv[++k];
    else if(std::strcmp(argv[k], "--only") == 0 && k + 1 < argc &&
            (c.only = std::strtoul(argv[++k], nullptr, 10)) >= 1 && c.only <= std::size(sections))
      continue;
    else {
      std::fprintf(stderr, "usage: reproduce_paper [--quick] [--out DIR] [--only K (1 to %zu)]\n", std::size(sections));
      return 2;
    }
  }
  try {
    return run(c);
  } catch(const std::exception& e) {
    std::fprintf(stderr, "reproduce_paper: %s\n", e.what());
    return 1;
  }
}
