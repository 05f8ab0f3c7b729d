// What the command-line program detect_symmetries reports: a table on
// standard output, and the JSON of doc/Symmetry_detection/result-format.md
// (written with nlohmann::json), from the package's public result types.
#ifndef SYMMETRY_DETECTION_EXAMPLE_WRITE_RESULTS_H
#define SYMMETRY_DETECTION_EXAMPLE_WRITE_RESULTS_H

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/Detection_statistics.h>
#include <CGAL/Symmetry_detection/Orbit.h>
#include <CGAL/Symmetry_detection/Symmetry.h>
#include <CGAL/Symmetry_detection/Symmetry_group.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/number_type_config.h>

#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace detect_symmetries_program {

namespace SD = CGAL::Symmetry_detection;
typedef nlohmann::ordered_json Json;

// What was asked and what was found, for the table and the JSON.
template <class Symmetry, class Orbit>
struct Results
{
  std::string path;
  std::size_t vertices = 0, faces = 0, points = 0;
  unsigned seed = 0;
  std::size_t samples = 0;
  bool rigid = false, reflections = true, orbits_asked = true, group_asked = true;
  int threads = 1;
  SD::Detection_statistics stats;
  std::vector<Symmetry> symmetries;
  std::vector<Orbit> orbits;
  SD::Symmetry_group<typename Symmetry::Geom_traits> group;
  double orbits_ms = 0, group_ms = 0, total_ms = 0;
};

// ---- the table ----------------------------------------------------------------

template <class Symmetry>
std::string geometry_of(const Symmetry& s)
{
  char text[200] = "";
  if(const auto plane = s.plane()) {
    const auto n = plane->orthogonal_vector() / std::sqrt(plane->orthogonal_vector().squared_length());
    const auto p = plane->projection(CGAL::ORIGIN);
    std::snprintf(text, sizeof text, "plane n=(%.3f %.3f %.3f) through (%.3g %.3g %.3g)", n.x(), n.y(), n.z(), p.x(),
                  p.y(), p.z());
  } else if(const auto axis = s.axis()) {
    const auto d = axis->to_vector();
    const auto p = axis->point();
    std::snprintf(text, sizeof text, "axis d=(%.3f %.3f %.3f) through (%.3g %.3g %.3g), %.1f deg", d.x(), d.y(), d.z(),
                  p.x(), p.y(), p.z(), s.angle() * 180 / CGAL_PI);
  } else {
    const auto v = s.center() ? *s.center() - CGAL::ORIGIN : s.translation();
    std::snprintf(text, sizeof text, "vector (%.3g %.3g %.3g)", v.x(), v.y(), v.z());
  }
  return text;
}

template <class Orbit>
std::string geometry_of_orbit(const Orbit& o)
{
  char text[200] = "";
  if(const auto axis = o.axis()) {
    const auto d = axis->to_vector();
    const auto p = axis->point();
    std::snprintf(text, sizeof text, "axis d=(%.3f %.3f %.3f) through (%.3g %.3g %.3g), %s%.2f deg", d.x(), d.y(), d.z(),
                  p.x(), p.y(), p.z(), o.is_continuous() ? "continuous, " : "", o.angle() * 180 / CGAL_PI);
  } else {
    const auto v = o.step();
    std::snprintf(text, sizeof text, "step (%.3g %.3g %.3g)%s", v.x(), v.y(), v.z(), o.dimension() > 1 ? " and more" : "");
  }
  return text;
}

