// Writes the manual's figure of the voting cloud of a rotational orbit (SVG):
// the direct votes of a ring of 8 copies of an asymmetric shape, drawn by
// their signed rotation angle about the ring's axis (horizontal, degrees) and
// the angle between their rotation axis and the ring's (vertical). The votes
// of the orbit (blue: those of the four most-voted modes) sit on the horizontal
// axis at multiples of 45 degrees; the rest (grey, log density) is noise.
//   orbit_figure OUT.svg
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/cluster_transformations.h>

#include "../../test/Symmetry_detection/scenes.h"
#include "../../test/Symmetry_detection/test_util.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

namespace SD = CGAL::Symmetry_detection;

int main(int argc, char** argv)
{
  if(argc != 2) {
    std::fprintf(stderr, "usage: orbit_figure OUT.svg\n");
    return 1;
  }
  sd_test::Random rnd(48);
  const Eigen::Vector3d axis(0, 0, 1), c(0, 0, 0);
  const sd_test::Mesh ring = sd_test::copies(
      sd_test::blob(49, 96, 48), sd_test::powers(sd_test::screw(axis, c, M_PI / 4, 0), 8, sd_test::rigid(rnd.rotation(), Eigen::Vector3d(4, 0, 0))));
  const SD::Sample_set samples = SD::sample_surface<CGAL::Parallel_if_available_tag>(ring);
  const SD::Transformation_cloud cloud = SD::pair_samples<CGAL::Parallel_if_available_tag>(samples);
  const double W = 720, H = 300, x0 = 50, y0 = 260, sx = (W - 70) / 360., sy = 200 / 90.;
  std::ofstream out(argv[1]);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // a density map: cells of 4 x 3 degrees, shaded by the log of their count
  const int nx = 90, ny = 30;
  std::vector<int> count(nx * ny, 0);
  std::size_t drawn = 0;
  for(const SD::Transformation& t : cloud.transformations) {
    if(t.mirrored)
      continue;
    const Eigen::Vector3d omega = t.log.head<3>(); // normalised frame: axis directions are unchanged
    const double angle = omega.norm();
    if(angle < 1e-9)
      continue;
    // signed angle about the ring's axis, and the angle between the two axes
    const double along = (omega.dot(axis) >= 0 ? angle : -angle) * 180 / M_PI;
    const double off = std::acos((std::min)(1., std::abs(omega.dot(axis)) / angle)) * 180 / M_PI;
    const int i = static_cast<int>((along + 180) / 4), j = static_cast<int>(off / 3);
    if(i < 0 || i >= nx || j >= ny)
      continue;
    ++count[j * nx + i];
    ++drawn;
  }
  const int peak = *std::max_element(count.begin(), count.end());
  for(int j = 0; j < ny; ++j)
    for(int i = 0; i < nx; ++i)
      if(count[j * nx + i] > 0) {
        char cell[200];
        std::snprintf(cell, sizeof cell,
                      "<rect x=\"%.0f\" y=\"%.0f\" width=\"%.0f\" height=\"%.0f\" fill=\"#999999\" fill-opacity=\"%.2f\"/>\n",
                      x0 + 4 * i * sx, y0 - 3 * (j + 1) * sy, 4 * sx + 0.5, 3 * sy + 0.5,
                      std::log1p(count[j * nx + i]) / std::log1p(peak));
        out << cell;
      }
  // on top, the votes of the four most-voted direct modes: the orbit's members
  // (with the metric detect_symmetries() clusters with, the default)
  const std::vector<SD::Cluster> clusters = SD::cluster_transformations<CGAL::Parallel_if_available_tag>(cloud);
  int shown = 0;
  for(const SD::Cluster& c : clusters) {
    if(c.mirrored || shown == 4)
      continue;
    ++shown;
    for(std::size_t id : c.members) {
      const Eigen::Vector3d omega = cloud.transformations[id].log.head<3>();
      const double angle = omega.norm();
      const double along = (omega.dot(axis) >= 0 ? angle : -angle) * 180 / M_PI;
      const double off = std::acos((std::min)(1., std::abs(omega.dot(axis)) / angle)) * 180 / M_PI;
      char dot[160];
      std::snprintf(dot, sizeof dot, "<circle cx=\"%.0f\" cy=\"%.0f\" r=\"1.5\" fill=\"#1f5fa8\"/>\n", x0 + (along + 180) * sx,
                    y0 - off * sy);
      out << dot;
    }
  }
  out << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x0 + 360 * sx << "\" y2=\"" << y0 << "\" stroke=\"black\"/>\n"
      << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x0 << "\" y2=\"" << y0 - 90 * sy << "\" stroke=\"black\"/>\n";
  for(int a = -180; a <= 180; a += 45)
    out << "<line x1=\"" << x0 + (a + 180) * sx << "\" y1=\"" << y0 << "\" x2=\"" << x0 + (a + 180) * sx << "\" y2=\"" << y0 + 5
        << "\" stroke=\"black\"/><text x=\"" << x0 + (a + 180) * sx - 12 << "\" y=\"" << y0 + 18 << "\">" << a << "</text>\n";
  for(int b = 0; b <= 90; b += 30)
    out << "<text x=\"" << x0 - 30 << "\" y=\"" << y0 - b * sy + 4 << "\">" << b << "</text>\n";
  out << "<text x=\"" << x0 + 120 << "\" y=\"" << H - 4 << "\">signed rotation angle about the ring\'s axis (degrees)</text>\n"
      << "<text x=\"12\" y=\"" << y0 - 70 << "\" transform=\"rotate(-90 12 " << y0 - 70 << ")\">angle between the axes</text>\n"
      << "<text x=\"" << x0 + 10 << "\" y=\"20\">" << drawn << " direct votes of a ring of 8 copies (grey: log density; blue: the 4 most-voted modes, every 45 degrees on the orbit)</text>\n"
      << "</svg>\n";
  std::printf("wrote %s (%zu votes)\n", argv[1], drawn);
  return 0;
}
