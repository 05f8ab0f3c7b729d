// The benchmarks' wavy height field: no exact symmetry, many near ones.
#ifndef SYMMETRY_DETECTION_BENCHMARK_WAVY_HEIGHT_FIELD_H
#define SYMMETRY_DETECTION_BENCHMARK_WAVY_HEIGHT_FIELD_H

#include "scenes.h" // the tests' procedural meshes

#include <cmath>
#include <functional>
#include <vector>

// An n x n grid of the unit square, lifted by height(x, y): 2 n^2 triangles.
inline sd_test::Mesh height_field(int n, const std::function<double(double, double)>& height)
{
  sd_test::Mesh m;
  std::vector<sd_test::Mesh::Vertex_index> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      v.push_back(m.add_vertex(sd_test::K::Point_3(x, y, height(x, y))));
    }
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.add_face(v[a], v[b], v[d]);
      m.add_face(v[a], v[d], v[c]);
    }
  return m;
}

// The grid lifted by two products of sines (no exact symmetry, many near ones).
inline sd_test::Mesh wavy_height_field(int n)
{
  return height_field(n, [](double x, double y) {
    return 0.03 * std::sin(2 * M_PI * 3.3 * x + 0.7) * std::cos(2 * M_PI * 2.1 * y + 0.3) +
           0.02 * std::sin(2 * M_PI * 1.3 * (x + y));
  });
}

#endif // SYMMETRY_DETECTION_BENCHMARK_WAVY_HEIGHT_FIELD_H