// The table of what was found, written to `out`
template <class R>
void print_table(const R& r, std::FILE* out)
{
  const SD::Detection_statistics& stats = r.stats;
  const std::string size = r.points == 0 ? std::to_string(r.vertices) + " vertices, " + std::to_string(r.faces) + " faces"
                                         : std::to_string(r.points) + " points";
  std::fprintf(out, "%s: %s; %zu samples (%zu at corners), %zu votes, %zu clusters, %.0f ms\n", r.path.c_str(), size.c_str(),
               stats.samples, stats.corner_samples, stats.transformations, stats.clusters, r.total_ms);
  std::fprintf(out, "noise level %.2e of the diagonal (jet fits on %zu points), tolerance %.2e\n",
               stats.bbox_diagonal > 0 ? stats.noise_level / stats.bbox_diagonal : 0., stats.number_of_neighbors,
               stats.bbox_diagonal > 0 ? stats.tolerance / stats.bbox_diagonal : 0.);
  std::fprintf(out, "%3s  %-16s %6s %9s %8s  %s\n", "id", "type", "votes", "rms_rel", "area", "axis / plane / vector");
  for(std::size_t k = 0; k < r.symmetries.size(); ++k) {
    const auto& s = r.symmetries[k];
    std::fprintf(out, "%3zu  %-16s %6s %9.2e %7.1f%%  %s%s\n", k, SD::to_string(s.kind()).c_str(),
                 s.is_composed() ? "comp." : std::to_string(s.votes()).c_str(), s.rms_error_ratio(), 100 * s.area_ratio(),
                 geometry_of(s).c_str(), std::abs(s.scale() - 1) > 1e-2 ? (" scale " + std::to_string(s.scale())).c_str() : "");
  }
  if(r.symmetries.empty())
    std::fprintf(out, "no symmetry found\n");
  if(r.orbits_asked) {
    std::fprintf(out, "%3s  %-13s %3s %6s %6s  %s\n", "id", "orbit", "dim", "order", "votes", "generator / members");
    for(std::size_t k = 0; k < r.orbits.size(); ++k) {
      const auto& o = r.orbits[k];
      std::string members;
      for(std::size_t m : o.members())
        members += (members.empty() ? "" : ",") + std::to_string(m);
      std::fprintf(out, "%3zu  %-13s %3zu %6s %6zu  %s; members %s\n", k, SD::to_string(o.kind()).c_str(), o.dimension(),
                   o.is_continuous() ? "-" : std::to_string(o.order()).c_str(), o.votes(), geometry_of_orbit(o).c_str(),
                   members.c_str());
    }
    if(r.orbits.empty())
      std::fprintf(out, "no orbit found\n");
  }
  if(r.group_asked) {
    std::string generators;
    for(std::size_t g : r.group.generators())
      generators += (generators.empty() ? "" : ",") + std::to_string(g);
    std::size_t composed = 0;
    for(const auto& s : r.symmetries)
      composed += s.is_composed() ? 1 : 0;
    std::fprintf(out, "group %s: %s%zu elements about (%.3g %.3g %.3g), generators %s; %zu found by composition (comp.)\n",
                 r.group.name().c_str(), r.group.is_continuous() ? "continuous, " : "", r.group.order(),
                 r.group.center().x(), r.group.center().y(), r.group.center().z(), generators.empty() ? "none" : generators.c_str(), composed);
  }
}

// ---- the JSON -----------------------------------------------------------------

