// Fuzz target of the command-line program's path (libFuzzer's entry point;
// fuzz_replay.cpp drives it without libFuzzer). The first byte of an input
// chooses what the rest is:
//   0-5  a file (.off, .ply, .obj, .stl, .xyz, .pwn) read as the program
//        reads it (read_input.h), then checked as it checks it;
//   6-7  a mesh (6) or a point set with normals (7) decoded from the bytes:
//        a scale exponent, then 16-bit coordinates (and 8-bit normals, or
//        8-bit vertex indices of triangles), given to the library as is.
// What was read or decoded, if small enough, then goes through the
// program's stages: detect_symmetries(), detect_orbits(), find_symmetry_group().
// A clean end is no exception or a std::exception with a message (the
// library's and the program's errors); a crash, a hang or a sanitizer
// report is a bug.
#include "read_input.h"
#include "allocation_cap.h" // the program's allocation functions

#include <CGAL/Symmetry_detection/detect_orbits.h>
#include <CGAL/Symmetry_detection/detect_symmetries.h>
#include <CGAL/Symmetry_detection/find_symmetry_group.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <exception>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

namespace {

using namespace detect_symmetries_program;

// inputs larger than this are read but not detected on: the fuzzer looks
// for bugs, not for slow inputs, and needs many runs a second
const std::size_t largest_detection = 600;

const char* const file_formats[] = {"off", "ply", "obj", "stl", "xyz", "pwn"};

// the bytes as a file of the chosen format, in the process's own place (the
// fuzzer may run several processes), removed at the end of the run
struct File
{
  std::string path;
  File(const std::uint8_t* data, std::size_t size, const char* format)
      : path((::access("/dev/shm", W_OK) == 0 ? std::string("/dev/shm") : std::string("/tmp")) +
             "/fuzz_detect_symmetries_" + std::to_string(::getpid()) + "." + format)
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  ~File() { std::remove(path.c_str()); }
};

struct Bytes
{
  const std::uint8_t* data;
  std::size_t size, at = 0;
  bool left(std::size_t n) const { return size - at >= n; }
  std::uint8_t byte() { return left(1) ? data[at++] : 0; }
  double coordinate(double unit)
  {
    const std::int16_t v = static_cast<std::int16_t>(byte() | (byte() << 8));
    return v * unit;
  }
};

// The unit of the decoded coordinates from an exponent byte b: 2^(b - 128)
// for b in [64, 192) (units 2^-64 to 2^63), and in steps of 2^16 beyond, to
// the limits of double and past them (2^-1088: zero or subnormal
// coordinates; 2^1072: infinite ones), which only the library then sees.
double unit_of(int b)
{
  const int exponent = b < 64 ? -64 + 16 * (b - 64) : b >= 192 ? 64 + 16 * (b - 191) : b - 128;
  return std::ldexp(1., exponent);
}

// 6: [exponent] [n] n x (x, y, z: 16 bits) then triangles of 3 indices mod n;
// 7: [exponent] [n] n x (x, y, z: 16 bits, normal: 3 x 8 bits)
void decode(Bytes bytes, bool point_set, Mesh& mesh, Point_set& points)
{
  const double unit = unit_of(bytes.byte());
  const std::size_t n = bytes.byte() + 1;
  std::vector<Mesh::Vertex_index> vertices;
  for(std::size_t k = 0; k < n && bytes.left(6); ++k) {
    const K::Point_3 p(bytes.coordinate(unit), bytes.coordinate(unit), bytes.coordinate(unit));
    if(point_set) {
      const double nx = static_cast<std::int8_t>(bytes.byte()), ny = static_cast<std::int8_t>(bytes.byte()),
                   nz = static_cast<std::int8_t>(bytes.byte());
      points.emplace_back(p, K::Vector_3(nx, ny, nz));
    } else
      vertices.push_back(mesh.add_vertex(p));
  }
  while(!point_set && !vertices.empty() && bytes.left(3)) {
    const Mesh::Vertex_index a = vertices[bytes.byte() % vertices.size()], b = vertices[bytes.byte() % vertices.size()],
                             c = vertices[bytes.byte() % vertices.size()];
    if(a != b && b != c && a != c)
      mesh.add_face(a, b, c); // refused (a null face) where it would not be manifold
  }
}

// the program's stages after reading, on 2 threads as on a user's machine:
// on `input` (the mesh, or the points with `maps` naming their maps)
template <class Symmetry, class Input, class NamedParameters>
void run_stages_on(const Input& input, const NamedParameters& maps)
{
  std::vector<Symmetry> symmetries;
  SD::Detection_statistics stats;
  SD::detect_symmetries<CGAL::Parallel_if_available_tag>(
      input, std::back_inserter(symmetries),
      SD::parameters::statistics(&stats, maps.number_of_samples(60).random_seed(1)));
  std::vector<SD::Orbit<K> > orbits;
  SD::detect_orbits(symmetries, std::back_inserter(orbits), CGAL::parameters::random_seed(1));
  SD::find_symmetry_group<CGAL::Parallel_if_available_tag>(input, symmetries, stats, maps.random_seed(1));
}

void run_stages(const Mesh& mesh, const Point_set& points)
{
  if(points.empty())
    run_stages_on<SD::Symmetry<K, Mesh::Face_index> >(mesh, CGAL::parameters::default_values());
  else
    run_stages_on<SD::Symmetry<K, std::size_t> >(
        points, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                    .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if(size == 0)
    return 0;
  Mesh mesh;
  Point_set points;
  try {
    const unsigned kind = data[0] % 8;
    if(kind < 6) {
      const File file(data + 1, size - 1, file_formats[kind]);
      read_input(file.path, mesh, points, true);
      check_extent(file.path, mesh, points);
    } else
      decode(Bytes{data + 1, size - 1}, kind == 7, mesh, points);
    if(num_faces(mesh) + points.size() <= largest_detection)
      run_stages(mesh, points);
  } catch(const std::exception&) {
    // a clean error: what the program reports in one line
  }
  return 0;
}
