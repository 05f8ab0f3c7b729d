// The paper's Fig. 12: a corrugated model with 18-fold rotational symmetry
// sampled more and more densely; from which sampling the orbit of the
// rotation by 2 pi / 18 appears. The paper's corrugated teapot is not in
// CGAL's data set: the stand-in is the tests' 18-tooth gear (saw teeth on an
// egg-shaped body: its group is C18 exactly), at 100 to 2000 samples.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_SAMPLING_EXPERIMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_SAMPLING_EXPERIMENT_H

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>

#include "models.h"
#include "output.h"
#include "results.h" // the tests' view of the results

#include <chrono>
#include <cmath>
#include <string>
#include <vector>

namespace reproduction {

inline std::string sampling_table(const std::vector<std::size_t>& sample_counts)
{
  namespace SD = CGAL::Symmetry_detection;
  const sd_test::Scene gear = sd_test::gear_scene(18);
  Table table({"samples", "rotations found (of " + std::to_string(gear.truth.size()) + ", up to inverse)", "orbits",
               "the 18-fold orbit", "its step", "wall time"});
  for(std::size_t n : sample_counts) {
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<sd_test::Symmetry> symmetries;
    SD::detect_symmetries<Par>(gear.mesh, std::back_inserter(symmetries), CGAL::parameters::number_of_samples(n));
    std::vector<sd_test::Orbit> orbits;
    SD::detect_orbits(symmetries, std::back_inserter(orbits));
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<Eigen::Matrix4d> matrices;
    for(const sd_test::Symmetry& s : symmetries)
      matrices.push_back(s.matrix());
    const sd_test::Score score = sd_test::score(matrices, gear);
    const sd_test::Orbit* fold = nullptr;
    for(const sd_test::Orbit& o : orbits)
      if(!fold && o.kind() == SD::Orbit_kind::rotational && o.order() == 18)
        fold = &o;
    table.add({std::to_string(n), std::to_string(score.found), std::to_string(orbits.size()),
               fold ? "found, " + std::to_string(fold->members().size()) + " members" : "not found",
               fold ? number(std::abs(fold->angle()) * 180 / M_PI) + " degrees" : "",
               number(seconds) + " s"});
  }
  return table.markdown();
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_SAMPLING_EXPERIMENT_H