// (nlohmann::json writes a non-finite number as null)
inline Json json_of(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

template <class Vector>
Json json_of_vector(const Vector& v)
{
  return Json::array({CGAL::to_double(v.x()), CGAL::to_double(v.y()), CGAL::to_double(v.z())});
}

inline Json json_of(const Eigen::Matrix4d& m)
{
  Json rows = Json::array();
  for(int i = 0; i < 4; ++i) {
    Json row = Json::array();
    for(int j = 0; j < 4; ++j)
      row.push_back(i == 3 ? (j == 3 ? 1. : 0.) : m(i, j));
    rows.push_back(row);
  }
  return rows;
}

template <class R>
Json parameters_json(const R& r)
{
  // the metric the detection clusters with (its weights and regulariser)
  const SD::Adjoint_invariant_metric<> metric(1, 1, SD::parameters::defaults::clustering_gamma,
                                              SD::parameters::defaults::clustering_epsilon);
  namespace D = SD::parameters::defaults;
  const SD::Detection_statistics& stats = r.stats;
  return Json{{"seed", r.seed}, {"samples", r.samples}, {"alpha", metric.alpha()}, {"beta", metric.beta()},
              {"gamma", metric.gamma()}, {"epsilon", D::clustering_epsilon}, {"kernel_size", stats.kernel_size},
              {"kernel_size_ratio", D::kernel_size_ratio}, {"rigid_only", r.rigid}, {"reflections", r.reflections},
              {"orbits", r.orbits_asked}, {"group", r.group_asked}, {"global_area_ratio", D::global_area_ratio},
              {"umbilic_ratio", D::umbilic_ratio}, {"flatness_threshold", D::flatness_threshold},
              {"number_of_neighbors", stats.number_of_neighbors}, {"curvature_tolerance", D::curvature_tolerance},
              {"alignment_tolerance", D::alignment_tolerance}, {"maximum_number_of_votes", D::maximum_number_of_votes},
              {"minimum_area_ratio", D::minimum_area_ratio},
              {"input_scale", stats.scale}, {"noise_level", stats.noise_level}, {"tolerance", stats.tolerance},
              {"reference_reflection", json_of(stats.reference_reflection)}};
}

template <class Symmetry>
Json symmetry_json(std::size_t id, const Symmetry& s)
{
  Json j{{"id", id}, {"type", SD::to_string(s.kind())}, {"matrix", json_of(s.matrix())}};
  j["log"] = Json::array();
  for(int i = 0; i < 7; ++i)
    j["log"].push_back(s.log_vector()[i]);
  j["scale"] = s.scale();
  j["votes"] = s.votes();
  j["rms_error_rel"] = s.rms_error_ratio();
  j["region"] = Json{{"faces", s.region().size()}, {"area_rel", s.area_ratio()}};
  j["composed"] = s.is_composed();
  if(const auto axis = s.axis())
    j["axis"] = Json{{"point", json_of_vector(axis->point())},
                     {"direction", json_of_vector(axis->to_vector())},
                     {"angle_deg", s.angle() * 180 / CGAL_PI}};
  if(const auto plane = s.plane()) {
    const auto n = plane->orthogonal_vector() / std::sqrt(CGAL::to_double(plane->orthogonal_vector().squared_length()));
    j["plane"] = Json{{"point", json_of_vector(plane->projection(CGAL::ORIGIN))}, {"normal", json_of_vector(n)}};
  }
  if(s.center())
    j["vector"] = json_of_vector(*s.center());
  else if(s.kind() == SD::Symmetry_kind::translation || s.kind() == SD::Symmetry_kind::screw ||
          s.kind() == SD::Symmetry_kind::glide_reflection)
    j["vector"] = json_of_vector(s.translation());
  return j;
}

template <class Orbit>
Json orbit_json(std::size_t id, const Orbit& o)
{
  Json j{{"id", id}, {"kind", SD::to_string(o.kind())}, {"dimension", o.dimension()}};
  j["generators"] = Json::array();
  for(const Eigen::Matrix4d& g : o.generator_matrices())
    j["generators"].push_back(json_of(g));
  j["order"] = o.is_continuous() ? Json(nullptr) : Json(o.order());
  j["continuous"] = o.is_continuous();
  j["members"] = o.members();
  j["coefficients"] = o.coefficients();
  j["votes"] = o.votes();
  j["angle_deg"] = o.angle() * 180 / CGAL_PI;
  if(const auto axis = o.axis())
    j["axis"] = Json{{"point", json_of_vector(axis->point())}, {"direction", json_of_vector(axis->to_vector())}};
  j["step"] = json_of_vector(o.step());
  return j;
}

template <class R>
Json group_json(const R& r)
{
  Json j{{"name", r.group.name()}, {"order", r.group.order()}, {"continuous", r.group.is_continuous()},
         {"center", json_of_vector(r.group.center())}, {"generators", r.group.generators()}};
  j["elements"] = Json::array();
  for(const auto& x : r.group.elements())
    j["elements"].push_back(Json{{"symmetry", x.symmetry()}, {"inverse", x.is_inverse()},
                                 {"type", SD::to_string(r.symmetries[x.symmetry()].kind())}, {"matrix", json_of(x.matrix())}});
  return j;
}

// The document: one top-level member per line, the symmetries, orbits and
// group elements one per line (a compact dump would be one line; an
// indented one, a line per number).
template <class R>
std::string results_json(const R& r)
{
  const SD::Detection_statistics& stats = r.stats;
  auto list = [](const Json& items) {
    std::string text = "[";
    for(std::size_t k = 0; k < items.size(); ++k)
      text += (k ? ",\n    " : "\n    ") + items[k].dump();
    return text + (items.empty() ? "]" : "\n  ]");
  };
  Json symmetries = Json::array(), orbits = Json::array();
  for(std::size_t k = 0; k < r.symmetries.size(); ++k)
    symmetries.push_back(symmetry_json(k, r.symmetries[k]));
  for(std::size_t k = 0; k < r.orbits.size(); ++k)
    orbits.push_back(orbit_json(k, r.orbits[k]));
  std::string text = "{\n";
  text += "  \"input\": " + Json{{"path", r.path}, {"vertices", r.vertices}, {"faces", r.faces}, {"points", r.points},
                                 {"bbox_diagonal", stats.bbox_diagonal}}.dump() + ",\n";
  text += "  \"parameters\": " + parameters_json(r).dump() + ",\n";
  text += "  \"statistics\": " + Json{{"samples", stats.samples}, {"corner_samples", stats.corner_samples},
                                      {"pairs", stats.pairs}, {"pairs_thinned", stats.pairs_thinned},
                                      {"transformations", stats.transformations},
                                      {"clusters", stats.clusters}, {"threads", r.threads}}.dump() + ",\n";
  text += "  \"timings_ms\": " + Json{{"sampling", stats.timings_ms[0]}, {"pairing", stats.timings_ms[1]},
                                      {"clustering", stats.timings_ms[2]}, {"orbits", r.orbits_ms}, {"group", r.group_ms},
                                      {"extraction", stats.timings_ms[3]}, {"total", r.total_ms}}.dump() + ",\n";
  text += "  \"symmetries\": " + list(symmetries) + ",\n";
  text += "  \"orbits\": " + list(orbits);
  if(r.group_asked) {
    Json group = group_json(r);
    Json elements = group["elements"];
    group.erase("elements");
    std::string head = group.dump();
    head.pop_back(); // the closing brace: the elements follow, one per line
    text += ",\n  \"group\": " + head + ", \"elements\": " + list(elements) + "}";
  }
  return text + "\n}\n";
}

} // namespace detect_symmetries_program

#endif // SYMMETRY_DETECTION_EXAMPLE_WRITE_RESULTS_H
