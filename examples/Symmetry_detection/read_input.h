// The input of the command-line program detect_symmetries: a mesh or a
// point set read, checked and triangulated as the program does it, shared
// with its fuzz test (test/Symmetry_detection/fuzz_detect_symmetries.cpp).
// Every failure is a `std::runtime_error` whose message is the program's
// one-line error.
#ifndef SYMMETRY_DETECTION_EXAMPLE_READ_INPUT_H
#define SYMMETRY_DETECTION_EXAMPLE_READ_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <CGAL/Symmetry_detection/orient_normals.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/Core>

#include <atomic>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <new>
#include <numeric>
#include <system_error>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace detect_symmetries_program {

namespace SD = CGAL::Symmetry_detection;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef std::pair<K::Point_3, K::Vector_3> Point_with_normal;
typedef std::vector<Point_with_normal> Point_set;

[[noreturn]] inline void input_error(const std::string& message) { throw std::runtime_error(message); }

// The largest single allocation allowed while a file is read, 0 for none,
// honoured by the program's allocation functions (allocation_cap.h). CGAL's
// readers size their arrays from the counts a file announces: a PLY face of
// 4,000,000,000 vertices or an OFF face of 2,000,000,000 in a 100-byte file
// took 16 GB and minutes (or the machine's memory) before failing. No array
// read from a file needs much more than the file's size, so while one is
// read an allocation beyond 64 times that (and 256 MB) is refused.
inline std::atomic<std::size_t> reading_allocation_cap{0};

struct Reading_allocation_cap
{
  explicit Reading_allocation_cap(const std::string& path)
  {
    std::error_code error;
    const std::uintmax_t size = std::filesystem::file_size(path, error);
    const std::uintmax_t cap = (std::uintmax_t(256) << 20) + 64 * (error ? 0 : size);
    reading_allocation_cap.store(static_cast<std::size_t>(cap), std::memory_order_relaxed);
  }
  ~Reading_allocation_cap() { reading_allocation_cap.store(0, std::memory_order_relaxed); }
};

inline std::string extension(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  std::string e = dot == std::string::npos ? "" : path.substr(dot + 1);
  for(char& c : e)
    c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// The input's extent must leave room for the fourth powers of its lengths
// (squared areas) in double precision: a diagonal of 1e-80 or 1e80 makes
// them underflow or overflow (the library then sees a surface of zero or
// infinite area), and a fine tessellation of it sooner. A diagonal of 0
// (one point) is the library's to reject.
inline void check_extent(const std::string& path, const Mesh& mesh, const Point_set& points)
{
  CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  for(const Point_with_normal& p : points)
    box += p.first.bbox();
  const Eigen::Vector3d extent(box.x_span(), box.y_span(), box.z_span());
  const double largest = extent.maxCoeff(); // scaled, so that 1e200 does not overflow
  // (a span from -1e308 to 1e308 is infinite, and its diagonal NaN: it passed)
  const double diagonal = !std::isfinite(largest) ? largest : largest > 0 ? largest * (extent / largest).norm() : 0.;
  if(diagonal > 0 && !(diagonal >= 1e-50 && diagonal <= 1e50)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3g", diagonal);
    input_error(path + " spans " + text + " (bounding-box diagonal), outside [1e-50, 1e50]: "
         "its squared areas would underflow or overflow in double precision; rescale it");
  }
}

// Drops the points at a position held by an earlier point, and says how
// many: CGAL's k-d trees (those of the normals' jet fits) grow a level per
// copy of a point, and a scan with 200,000 copies of one point overflowed
// the stack. The library's own trees hold each position once.
inline void drop_repeated_points(Point_set& points, const std::string& path, bool quiet)
{
  std::vector<std::size_t> order(points.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return points[a].first < points[b].first; });
  std::vector<char> repeated(points.size(), 0);
  for(std::size_t r = 1; r < order.size(); ++r)
    repeated[order[r]] = points[order[r]].first == points[order[r - 1]].first;
  std::size_t kept = 0;
  for(std::size_t i = 0; i < points.size(); ++i)
    if(!repeated[i])
      points[kept++] = points[i];
  if(!quiet && kept < points.size())
    std::fprintf(stderr, "detect_symmetries: %zu repeated points of %s dropped\n", points.size() - kept, path.c_str());
  points.resize(kept);
}

