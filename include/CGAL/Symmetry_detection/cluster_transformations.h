// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_CLUSTER_TRANSFORMATIONS_H
#define CGAL_SYMMETRY_DETECTION_CLUSTER_TRANSFORMATIONS_H

#include <CGAL/Symmetry_detection/Adjoint_invariant_metric.h>
#include <CGAL/Symmetry_detection/internal/distinct_positions.h>
#include <CGAL/Symmetry_detection/internal/pluggable_parameters.h>
#include <CGAL/Symmetry_detection/pair_samples.h>
#include <CGAL/Symmetry_detection/parameters.h>
#include <CGAL/Symmetry_detection/internal/progress.h>
#include <CGAL/Symmetry_detection/internal/random.h>
#include <CGAL/Symmetry_detection/internal/precondition.h>

#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Search_traits.h>
#include <CGAL/for_each.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <iterator>
#include <numeric>
#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {

/*!
\ingroup PkgSymmetryDetectionRef

\brief A mode of the voting cloud: the output of `cluster_transformations()`.
*/
struct Cluster
{
  /// the mode, a log-vector in the cloud's normalised coordinates
  Eigen::Matrix<double, 7, 1> center;
  /// indices into `Transformation_cloud::transformations` of the votes
  /// (within three kernel sizes of the mode, either orientation)
  std::vector<std::size_t> members;
  /// whether the votes came through the mirrored copy (a reflection-type symmetry)
  bool mirrored = false;
  /// kernel density at the mode (sum of the Gaussian weights of its votes)
  double density = 0;
};

/// \cond SKIP_IN_MANUAL
namespace internal {

// k-d trees over (sqrt(alpha) omega, sqrt(gamma) s), the part of a vote that
// the lower bound alpha |omega|^2 + gamma s^2 <= |d|_A sees: a ball of radius
// r around a vote's image holds every vote within |d|_A <= r^2 of it, and
// the ball around the image of -d its inverse orientations. The scale is
// part of the key because the curvature ratio spreads the votes of flat and
// cylindrical parts along s (CAD models: three quarters of the candidates).
// Level k holds every 4^k-th vote, so that a ball holding many votes (a
// continuum of near-symmetries: a flat, a cylinder, a wavy sheet, where the
// metric does not separate translations across the rotation's axis) is
// answered from an evenly strided subset of at most `cap` of them. A tree
// holds a key of many votes once, for all of them (see distinct_positions():
// 200,000 votes of one key overflowed the stack).
struct Vote_index
{
  struct Key
  {
    std::array<double, 4> x;
    std::size_t id;
  };
  struct Construct_iterator
  {
    typedef const double* result_type;
    const double* operator()(const Key& k) const { return k.x.data(); }
    const double* operator()(const Key& k, int) const { return k.x.data() + 4; }
  };
  typedef CGAL::Search_traits<double, Key, const double*, Construct_iterator, CGAL::Dimension_tag<4> > Traits;
  typedef CGAL::Kd_tree<Traits> Tree;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;
  // A tree of keys, each the key of its vote (its id), or (`shared` set in
  // its id) of the votes of shared key g = id - shared: ids[start[g]] to
  // ids[start[g + 1]] (in vote order). A vote's own key reports it without
  // looking further (through the groups, the mean shift took 20% longer).
  static constexpr std::size_t shared = std::size_t(1) << (8 * sizeof(std::size_t) - 1);
  struct Level
  {
    std::unique_ptr<Tree> tree;
    std::vector<std::size_t> start, ids;
  };
  std::vector<Level> levels;
  double sqrt_alpha, sqrt_gamma;
  std::size_t cap;

  template <class Log>
  Key key(const Log& l, double sign, std::size_t id) const
  {
    return Key{{sign * sqrt_alpha * l[0], sign * sqrt_alpha * l[1], sign * sqrt_alpha * l[2], sign * sqrt_gamma * l[6]}, id};
  }

  template <class Logs>
  Vote_index(const Logs& logs, const std::vector<std::size_t>& ids, double alpha, double gamma,
             std::size_t cap = (std::numeric_limits<std::size_t>::max)())
    : sqrt_alpha(std::sqrt(alpha)), sqrt_gamma(std::sqrt(gamma)), cap(cap)
  {
    for(std::size_t stride = 1;; stride *= 4) {
      std::vector<Key> keys;
      for(std::size_t k = 0; k < ids.size(); k += stride)
        keys.push_back(key(logs[ids[k]], 1., ids[k]));
      levels.push_back(level_of(keys));
      if(keys.size() <= cap)
        break;
    }
  }

  // Past this many votes of one key, the key is held once in a tree, for all
  // of them; fewer copies deepen it by as many levels, which is harmless,
  // and keep it as it was (the order of a ball's votes is that of its sums).
  static constexpr std::size_t shared_key = 16;

