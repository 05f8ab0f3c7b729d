// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's only sources of randomness: a 64-bit Mersenne twister, whose
// sequence the C++ standard fixes, read as 53-bit doubles by hand (the
// standard distributions are implementation defined), and a keyed draw
// (splitmix64's finaliser) for loops whose draws must not depend on their
// order; so that one seed gives one result everywhere.

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_RANDOM_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_RANDOM_H

#include <cstdint>
#include <random>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

class Random_generator
{
public:
  explicit Random_generator(std::uint64_t seed) : m_engine(seed) {}
  /// uniform in [0, 1)
  double uniform() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
  /// uniform integer in [0, n), n > 0
  std::uint64_t index(std::uint64_t n)
  {
    const std::uint64_t k = static_cast<std::uint64_t>(uniform() * static_cast<double>(n));
    return k < n ? k : n - 1;
  }

private:
  std::mt19937_64 m_engine;
};

// splitmix64's finaliser: a bijection of 64-bit words that mixes every bit
inline std::uint64_t mixed(std::uint64_t z)
{
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// A uniform double in [0, 1) drawn from a key (a, b) and a seed, not from a
// sequence: the draw of one key does not depend on which keys were drawn
// before, so parallel loops draw the same whatever their order.
inline double keyed_uniform(std::uint64_t seed, std::uint64_t a, std::uint64_t b)
{
  return static_cast<double>(mixed(seed ^ mixed(a ^ mixed(b))) >> 11) * 0x1.0p-53;
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_RANDOM_H