// A point set with normals; without normals in the file they are estimated
// (jet fit on 18 neighbours) and oriented (minimum spanning tree on each part
// of the set: a scan of several objects keeps them all), and the points left
// unoriented are dropped, with a message; so are repeated points first.
inline Point_set read_points(const std::string& path, bool quiet)
{
  Point_set points;
  const auto np = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                      .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  if(!CGAL::IO::read_points(path, std::back_inserter(points), np) || points.empty())
    input_error("cannot read a polygon mesh or a point set from " + path);
  bool has_normals = true;
  for(const Point_with_normal& p : points) {
    if(!std::isfinite(p.first.x()) || !std::isfinite(p.first.y()) || !std::isfinite(p.first.z()))
      input_error(path + " has a non-finite point coordinate");
    if(!std::isfinite(p.second.x()) || !std::isfinite(p.second.y()) || !std::isfinite(p.second.z()))
      input_error(path + " has a non-finite normal");
    has_normals = has_normals && p.second.squared_length() > 0;
  }
  if(points.size() < 20)
    input_error(path + " has too few points (" + std::to_string(points.size()) + ")");
  // before the normals' jet fits, whose squares overflow (1e308 crashed them)
  check_extent(path, Mesh(), points);
  if(!has_normals) {
    if(!quiet)
      std::fprintf(stderr, "detect_symmetries: %s has no normals for every point: estimating and orienting them\n",
                   path.c_str());
    drop_repeated_points(points, path, quiet);
    if(points.size() < 20)
      input_error(path + " has too few distinct points (" + std::to_string(points.size()) + ")");
    CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(points, 18, np);
    const std::size_t read = points.size();
    points.erase(SD::orient_normals_per_component<CGAL::Parallel_if_available_tag>(points, 18, np), points.end());
    if(!quiet && points.size() < read)
      std::fprintf(stderr, "detect_symmetries: %zu points of %s left unoriented, dropped\n", read - points.size(),
                   path.c_str());
    if(points.size() < 20)
      input_error("cannot orient the normals of " + path);
  }
  return points;
}

// A mesh (.off/.ply/.obj/.stl with faces), or else a point set (.xyz/.pwn,
// or .ply/.off without faces).
// CGAL's readers print their own diagnostics on std::cerr; the program's
// contract is one line of its own, so they are held back while reading.
struct Quiet_cerr
{
  std::ostringstream sink;
  std::streambuf* saved = std::cerr.rdbuf(sink.rdbuf());
  ~Quiet_cerr() { std::cerr.rdbuf(saved); }
};