  // the level of `keys` (their ids: votes), a key of many votes once in its tree
  static Level level_of(const std::vector<Key>& keys)
  {
    const std::vector<std::size_t> first =
        first_of_equal_keys<4>(keys.size(), [&](std::size_t i) { return keys[i].x; });
    std::vector<std::size_t> copies(keys.size(), 0);
    for(std::size_t i = 0; i < keys.size(); ++i)
      ++copies[first[i]];
    // the tree's entries in vote order: a vote, or the first vote of a shared key
    Level level;
    std::vector<Key> entries;
    std::vector<std::size_t> group(keys.size(), 0);
    level.start.push_back(0);
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(copies[first[i]] <= shared_key) {
        entries.push_back(keys[i]);
      } else if(first[i] == i) {
        group[i] = level.start.size() - 1;
        entries.push_back(Key{keys[i].x, shared + group[i]});
        level.start.push_back(level.start.back() + copies[i]);
      }
    level.ids.resize(level.start.back());
    std::vector<std::size_t> next(level.start.begin(), level.start.end() - 1);
    for(std::size_t i = 0; i < keys.size(); ++i)
      if(copies[first[i]] > shared_key)
        level.ids[next[group[first[i]]]++] = keys[i].id;
    level.tree = std::make_unique<Tree>(entries.begin(), entries.end());
    if(!entries.empty()) // (CGAL's build binds a reference to the first of no points: undefined)
      level.tree->build();
    return level;
  }

  // Calls f(id) for the votes of level `level` whose lower bound to x or -x
  // is within radius^2, each once; returns how many.
  template <class Log, class F>
  std::size_t visit(const Log& x, double radius, std::size_t level, const F& f) const
  {
    const Level& at = levels[level];
    if(at.tree->empty()) // (a search would build it)
      return 0;
    const Key plus = key(x, 1., 0), minus = key(x, -1., 0);
    const double r2 = radius * radius;
    std::size_t count = 0;
    const auto in_plus = [&](const Key& k) {
      if(k.id < shared) {
        ++count;
        f(k.id);
        return;
      }
      for(std::size_t j = at.start[k.id - shared]; j < at.start[k.id - shared + 1]; ++j, ++count)
        f(at.ids[j]);
    };
    const auto in_minus = [&](const Key& k) {
      double d = 0; // in both balls: reported already
      for(int i = 0; i < 4; ++i)
        d += CGAL::square(k.x[i] - plus.x[i]);
      if(d > r2)
        in_plus(k);
    };
    // (a reference: the tree assigns its output iterator, lambdas are not assignable)
    at.tree->search(boost::make_function_output_iterator(std::cref(in_plus)), Sphere(plus, radius, 0.));
    at.tree->search(boost::make_function_output_iterator(std::cref(in_minus)), Sphere(minus, radius, 0.));
    return count;
  }

  // A `level` for near() that no query has set yet
  static constexpr std::size_t unknown_level = (std::numeric_limits<std::size_t>::max)();

  // ids of the votes whose lower bound to x or -x is within radius^2, from
  // the finest level that holds at most `cap` of them; `weight` receives the
  // level's stride (each id stands for that many votes). The search starts
  // at `level` and leaves there the level used: a climb's next query is
  // near its last one, so it counts about `cap` votes, not the whole ball.
  // From `unknown_level` it starts at the coarsest level, which holds at
  // most `cap` votes, and refines while the finer one does too: the same
  // level as a search up from the finest, whose first count would be the
  // whole ball (the levels are nested, so their counts only fall), which on
  // a continuum of near-symmetries is most of the votes, for each climb's
  // first step and each density probe (CGAL's cylinder.off: 2,250 climbs
  // and 10,000 probes).
  template <class Log>
  std::vector<std::size_t> near(const Log& x, double radius, double& weight, std::size_t& level) const
  {
    const bool fresh = level >= levels.size();
    std::vector<std::size_t> ids, finer;
    auto collect = [&](std::size_t l, std::vector<std::size_t>& out) {
      out.clear();
      return visit(x, radius, l, [&](std::size_t id) {
        if(out.size() < cap)
          out.push_back(id);
      });
    };
    level = (std::min)(level, levels.size() - 1);
    std::size_t count = collect(level, ids);
    while(count > cap) // the coarsest level holds at most cap votes
      count = collect(++level, ids);
    while(level > 0 && (fresh || 4 * count <= cap)) {
      const std::size_t finer_count = collect(level - 1, finer);
      if(finer_count > cap)
        break;
      --level;
      count = finer_count;
      ids.swap(finer);
    }
    weight = static_cast<double>(std::size_t(1) << (2 * level));
    return ids;
  }

