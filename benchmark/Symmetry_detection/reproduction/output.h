// What reproduce_paper writes: Markdown tables and SVG line plots (self-
// contained, no viewer needed), into one output directory.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_OUTPUT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_OUTPUT_H

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace reproduction {

// a number with `digits` significant digits
inline std::string number(double x, int digits = 3)
{
  char text[64];
  std::snprintf(text, sizeof text, "%.*g", digits, x);
  return text;
}

inline std::string percent(double x) { return number(100 * x, 3) + "%"; }

// A Markdown table, a row at a time.
class Table
{
public:
  explicit Table(std::vector<std::string> header) : m_header(std::move(header)) {}
  void add(std::vector<std::string> row) { m_rows.push_back(std::move(row)); }
  std::string markdown() const
  {
    std::ostringstream out;
    row(out, m_header);
    out << "|";
    for(std::size_t k = 0; k < m_header.size(); ++k)
      out << "---|";
    out << "\n";
    for(const std::vector<std::string>& r : m_rows)
      row(out, r);
    return out.str();
  }

private:
  static void row(std::ostringstream& out, const std::vector<std::string>& cells)
  {
    out << "|";
    for(const std::string& c : cells)
      out << " " << c << " |";
    out << "\n";
  }
  std::vector<std::string> m_header;
  std::vector<std::vector<std::string> > m_rows;
};

// One curve of a plot: its points in order, drawn as a polyline (or as dots).
struct Series
{
  std::string label, color;
  std::vector<std::pair<double, double> > points;
  std::string dash; // an SVG stroke-dasharray, empty: solid
  bool dots = false;
};

// A plot of series on linear or logarithmic axes, with a legend.
struct Plot
{
  std::string title, x_label, y_label;
  bool log_x = false, log_y = false;
  std::vector<Series> series;
};

namespace plot_internal {

struct Axis
{
  double lo, hi;
  bool log;
  double at(double v, double from, double to) const
  {
    const double a = log ? std::log10(lo) : lo, b = log ? std::log10(hi) : hi;
    const double x = log ? std::log10(v) : v;
    return from + (to - from) * (b > a ? (x - a) / (b - a) : 0.5);
  }
  // about five round ticks (powers of ten on a log axis)
  std::vector<double> ticks() const
  {
    std::vector<double> out;
    if(log) {
      for(double p = std::floor(std::log10(lo)); p <= std::ceil(std::log10(hi)); ++p)
        if(std::pow(10., p) >= lo * (1 - 1e-9) && std::pow(10., p) <= hi * (1 + 1e-9))
          out.push_back(std::pow(10., p));
      return out;
    }
    const double raw = (hi - lo) / 5, magnitude = std::pow(10., std::floor(std::log10(raw)));
    const double step = raw / magnitude < 2 ? magnitude : raw / magnitude < 5 ? 2 * magnitude : 5 * magnitude;
    for(double t = std::ceil(lo / step) * step; t <= hi + 1e-9 * step; t += step)
      out.push_back(std::abs(t) < 1e-12 * step ? 0. : t);
    return out;
  }
};

inline Axis axis_of(const Plot& plot, bool x)
{
  const bool log = x ? plot.log_x : plot.log_y;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for(const Series& s : plot.series)
    for(const auto& p : s.points) {
      const double v = x ? p.first : p.second;
      if(std::isfinite(v) && (!log || v > 0)) {
        lo = (std::min)(lo, v);
        hi = (std::max)(hi, v);
      }
    }
  if(!(lo <= hi))
    return {log ? 1. : 0., log ? 10. : 1., log};
  if(log) {
    lo = std::pow(10., std::floor(std::log10(lo)));
    hi = std::pow(10., std::ceil(std::log10(hi)));
    if(hi <= lo)
      hi = 10 * lo;
  } else {
    if(!x)
      lo = (std::min)(lo, 0.);
    if(hi <= lo)
      hi = lo + 1;
  }
  return {lo, hi, log};
}

inline std::string escaped(const std::string& s)
{
  std::string out;
  for(char c : s)
    out += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return out;
}

} // namespace plot_internal

// Writes `plot` as a 640 x 400 SVG file; false if it cannot be written.
inline bool write_svg(const Plot& plot, const std::string& path)
{
  using namespace plot_internal;
  const double W = 640, H = 400, left = 70, right = 200, top = 40, bottom = 350;
  const Axis ax = axis_of(plot, true), ay = axis_of(plot, false);
  std::ofstream out(path);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H
      << "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<text x=\"" << left << "\" y=\"20\" font-size=\"13\">" << escaped(plot.title) << "</text>\n";
  const double x_end = W - right;
  out << "<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << x_end - left << "\" height=\"" << bottom - top
      << "\" fill=\"none\" stroke=\"black\"/>\n";
  for(double t : ax.ticks()) {
    const double x = ax.at(t, left, x_end);
    out << "<line x1=\"" << x << "\" y1=\"" << top << "\" x2=\"" << x << "\" y2=\"" << bottom
        << "\" stroke=\"#dddddd\"/><text x=\"" << x << "\" y=\"" << bottom + 14 << "\" text-anchor=\"middle\">"
        << number(t) << "</text>\n";
  }
  for(double t : ay.ticks()) {
    const double y = ay.at(t, bottom, top);
    out << "<line x1=\"" << left << "\" y1=\"" << y << "\" x2=\"" << x_end << "\" y2=\"" << y
        << "\" stroke=\"#dddddd\"/><text x=\"" << left - 4 << "\" y=\"" << y + 4 << "\" text-anchor=\"end\">"
        << number(t) << "</text>\n";
  }
  out << "<text x=\"" << (left + x_end) / 2 << "\" y=\"" << H - 22 << "\" text-anchor=\"middle\">"
      << escaped(plot.x_label) << "</text>\n<text x=\"16\" y=\"" << (top + bottom) / 2
      << "\" text-anchor=\"middle\" transform=\"rotate(-90 16 " << (top + bottom) / 2 << ")\">"
      << escaped(plot.y_label) << "</text>\n";
  for(std::size_t k = 0; k < plot.series.size(); ++k) {
    const Series& s = plot.series[k];
    std::ostringstream polyline;
    for(const auto& p : s.points) {
      if(!std::isfinite(p.first) || !std::isfinite(p.second) || (plot.log_x && p.first <= 0) ||
         (plot.log_y && p.second <= 0))
        continue;
      const double x = ax.at(p.first, left, x_end), y = ay.at(p.second, bottom, top);
      if(s.dots)
        out << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"1.6\" fill=\"" << s.color << "\" fill-opacity=\"0.6\"/>\n";
      else
        polyline << x << "," << y << " ";
    }
    if(!s.dots)
      out << "<polyline fill=\"none\" stroke=\"" << s.color << "\" stroke-width=\"1.6\""
          << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"") << " points=\"" << polyline.str() << "\"/>\n";
    const double y = top + 14 + 16 * k;
    out << "<line x1=\"" << x_end + 10 << "\" y1=\"" << y - 4 << "\" x2=\"" << x_end + 34 << "\" y2=\"" << y - 4
        << "\" stroke=\"" << s.color << "\" stroke-width=\"" << (s.dots ? 4 : 1.6) << "\""
        << (s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\"") << "/><text x=\"" << x_end + 40 << "\" y=\"" << y << "\">"
        << escaped(s.label) << "</text>\n";
  }
  out << "</svg>\n";
  return static_cast<bool>(out.flush());
}

// Writes `text` to `path`; false if it cannot be written.
inline bool write_text(const std::string& text, const std::string& path)
{
  std::ofstream out(path);
  out << text;
  return static_cast<bool>(out.flush());
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_OUTPUT_H
