// The paper's purely geometric assignment of votes to known symmetries
// (Sec. 5.2), independent of any voting space: a vote goes to the truth (or
// truth's inverse) that moves the source's part of the input (the copy the
// source sample is on) most like the vote does, measured as the mean
// distance between their images of 64 of the part's points, and to none when
// that exceeds 1% of the input's diagonal; it is then oriented as its truth
// (inverted if it matched the inverse). The paper's criterion is the local
// ICP error of each truth; a part is larger than an ICP patch, so that a
// vote whose rotation is wrong about a well-placed point is not taken for
// the truth.
#ifndef CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTE_ASSIGNMENT_H
#define CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTE_ASSIGNMENT_H

#include "models.h"

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>

#include <Eigen/Core>

#include <limits>
#include <memory>
#include <vector>

namespace reproduction {

struct Assigned_votes
{
  std::vector<Eigen::Matrix4d> truth;
  std::vector<Eigen::Matrix4d> votes; // each oriented as its truth
  std::vector<int> label;             // the truth of each vote, -1 if none within 1%
  std::size_t assigned = 0;
};

// how differently A and B move the points (mean distance of their images)
inline double moved_apart(const Eigen::Matrix4d& A, const Eigen::Matrix4d& B, const std::vector<Eigen::Vector3d>& points)
{
  double sum = 0;
  for(const Eigen::Vector3d& p : points)
    sum += ((A - B) * p.homogeneous()).head<3>().norm();
  return sum / static_cast<double>(points.size());
}

// At most n of the points, evenly strided.
inline std::vector<Eigen::Vector3d> strided(const std::vector<Eigen::Vector3d>& points, std::size_t n)
{
  std::vector<Eigen::Vector3d> out;
  const std::size_t stride = (std::max<std::size_t>)(1, (points.size() + n - 1) / n);
  for(std::size_t k = 0; k < points.size(); k += stride)
    out.push_back(points[k]);
  return out;
}

// For each sample, the part (of `parts`, the input's points by part) nearest to it.
inline std::vector<std::size_t> part_of_samples(const CGAL::Symmetry_detection::Sample_set& samples,
                                                const std::vector<std::vector<Eigen::Vector3d> >& parts)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  std::vector<std::unique_ptr<Search::Tree> > trees;
  for(const std::vector<Eigen::Vector3d>& part : parts) {
    std::vector<K::Point_3> points;
    for(const Eigen::Vector3d& p : part)
      points.emplace_back(p.x(), p.y(), p.z());
    trees.push_back(std::make_unique<Search::Tree>(points.begin(), points.end()));
  }
  std::vector<std::size_t> out;
  for(const CGAL::Symmetry_detection::Sample& s : samples.samples) {
    const K::Point_3 q(s.point.x(), s.point.y(), s.point.z());
    std::size_t best = 0;
    double nearest = std::numeric_limits<double>::infinity();
    for(std::size_t k = 0; k < trees.size(); ++k) {
      const double d = Search(*trees[k], q, 1).begin()->second;
      if(d < nearest) {
        nearest = d;
        best = k;
      }
    }
    out.push_back(best);
  }
  return out;
}

// The votes of `input` (at most `at_most` of them, evenly strided) assigned
// to `truth`; `parts` are the input's points by part (its copies).
inline Assigned_votes assigned_votes(const Model& input, const std::vector<std::vector<Eigen::Vector3d> >& parts,
                                     const std::vector<Eigen::Matrix4d>& truth, unsigned seed,
                                     std::size_t at_most = std::size_t(-1))
{
  CGAL::Symmetry_detection::Sample_set samples;
  const CGAL::Symmetry_detection::Transformation_cloud cloud = votes_of(input, seed, samples);
  Assigned_votes out;
  out.truth = truth;
  std::vector<Eigen::Matrix4d> candidates = truth; // the truths, then their inverses
  for(const Eigen::Matrix4d& T : truth)
    candidates.push_back(T.inverse());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  std::vector<std::vector<Eigen::Vector3d> > measured;
  for(const std::vector<Eigen::Vector3d>& part : parts) {
    for(const Eigen::Vector3d& p : part) {
      lo = lo.cwiseMin(p);
      hi = hi.cwiseMax(p);
    }
    measured.push_back(strided(part, 64));
  }
  const double limit = 0.01 * (hi - lo).norm();
  const std::vector<std::size_t> part = part_of_samples(samples, parts);
  const std::vector<CGAL::Symmetry_detection::Transformation>& votes = cloud.transformations;
  const std::size_t stride = at_most == 0 || votes.size() <= at_most ? 1 : (votes.size() + at_most - 1) / at_most;
  const int n = static_cast<int>(truth.size());
  for(std::size_t v = 0; v < votes.size(); v += stride) {
    int best = -1;
    double best_distance = limit;
    for(std::size_t c = 0; c < candidates.size(); ++c) {
      const double d = moved_apart(votes[v].matrix, candidates[c], measured[part[votes[v].source]]);
      if(d <= best_distance) {
        best_distance = d;
        best = static_cast<int>(c);
      }
    }
    out.votes.push_back(best >= n ? Eigen::Matrix4d(votes[v].matrix.inverse()) : votes[v].matrix);
    out.label.push_back(best < 0 ? -1 : best % n);
    out.assigned += best < 0 ? 0 : 1;
  }
  return out;
}

} // namespace reproduction

#endif // CGAL_SYMMETRY_DETECTION_REPRODUCTION_VOTE_ASSIGNMENT_H