  // all ids of the votes whose lower bound to x or -x is within radius^2
  // (an index built without a cap)
  template <class Log>
  std::vector<std::size_t> near(const Log& x, double radius) const
  {
    std::vector<std::size_t> ids;
    visit(x, radius, 0, [&](std::size_t id) { ids.push_back(id); });
    return ids;
  }
};

constexpr long long grid_limit = 1000000000000000000LL;

// floor(x / cell), clamped to +-1e18: a vote of a degenerate input may be
// huge (9e51 cells away in a fuzzed STL file), and converting that (or
// NaN, which goes to the upper end) to an integer is undefined
inline long long grid_coordinate(double x, double cell)
{
  const double q = std::floor(x / cell);
  return static_cast<long long>(q < grid_limit ? (q > -grid_limit ? q : -grid_limit) : grid_limit);
}

// Seeds from the most populated cells of a grid of size `cell` over
// rotation-invariant features of the votes (angle, translation along the
// axis, distance of the axis from `center`, |log-scale|; for small rotations
// the length of the translation), so that moving the input keeps the seeds.
// A cell of c votes gives min(8, max(1, c / 8)) of them (strided in vote
// order), most populated cells first, until `count`.
template <class Logs, class Metric>
std::vector<std::size_t> densest_cells(const Logs& logs, const std::vector<std::size_t>& ids, const Metric& metric,
                                       const Eigen::Vector3d& center, double cell, std::size_t count)
{
  typedef std::array<long long, 4> Key;
  std::vector<std::pair<Key, std::size_t> > binned; // sorted: each cell's votes contiguous, in vote order
  binned.reserve(ids.size());
  const double a = std::sqrt(metric.alpha()), b = std::sqrt(metric.beta()), g = std::sqrt(metric.gamma());
  auto bin = [cell](double x) { return grid_coordinate(x, cell); };
  for(std::size_t id : ids) {
    const auto& l = logs[id];
    const Eigen::Vector3d omega = l.template head<3>();
    Eigen::Vector3d u = l.template segment<3>(3);
    if(!center.isZero(0.)) // u about the center: the generator conjugated by the translation to it
      u += l[6] * center + omega.cross(center);
    const double n = omega.norm(), s = std::abs(l[6]);
    Key key;
    if(a * n < cell) {
      key = {-1, bin(b * u.norm()), 0, bin(g * s)};
    } else {
      const double along = omega.dot(u) / n;
      key = {bin(a * n), bin(b * std::abs(along)), bin(b * (u - along * omega / n).norm()), bin(g * s)};
    }
    binned.emplace_back(key, id);
  }
  std::sort(binned.begin(), binned.end());
  std::vector<std::pair<std::size_t, std::size_t> > cells; // [begin, end) in binned
  for(std::size_t k = 0; k < binned.size(); ++k)
    if(k == 0 || binned[k].first != binned[k - 1].first)
      cells.emplace_back(k, k + 1);
    else
      cells.back().second = k + 1;
  // most populated first; ties by first vote (ids are distinct)
  std::sort(cells.begin(), cells.end(), [&](const std::pair<std::size_t, std::size_t>& x, const std::pair<std::size_t, std::size_t>& y) {
    const std::size_t nx = x.second - x.first, ny = y.second - y.first;
    return nx != ny ? nx > ny : binned[x.first].second < binned[y.first].second;
  });
  std::vector<std::size_t> seeds;
  for(std::size_t k = 0; k < cells.size() && seeds.size() < count; ++k) {
    const std::size_t size = cells[k].second - cells[k].first;
    const std::size_t take = (std::min<std::size_t>)(8, (std::max<std::size_t>)(1, size / 8));
    for(std::size_t j = 0; j < take && seeds.size() < count; ++j)
      seeds.push_back(binned[cells[k].first + j * size / take].second);
  }
  std::sort(seeds.begin(), seeds.end());
  return seeds;
}

typedef std::array<long long, 4> Vote_cell;

// The positions k of the votes `ids` with the cell of side `sigma` of
// `index`'s key space that each is in, sorted by cell (each cell's votes
// contiguous, in vote order); `starts` receives where each cell begins,
// and the end. Below half a million votes, each vote is a cell of its own
// (of zero coordinates): there the sort costs more than it saves
// (refined_elephant.off, 146,000 votes a pass: 15% longer).
template <class Logs>
std::vector<std::pair<Vote_cell, std::size_t> > vote_cells(const Logs& logs, const std::vector<std::size_t>& ids,
                                                           const Vote_index& index, double sigma,
                                                           std::vector<std::size_t>& starts)
{
  const bool by_cells = ids.size() >= (std::size_t(1) << 19);
  std::vector<std::pair<Vote_cell, std::size_t> > binned(ids.size());
  for(std::size_t k = 0; k < ids.size(); ++k) {
    binned[k].second = k;
    if(!by_cells)
      continue;
    const Vote_index::Key key = index.key(logs[ids[k]], 1., k);
    for(int i = 0; i < 4; ++i)
      binned[k].first[i] = grid_coordinate(key.x[i], sigma);
  }
  if(by_cells)
    std::sort(binned.begin(), binned.end());
  starts.clear();
  for(std::size_t k = 0; k < binned.size(); ++k)
    if(k == 0 || !by_cells || binned[k].first != binned[k - 1].first)
      starts.push_back(k);
  starts.push_back(binned.size());
  return binned;
}

// For each vote of `ids`, the index of the nearest of `centers` within 3
// sigma (`centers.size()` if none; of centers as near, the lowest index).
// The votes are taken by cells of side sigma of the index's key space, and
// one query per cell, within 4 sigma of its middle (and of the middle's
// opposite), finds every center within 3 sigma of its votes (and of their
// opposites): on CGAL's blade.off (1.75 million votes) the queries of
// each vote were 15% of the whole detection's time, and the distances 8%,
// which the keys' distance, a bound of the metric's, now mostly spares.
// A cell of few votes (scattered votes:
// most of refined_elephant.off's) or at the grid's limit (a huge or NaN
// vote: no meaningful middle) has its votes queried one by one.
template <class ConcurrencyTag, class Logs, class Log, class Metric>
std::vector<std::size_t> nearest_centers(const Logs& logs, const std::vector<std::size_t>& ids,
                                         const std::vector<Log>& centers, const Metric& metric, double sigma,
                                         Progress& progress)
{
  std::vector<std::size_t> center_ids(centers.size());
  std::iota(center_ids.begin(), center_ids.end(), std::size_t(0));
  const Vote_index index(centers, center_ids, metric.alpha(), metric.gamma());
  std::vector<Vote_index::Key> keys;
  for(std::size_t t = 0; t < centers.size(); ++t)
    keys.push_back(index.key(centers[t], 1., t));
  std::vector<std::size_t> starts;
  const std::vector<std::pair<Vote_cell, std::size_t> > binned = vote_cells(logs, ids, index, sigma, starts);
  std::vector<std::size_t> cells(starts.size() - 1);
  std::iota(cells.begin(), cells.end(), std::size_t(0));
  const double reach2 = 9. * sigma * sigma;
  // a cell of fewer votes queries each of them (within 3 sigma: a ball of
  // 4 sigma is 3.2 times the volume)
  const std::size_t shared_query = 4;
  std::vector<std::size_t> nearest(ids.size(), centers.size());
  CGAL::for_each<ConcurrencyTag>(cells, [&](std::size_t c) {
    if(!progress(0.9))
      return false;
    const Vote_cell& cell = binned[starts[c]].first;
    const bool one_by_one = starts[c + 1] - starts[c] < shared_query ||
        std::any_of(cell.begin(), cell.end(), [](long long x) { return x <= -grid_limit || x >= grid_limit; });
    std::vector<std::size_t> candidates;
    if(!one_by_one) {
      Log middle = Log::Zero();
      for(int i = 0; i < 3; ++i)
        middle[i] = (double(cell[i]) + 0.5) * sigma / index.sqrt_alpha;
      middle[6] = (double(cell[3]) + 0.5) * sigma / index.sqrt_gamma;
      // (a little more than 4 sigma, for the rounding of the middle)
      index.visit(middle, 4.01 * sigma, 0, [&](std::size_t t) { candidates.push_back(t); });
      std::sort(candidates.begin(), candidates.end());
    }
    for(std::size_t j = starts[c]; j < starts[c + 1]; ++j) {
      const std::size_t k = binned[j].second;
      if(one_by_one) {
        candidates = index.near(logs[ids[k]], 3. * sigma);
        std::sort(candidates.begin(), candidates.end());
      }
      const Vote_index::Key x = index.key(logs[ids[k]], 1., k);
      double best = reach2;
      for(std::size_t t : candidates) {
        // the key's distance bounds the metric's (up to rounding: the margin)
        double plus = 0, minus = 0;
        for(int i = 0; i < 4; ++i) {
          plus += CGAL::square(keys[t].x[i] - x.x[i]);
          minus += CGAL::square(keys[t].x[i] + x.x[i]);
        }
        if((std::min)(plus, minus) > best * (1. + 1e-9))
          continue;
        const double d = metric.inverse_aware_distance(centers[t], logs[ids[k]]);
        if(d < best) {
          best = d;
          nearest[k] = t;
        }
      }
    }
    return true;
  });
  return nearest;
}

// Up to `count` votes of highest kernel density among `n_probes` of `ids`
// (evenly strided, so the choice moves with the input), each farther than
// two kernel sizes from those picked before it.
template <class ConcurrencyTag, class Logs, class Metric, class Density>
std::vector<std::size_t> densest_votes(const Logs& logs, const std::vector<std::size_t>& ids, const Metric& metric,
                                       double sigma2, std::size_t n_probes, std::size_t count, const Density& density_at,
                                       Progress& progress)
{
  std::vector<std::size_t> probes;
  const std::size_t step = (std::max<std::size_t>)(1, (ids.size() + n_probes - 1) / n_probes);
  for(std::size_t k = 0; k < ids.size(); k += step)
    probes.push_back(ids[k]);
  std::vector<double> density(probes.size(), 0.);
  std::vector<std::size_t> slots(probes.size());
  std::iota(slots.begin(), slots.end(), std::size_t(0));
  CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
    if(!progress(0.3))
      return false;
    density[k] = density_at(logs[probes[k]]);
    return true;
  });
  std::stable_sort(slots.begin(), slots.end(), [&](std::size_t a, std::size_t b) { return density[a] > density[b]; });
  std::vector<std::size_t> picked;
  for(std::size_t k : slots) {
    if(picked.size() >= count)
      break;
    bool covered = false;
    for(std::size_t q : picked)
      covered = covered || metric.inverse_aware_distance(logs[q], logs[probes[k]]) < 4. * sigma2;
    if(!covered)
      picked.push_back(probes[k]);
  }
  return picked;
}