// CGAL 5.5's PLY header parser follows a `property` line that no `element`
// line precedes (a crash): the header is checked first, line by line.
inline void check_ply_header(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string line;
  if(!std::getline(in, line) || line.substr(0, 3) != "ply")
    return; // not a PLY file: the readers say so
  static const char* const types[] = {"char", "uchar", "short", "ushort", "int", "uint", "float", "double",
                                      "int8", "uint8", "int16", "uint16", "int32", "uint32", "float32", "float64"};
  auto is_type = [&](const std::string& t) {
    return std::find_if(std::begin(types), std::end(types), [&](const char* u) { return t == u; }) != std::end(types);
  };
  bool in_element = false;
  for(int number = 2; std::getline(in, line); ++number) {
    if(!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream words(line);
    std::string word, a, b, c, extra; // (the words of a line)
    words >> word;
    bool ok = true;
    if(word == "end_header")
      return;
    if(word == "element") {
      ok = bool(words >> a >> b) && b.find_first_not_of("0123456789") == std::string::npos && !(words >> extra);
      in_element = true;
    } else if(word == "property") {
      std::string name;
      if(!in_element || !(words >> a))
        ok = false;
      else if(a == "list") // property list COUNT_TYPE ITEM_TYPE NAME
        ok = bool(words >> b >> c >> name) && is_type(b) && is_type(c) && !(words >> extra);
      else // property TYPE NAME
        ok = bool(words >> name) && is_type(a) && !(words >> extra);
    } else
      ok = word == "format" || word == "comment" || word == "obj_info" || word.empty();
    if(!ok)
      input_error(path + " has a malformed PLY header (line " + std::to_string(number) + ")");
  }
  input_error(path + " has a PLY header without end_header");
}

// CGAL 5.5's OFF reader converts a face's vertex count and indices, read
// as doubles, to std::size_t unchecked: a count of -1 or 1e30, an index of
// 3.4e38, is undefined behaviour (UBSan's float-cast-overflow; a count of
// 1e30 dropped the face and a vertex silently). An ASCII OFF file's faces
// are checked first, read line by line as CGAL's reader reads them
// (comments and blank lines skipped, one vertex or face a line): a count
// in [0, 1e9], indices below the number of vertices. Returns whether it
// could tell (not for headers it does not know: binary, nOFF), in which
// case check_face_indices() need not read the file once more.
inline bool check_off_faces(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  std::istringstream fields;
  auto next_line = [&] {
    while(std::getline(in, line)) {
      line = line.substr(0, line.find('#'));
      if(line.find_first_not_of(" \t\r") != std::string::npos) {
        fields.clear();
        fields.str(line);
        return true;
      }
    }
    return false;
  };
  std::string word;
  if(!next_line() || !(fields >> word))
    return false;
  double vertices = 0, faces = 0;
  if(word.size() >= 3 && word.compare(word.size() - 3, 3, "OFF") == 0) {
    if(word.find('n') != std::string::npos) // nOFF: the dimension comes first
      return false;
    if(!(fields >> vertices)) { // the counts on the next line, unless binary
      fields.clear();
      if((fields >> word && word == "BINARY") || !next_line() || !(fields >> vertices))
        return false;
    }
  } else { // no keyword: the counts come first
    fields.clear();
    fields.seekg(0);
    if(!(fields >> vertices))
      return false;
  }
  if(!(fields >> faces) || !(vertices >= 0 && vertices < 1e12 && faces >= 0 && faces < 1e12))
    return false; // the reader (and its allocation cap) says why
  for(double v = 0; v < vertices; ++v)
    if(!next_line())
      return false;
  std::vector<double> entries;
  for(double f = 0; f < faces && next_line(); ++f) {
    entries.clear();
    for(double x; fields >> x;)
      entries.push_back(x);
    if(!entries.empty() && !(entries[0] >= 0 && entries[0] <= 1e9))
      input_error(path + " has a face of " + std::to_string(entries[0]) + " vertices");
    for(std::size_t k = 1; k < entries.size() && double(k) <= entries[0]; ++k)
      if(!(entries[k] >= 0 && entries[k] < vertices))
        input_error(path + " has a face with vertex " + std::to_string(entries[k]) + " of " +
                    std::to_string(static_cast<std::size_t>(vertices)));
  }
  return true;
}

// CGAL 5.5's readers of a Surface_mesh do not all check a face's vertex
// indices (a PLY face with 2147483647, an OBJ face with -0 crashed them):
// they are checked on the file read as a polygon soup first, which stores
// them without following them.
inline void check_face_indices(const std::string& path)
{
  std::vector<K::Point_3> soup_points;
  std::vector<std::vector<std::size_t> > soup_faces;
  if(!CGAL::IO::read_polygon_soup(path, soup_points, soup_faces))
    return; // the readers that follow say why
  for(const std::vector<std::size_t>& face : soup_faces)
    for(std::size_t v : face)
      if(v >= soup_points.size())
        input_error(path + " has a face with vertex " + std::to_string(v) + " of " +
                    std::to_string(soup_points.size()));
}

inline void read_file(const std::string& path, Mesh& mesh, Point_set& points, bool quiet)
{
  const std::string ext = extension(path);
  if(ext == "ply")
    check_ply_header(path);
  if(!(ext == "off" && check_off_faces(path)))
    check_face_indices(path);
  if(ext == "xyz" || ext == "pwn") {
    points = read_points(path, quiet);
    return;
  }
  // The plain reader is fast; the repairing one only when it fails (ARCHITECTURE.md).
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || is_empty(mesh)) {
    mesh.clear();
    if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(path, mesh) || is_empty(mesh))
      mesh.clear();
  }
  if(num_faces(mesh) == 0) {
    // vertices without faces (or a PLY the mesh reader refused): a point set
    if(!(ext == "ply" || (ext == "off" && !is_empty(mesh))))
      input_error(is_empty(mesh) ? "cannot read a polygon mesh from " + path : path + " has no faces");
    mesh.clear();
    points = read_points(path, quiet);
    return;
  }
  for(auto v : mesh.vertices()) {
    const K::Point_3& p = mesh.point(v);
    if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()))
      input_error(path + " has a non-finite vertex coordinate");
  }
  if(!CGAL::is_triangle_mesh(mesh) && !CGAL::Polygon_mesh_processing::triangulate_faces(mesh))
    input_error("cannot triangulate the faces of " + path);
}

inline void read_input(const std::string& path, Mesh& mesh, Point_set& points, bool quiet)
{
  Quiet_cerr silence;
  if(!std::ifstream(path))
    input_error("cannot open " + path);
  try {
    const Reading_allocation_cap cap(path);
    read_file(path, mesh, points, quiet);
  } catch(const std::bad_alloc&) {
    mesh.clear();
    points.clear();
    input_error("cannot read " + path + ": it announces more elements than it holds (or than memory does)");
  }
}

} // namespace detect_symmetries_program

#endif // SYMMETRY_DETECTION_EXAMPLE_READ_INPUT_H