// At most this many votes answer a kernel query; a ball that holds more is
// answered from an evenly strided subset, each vote weighted by the stride.
// It bounds the work on continua of near-symmetries and rarely acts
// elsewhere: 1% of fandisk's queries hold more than 1,000 votes, 99% of
// blade.off's (flat parts).
constexpr std::size_t ball_cap = 1024;

// A climb not converged after this many steps ends at its densest point
// once its density has not risen for `stall_steps` steps. Mean shift
// raises the density at every step; a climb that does not is walking a
// continuum of near-symmetries (a gear's flanks, an extrusion: the mean is
// taken in log coordinates, which the metric does not weigh across the
// axis), jumping 0.7 to 16 sigma a step: on pinion.off 869 of 2239 climbs
// took 87k of the 110k steps so, to end nowhere after 100. A converging
// climb may wander at first (stopped from its third step on, copies of a
// flat part lost one of their 9 symmetries).
constexpr int stall_onset = 12, stall_steps = 3, maximum_climb_steps = 100;

// Climbs every x[s] to its mode by mean shift (`shift` returns the next
// point and the density at the current one, and keeps the climb's level of
// the vote index, see `Vote_index::near()`), a few steps at a time for all
// climbs. A climb ends when it moves less than 0.001 sigma (converged), when
// it stalls (`stall_onset`) or after 100 steps; after each round a climb
// within 0.1 sigma of a converged one ends there and takes its mode: the
// seeds of a dense region share the long way up to it, and walk it once.
// Rounds make the result independent of the order in which climbs run.
// Stops, with no climb finished, once `progress` says the work is cancelled.
template <class ConcurrencyTag, class Log, class Shift, class Metric>
void climb(std::vector<Log>& x, std::vector<double>& density, const Shift& shift, const Metric& metric, double sigma2,
           Progress& progress)
{
  const std::size_t n = x.size(), steps_per_round = 4;
  std::vector<std::size_t> leader(n, n), active(n), level(n, Vote_index::unknown_level);
  std::vector<int> steps(n, 0), flat(n, 0);
  std::vector<char> converged(n, 0);
  std::vector<Log> densest(x);
  std::vector<double> highest(n, -1.);
  std::iota(active.begin(), active.end(), std::size_t(0));
  while(!active.empty() && !progress.cancelled()) {
    CGAL::for_each<ConcurrencyTag>(active, [&](std::size_t s) {
      if(!progress(0.6))
        return false;
      for(std::size_t k = 0; k < steps_per_round && !converged[s] && steps[s] < maximum_climb_steps; ++k) {
        const Log next = shift(x[s], density[s], level[s]); // density[s] is x[s]'s
        if(density[s] > highest[s]) {
          highest[s] = density[s];
          densest[s] = x[s];
          flat[s] = 0;
        } else
          ++flat[s];
        converged[s] = metric.inverse_aware_distance(next, x[s]) < 1e-6 * sigma2;
        x[s] = next;
        ++steps[s];
        if(!converged[s] && steps[s] >= stall_onset && flat[s] >= stall_steps) { // stalled
          x[s] = densest[s];
          density[s] = highest[s];
          steps[s] = maximum_climb_steps;
        }
      }
      return true;
    });
    std::vector<std::size_t> modes, still;
    for(std::size_t s = 0; s < n; ++s)
      if(converged[s] && leader[s] == n)
        modes.push_back(s);
    const Vote_index at(x, modes, metric.alpha(), metric.gamma());
    for(std::size_t s : active) {
      if(converged[s] || steps[s] >= maximum_climb_steps)
        continue;
      for(std::size_t t : at.near(x[s], 0.1 * std::sqrt(sigma2)))
        if(metric.inverse_aware_distance(x[s], x[t]) < 0.01 * sigma2) {
          leader[s] = t;
          break;
        }
      if(leader[s] == n)
        still.push_back(s);
    }
    active.swap(still);
  }
  for(std::size_t s = 0; s < n; ++s)
    if(leader[s] != n) {
      x[s] = x[leader[s]];
      density[s] = density[leader[s]];
    }
}

// The mean-shift step over the votes of `index` (their logs in `logs`) for
// the kernel size sigma: the kernel-weighted mean of the votes near x, each
// vote y or -y, whichever is nearer to x, and the density there.
template <class Metric>
class Kernel_shift
{
  typedef Eigen::Matrix<double, 7, 1> Log;

public:
  Kernel_shift(const std::vector<Log>& logs, const Vote_index& index, const Metric& metric, double sigma)
      : m_logs(logs), m_index(index), m_metric(metric), m_sigma(sigma), m_sigma2(sigma * sigma),
        m_reach2(9. * sigma * sigma)
  {}

  // the next position from x; its density (weighted by the index's stride)
  // and the level of the index's answer
  Log operator()(const Log& x, double& density, std::size_t& level) const
  {
    Log mean = Log::Zero();
    density = 0;
    double weight;
    for(std::size_t id : m_index.near(x, 3. * m_sigma, weight, level)) {
      double d;
      const Log y = oriented(x, m_logs[id], d);
      if(d > m_reach2)
        continue;
      const double w = std::exp(-0.5 * d / m_sigma2);
      mean += w * y;
      density += w;
    }
    const Log next = density > 0 ? Log(mean / density) : x;
    density *= weight;
    return next;
  }

  // the density at x
  double density(const Log& x) const
  {
    double density;
    std::size_t level = Vote_index::unknown_level;
    (*this)(x, density, level);
    return density;
  }

private:
  // The vote y or -y, whichever is nearer to x, and its distance. An
  // orientation that the metric's lower bound (the index's key distance)
  // puts beyond the kernel's reach, with a margin for rounding, is not
  // measured: its distance would not count. The index returns a vote when
  // either orientation is within reach, so this spares about half the
  // distances (three quarters of the climbs' time on CGAL's joint.off).
  Log oriented(const Log& x, const Log& y, double& d) const
  {
    const double beyond = m_reach2 * (1. + 1e-9);
    const double far = std::numeric_limits<double>::infinity();
    const double dp = m_metric.lower_bound(Log(x - y)) > beyond ? far : m_metric.distance(x, y);
    const double dm = m_metric.lower_bound(Log(x + y)) > beyond ? far : m_metric.distance(x, Log(-y));
    d = (std::min)(dp, dm);
    return dp <= dm ? y : Log(-y);
  }

  const std::vector<Log>& m_logs;
  const Vote_index& m_index;
  const Metric& m_metric;
  const double m_sigma, m_sigma2, m_reach2;
};

// The seeds of the climbs among the votes `climb_ids`: the densest cells of a
// grid of size 2 sigma over invariant features (random seeds would miss a
// small cluster among 10^5 noisy votes), and the votes of highest kernel
// density, since the grid's features cannot tell votes that differ only in
// the direction of their axis, so a small cluster (the similarity between
// two copies of different sizes, whose votes the noisy scale spreads) may
// share its cells with many scattered votes and get no seed. Sorted, distinct.
template <class ConcurrencyTag, class Metric>
std::vector<std::size_t> climb_seeds(const std::vector<Eigen::Matrix<double, 7, 1> >& logs,
                                     const std::vector<std::size_t>& climb_ids, const Metric& metric,
                                     const Eigen::Vector3d& center, const Kernel_shift<Metric>& shift, double sigma,
                                     std::size_t n_seeds, Progress& progress)
{
  typedef Eigen::Matrix<double, 7, 1> Log;
  std::vector<std::size_t> seeds = densest_cells(logs, climb_ids, metric, center, 2. * sigma, n_seeds);
  const std::vector<std::size_t> dense = densest_votes<ConcurrencyTag>(
      logs, climb_ids, metric, sigma * sigma, 5 * n_seeds, (std::max<std::size_t>)(1, n_seeds / 8),
      [&](const Log& x) { return shift.density(x); }, progress);
  seeds.insert(seeds.end(), dense.begin(), dense.end());
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  return seeds;
}

// The clusters of the climbed `modes`: those closer than sigma merge,
// densest first (deterministic order; the kept modes near a mode are among
// those the index holds near it), and direct modes within 3 sigma of the
// identity are dropped: nearby samples on one part vote for it. A mirrored
// mode there is the reference reflection itself, which nearby samples do
// not vote for: the mirror plane of a bilateral model is often the plane
// normal to its least principal axis.
template <class Metric>
std::vector<Cluster> merged_modes(const std::vector<Eigen::Matrix<double, 7, 1> >& modes,
                                  const std::vector<double>& densities, bool mirrored, const Metric& metric,
                                  double sigma)
{
  const double sigma2 = sigma * sigma;
  std::vector<std::size_t> by_density(modes.size());
  std::iota(by_density.begin(), by_density.end(), std::size_t(0));
  std::stable_sort(by_density.begin(), by_density.end(),
                   [&](std::size_t a, std::size_t b) { return densities[a] > densities[b]; });
  const Vote_index mode_index(modes, by_density, metric.alpha(), metric.gamma());
  std::vector<char> kept(modes.size(), 0);
  std::vector<Cluster> found;
  for(std::size_t s : by_density) {
    bool merged = false;
    for(std::size_t t : mode_index.near(modes[s], sigma))
      if(kept[t] && metric.inverse_aware_distance(modes[t], modes[s]) < sigma2) {
        merged = true;
        break;
      }
    const bool trivial = !mirrored && metric.norm(modes[s]) < 9. * sigma2;
    if(!merged && !trivial && densities[s] > 0) {
      kept[s] = 1;
      Cluster c;
      c.center = modes[s];
      c.mirrored = mirrored;
      c.density = densities[s];
      found.push_back(c);
    }
  }
  return found;
}

// The modes of the votes `ids` (all of one orientation, direct or
// mirrored), their members in vote order; none once cancelled. The seeding
// measures axes from `center` (Transformation_cloud::center).
template <class ConcurrencyTag, class Metric>
std::vector<Cluster> mean_shift_pass(const std::vector<Eigen::Matrix<double, 7, 1> >& logs,
                                     const std::vector<std::size_t>& ids, bool mirrored, const Metric& metric,
                                     const Eigen::Vector3d& center, double sigma, std::size_t n_seeds,
                                     Progress& progress)
{
  typedef Eigen::Matrix<double, 7, 1> Log;
  // the modes are climbed on an evenly strided subset of at most 100,000
  // votes (the density's shape does not need more; cost is linear in it);
  // every vote then joins its mode
  std::vector<std::size_t> climb_ids;
  const std::size_t stride = (ids.size() + 99999) / 100000;
  for(std::size_t k = 0; k < ids.size(); k += stride)
    climb_ids.push_back(ids[k]);
  const Vote_index index(logs, climb_ids, metric.alpha(), metric.gamma(), ball_cap);
  const Kernel_shift<Metric> shift(logs, index, metric, sigma);
  const std::vector<std::size_t> seeds =
      climb_seeds<ConcurrencyTag>(logs, climb_ids, metric, center, shift, sigma, n_seeds, progress);
  std::vector<Log> modes(seeds.size());
  for(std::size_t s = 0; s < seeds.size(); ++s)
    modes[s] = logs[seeds[s]];
  std::vector<double> densities(seeds.size(), 0.);
  climb<ConcurrencyTag>(modes, densities, shift, metric, sigma * sigma, progress);
  if(progress.cancelled())
    return std::vector<Cluster>();
  std::vector<Cluster> found = merged_modes(modes, densities, mirrored, metric, sigma);
  // each vote joins its nearest mode within 3 sigma
  std::vector<Log> centers(found.size());
  for(std::size_t c = 0; c < found.size(); ++c)
    centers[c] = found[c].center;
  const std::vector<std::size_t> nearest = nearest_centers<ConcurrencyTag>(logs, ids, centers, metric, sigma, progress);
  if(progress.cancelled())
    return std::vector<Cluster>();
  for(std::size_t k = 0; k < ids.size(); ++k) // in vote order
    if(nearest[k] < found.size())
      found[nearest[k]].members.push_back(ids[k]);
  std::vector<Cluster> clusters;
  for(Cluster& c : found)
    if(!c.members.empty())
      clusters.push_back(std::move(c));
  return clusters;
}

// The modes of the votes `subset` (indices into the cloud's votes) for the
// kernel size sigma, as documented for `cluster_transformations()`; members
// index the cloud's votes. Direct and mirrored votes are clustered apart.
// None once `progress` says the work is cancelled.
template <class ConcurrencyTag, class Metric>
std::vector<Cluster> mean_shift_modes(const Transformation_cloud& cloud, const std::vector<std::size_t>& subset,
                                      const Metric& metric, double sigma, std::size_t n_seeds, Progress& progress)
{
  typedef Eigen::Matrix<double, 7, 1> Log;
  const std::vector<Transformation>& votes = cloud.transformations;
  std::vector<Log> logs(votes.size());
  for(std::size_t k : subset)
    logs[k] = votes[k].log;
  std::vector<Cluster> clusters;
  for(const bool mirrored : {false, true}) {
    std::vector<std::size_t> ids;
    for(std::size_t k : subset)
      if(votes[k].mirrored == mirrored)
        ids.push_back(k);
    if(ids.empty())
      continue;
    std::vector<Cluster> pass =
        mean_shift_pass<ConcurrencyTag>(logs, ids, mirrored, metric, cloud.center, sigma, n_seeds, progress);
    if(progress.cancelled())
      return std::vector<Cluster>();
    std::move(pass.begin(), pass.end(), std::back_inserter(clusters));
  }
  std::stable_sort(clusters.begin(), clusters.end(),
                   [](const Cluster& a, const Cluster& b) { return a.members.size() > b.members.size(); });
  return clusters;
}

// The mean-shift kernel size: `ratio` times the mean (root) distance between
// 4000 random pairs of votes (0 if there are none).
template <class Metric>
double kernel_size(const Transformation_cloud& cloud, const Metric& metric, double ratio, unsigned int seed)
{
  const std::vector<Transformation>& votes = cloud.transformations;
  if(votes.empty())
    return 0.;
  Random_generator rng(seed);
  double sum = 0;
  const std::size_t n_pairs = 4000;
  for(std::size_t k = 0; k < n_pairs; ++k) {
    // one draw per statement: the order of a call's arguments is unspecified,
    // and a metric need not be symmetric
    const std::size_t a = rng.index(votes.size());
    const std::size_t b = rng.index(votes.size());
    sum += std::sqrt(metric.inverse_aware_distance(votes[a].log, votes[b].log));
  }
  return ratio * sum / n_pairs;
}

} // namespace internal
/// \endcond

/*!
\ingroup PkgSymmetryDetectionRef

finds the modes of the voting cloud by mean shift (Shi et al. 2016, eq. 11,
with the inverse-aware distance of eq. 14): a transformation and its inverse
vote for the same mode.

The kernel is a Gaussian of the metric's (squared) distance,
\f$ K = \exp(-d / 2\sigma^2) \f$, with
\f$ \sigma \f$ = `kernel_size_ratio` times the mean distance between random
pairs of votes (the paper's automatic calibration, in \f$ [0.01, 0.1] \f$).
Seeds are taken from the most populated cells of a grid of size
\f$ 2\sigma \f$ over rotation-invariant features of the votes (angle,
translation along the axis, distance of the axis from the samples' centroid
(`Transformation_cloud::center`), log-scale; the length of
small rotations' translation), so that a small cluster among many noisy votes
is not missed and moving the input keeps the seeds; further seeds are the
`number_of_seeds` / 8 votes of highest kernel density among
5 `number_of_seeds` evenly strided ones, each more than \f$ 2\sigma \f$
from the previous (the grid's features do not see the direction of an axis,
so a small cluster can share its cells with many scattered votes); each climbs to its mode
(on an evenly strided subset of at most 100,000 votes), modes
closer than \f$ \sigma \f$ merge, modes within \f$ 3\sigma \f$ of the
identity are dropped (nearby samples of one part vote for it; mirrored
modes there are kept: they are the reference reflection), and every vote
joins the nearest mode within \f$ 3\sigma \f$ (of modes as near, the
densest; from half a million votes on, the votes are grouped by cells of
side \f$ \sigma \f$ of the k-d tree's key, each cell asking the tree once). Neighbours are found with a k-d tree on the rotation
and scale parts, which holds exactly the votes that pass the lower bound
\f$ \alpha|\omega|^2 + \gamma s^2 \le 9\sigma^2 \f$, before any exact
distance. The work is bounded by the number of votes, not by their density:
where that bound holds more than 1,024 of them (a continuum of
near-symmetries, e.g. the translations of a flat part or a cylinder, which
the metric does not separate across the rotation's axis), the kernel sum is
taken over an evenly strided subset of at most 1,024, each vote weighted by
the stride. A climb stops when the mode moves less than
\f$ 0.001\sigma \f$, at its densest point when after 12 steps its density
has not risen for 3 (it walks a continuum), or after 100 steps; climbs run in rounds of 4 steps,
and after each round a climb within \f$ 0.1\sigma \f$ of a converged one
takes its mode. Direct and mirrored votes are clustered separately.
Clusters are sorted by votes.

\tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
`CGAL::Parallel_if_available_tag`; the result does not depend on it.
\param cloud the output of `pair_samples()`
\param np optional named parameters among:
\cgalNamedParamsBegin
\cgalParamNBegin{parameters::kernel_size_ratio}
  \cgalParamDescription{\f$ \sigma \f$ over the mean distance between votes}
  \cgalParamType{`double`}
  \cgalParamDefault{0.02}
\cgalParamNEnd
\cgalParamNBegin{parameters::number_of_seeds}
  \cgalParamDescription{mean-shift seeds}
  \cgalParamType{`std::size_t`}
  \cgalParamDefault{2000}
\cgalParamNEnd
\cgalParamNBegin{random_seed}
  \cgalParamDescription{seed of the choice of seeds}
  \cgalParamType{`unsigned int`}
  \cgalParamDefault{0}
\cgalParamNEnd
\cgalParamNBegin{parameters::metric}
  \cgalParamDescription{the distance between votes}
  \cgalParamType{a model of `AdjointInvariantMetric`}
  \cgalParamDefault{`Adjoint_invariant_metric<>(1\, 1\, 1\, 0.02)`}
\cgalParamNEnd
\cgalParamNBegin{parameters::statistics}
  \cgalParamDescription{its `Detection_statistics::kernel_size` receives \f$ \sigma \f$}
  \cgalParamType{`Detection_statistics*`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalParamNBegin{callback}
  \cgalParamDescription{called with the progress in [0\, 1] (from the threads of its parallel loops\, one at a time\, at most every 20 ms); returning `false` cancels: no cluster is returned}
  \cgalParamType{`std::function<bool(double)>`}
  \cgalParamDefault{none}
\cgalParamNEnd
\cgalNamedParamsEnd

\pre `kernel_size_ratio` in (0, 1], `number_of_seeds` > 0.
\throws std::invalid_argument in a release build if a precondition does not hold, a CGAL
precondition failure in a debug build (see \ref SD_invalid_input).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class NamedParameters = CGAL::parameters::Default_named_parameters>
std::vector<Cluster> cluster_transformations(const Transformation_cloud& cloud,
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef internal::Pluggable<NamedParameters> Pluggable;
  const typename Pluggable::Metric metric = Pluggable::metric(np);
  Detection_statistics* statistics = Pluggable::statistics(np);
  double* kernel_size = statistics ? &statistics->kernel_size : nullptr;
  const double ratio = choose_parameter(get_parameter(np, internal_np::kernel_size_ratio), parameters::defaults::kernel_size_ratio);
  const std::size_t n_seeds = choose_parameter(get_parameter(np, internal_np::number_of_seeds), parameters::defaults::number_of_seeds);
  const unsigned int seed = choose_parameter(get_parameter(np, CGAL::internal_np::random_seed), 0u);
  CGAL_SYMMETRY_DETECTION_PRECONDITION_MSG(ratio > 0 && ratio <= 1 && n_seeds > 0,
      "cluster_transformations: kernel_size_ratio must be in (0, 1], number_of_seeds > 0");

  if(cloud.transformations.empty())
    return std::vector<Cluster>();
  const double sigma = internal::kernel_size(cloud, metric, ratio, seed);
  if(kernel_size)
    *kernel_size = sigma;
  if(!(sigma > 0))
    return std::vector<Cluster>(); // all votes coincide: no structure to find
  std::vector<std::size_t> all(cloud.transformations.size());
  std::iota(all.begin(), all.end(), std::size_t(0));
  internal::Progress progress = internal::Progress::of(np);
  std::vector<Cluster> clusters = internal::mean_shift_modes<ConcurrencyTag>(cloud, all, metric, sigma, n_seeds, progress);
  if(!progress.report(1.))
    return std::vector<Cluster>();
  return clusters;
}

} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_CLUSTER_TRANSFORMATIONS_H
