// Copyright (c) 2026 CGAL Symmetry_detection contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_SYMMETRY_DETECTION_INTERNAL_COMPOSE_SYMMETRIES_H
#define CGAL_SYMMETRY_DETECTION_INTERNAL_COMPOSE_SYMMETRIES_H

#include <CGAL/Symmetry_detection/internal/symmetry_record.h>
#include <CGAL/Symmetry_detection/internal/extract_symmetry.h>
#include <CGAL/Symmetry_detection/internal/extraction_context.h>
#include <CGAL/Symmetry_detection/internal/progress.h>

#include <CGAL/for_each.h>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <limits>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Symmetry_detection {
namespace internal {

// The two sides of a symmetry T: its region R and its image I = T(R), as
// sorted faces (the image: the faces that the region's centroids land on).
template <class Surface>
std::vector<std::size_t> image_faces(const Surface& surface, const Symmetry_record& s, double tolerance)
{
  std::vector<std::size_t> image;
  image.reserve(s.region_faces.size());
  for(std::size_t f : s.region_faces) {
    const Eigen::Vector3d c = surface.centroid(f);
    const auto hit = surface.near_face((s.matrix * c.homogeneous()).head<3>(), tolerance);
    if(hit.first <= tolerance)
      image.push_back(hit.second);
  }
  std::sort(image.begin(), image.end());
  image.erase(std::unique(image.begin(), image.end()), image.end());
  return image;
}

// A candidate product of two symmetries through a part they share: it maps
// side `first_side` (0 the region, 1 the image) of symmetry `first`.
struct Composition
{
  Eigen::Matrix4d matrix;
  std::size_t first = 0, first_side = 0; // the side of `first` that is not shared
};

// What `add_compositions()` keeps between calls about the symmetries it has
// seen: only products with a newer one are tried.
struct Shared_parts
{
  std::vector<std::vector<std::size_t> > sides; // region (2k) and image (2k + 1) of symmetry k
  std::vector<std::pair<std::size_t, std::uint32_t> > holders; // (face, side), sorted
  std::vector<std::vector<Eigen::Vector3d> > points; // 16 points of the region of symmetry k
  std::vector<Eigen::Vector3d> means;                // of those points
  std::vector<Eigen::Matrix4d> inverses;             // of symmetry k
  std::vector<char> copies;                          // whether symmetry k maps whole parts onto others
  std::vector<std::size_t> component;                // of each face (element)
  std::vector<double> component_area;
  std::size_t verified = 0;                          // products grown so far

  // the connected components of the surface, once
  template <class Surface>
  void find_components(const Surface& surface)
  {
    if(!component.empty() || surface.number_of_faces() == 0)
      return;
    const std::size_t none = std::numeric_limits<std::size_t>::max();
    component.assign(surface.number_of_faces(), none);
    std::vector<std::size_t> stack;
    for(std::size_t f = 0; f < component.size(); ++f) {
      if(component[f] != none)
        continue;
      const std::size_t c = component_area.size();
      component_area.push_back(0.);
      component[f] = c;
      stack.push_back(f);
      while(!stack.empty()) {
        const std::size_t g = stack.back();
        stack.pop_back();
        component_area[c] += surface.area(g);
        surface.for_each_neighbor(g, [&](std::size_t h) {
          if(component[h] == none) {
            component[h] = c;
            stack.push_back(h);
          }
        });
      }
    }
  }

  // Whether the faces cover (80% of the area) the components they touch.
  template <class Surface>
  bool whole_components(const Surface& surface, const std::vector<std::size_t>& faces, std::vector<std::size_t>& touched) const
  {
    double area = 0;
    touched.clear();
    for(std::size_t f : faces) {
      area += surface.area(f);
      touched.push_back(component[f]);
    }
    std::sort(touched.begin(), touched.end());
    touched.erase(std::unique(touched.begin(), touched.end()), touched.end());
    double total = 0;
    for(std::size_t c : touched)
      total += component_area[c];
    return !faces.empty() && area >= 0.8 * total;
  }

  // Whether the image covers whole components, none of `from` (those of the
  // region): a map of copies of a part onto others.
  template <class Surface>
  bool maps_onto_others(const Surface& surface, const std::vector<std::size_t>& from,
                        const std::vector<std::size_t>& image) const
  {
    std::vector<std::size_t> to, both;
    if(!whole_components(surface, image, to))
      return false;
    std::set_intersection(from.begin(), from.end(), to.begin(), to.end(), std::back_inserter(both));
    return both.empty();
  }

  // Whether a symmetry of that region and image maps whole components onto
  // other whole components (copies of a part).
  template <class Surface>
  bool maps_copies(const Surface& surface, const std::vector<std::size_t>& region,
                   const std::vector<std::size_t>& image) const
  {
    std::vector<std::size_t> from;
    return whole_components(surface, region, from) && maps_onto_others(surface, from, image);
  }

  // Whether T (or its inverse) is symmetry k. For a map of copies: where k
  // holds, within 2 tolerances on average on its region (T^-1 on its image).
  // It is only defined there: the same map of one copy onto another composed
  // with a slight turn of the copy onto itself (a near-sphere) is far from
  // it across the rest of the input, and no new symmetry. Any other region
  // may be flat, where different maps agree: those compare everywhere
  // (`Extraction_context::same()`).
  template <class Surface>
  bool same(const Extraction_context<Surface>& context, const std::vector<Symmetry_record>& found, std::size_t k,
            const Eigen::Matrix4d& T) const
  {
    const Eigen::Matrix4d& K = found[k].matrix;
    if(!copies[k])
      return context.same(T, K, inverses[k]);
    const double limit = 2. * context.tolerance;
    return moves_less_than(T - K, points[k], means[k], limit) ||
           moves_less_than(Eigen::Matrix4d((T - inverses[k]) * K), points[k], means[k], limit);
  }
  // Whether each component holds a side of a map of copies.
  std::vector<char> reached_components() const
  {
    std::vector<char> reached(component_area.size(), 0);
    for(const auto& h : holders)
      reached[component[h.first]] = 1;
    return reached;
  }
  template <class Surface>
  bool known(const Extraction_context<Surface>& context, const std::vector<Symmetry_record>& found,
             const Eigen::Matrix4d& T) const
  {
    for(std::size_t k = 0; k < points.size(); ++k)
      if(same(context, found, k, T))
        return true;
    return false;
  }
};

// Partial symmetries whose parts chain compose: if a maps R_a onto I_a and b
// maps R_b onto I_b, with I_a mostly inside R_b, then b a maps R_a onto I_b
// (and likewise through I_a in I_b, R_a in R_b, R_a in I_b). Many copies of
// a part (a necklace of n links) have n(n-1)/2 distinct symmetries, too many
// for each to get enough votes of its own, but the voted ones span them:
// their products, grown and refined like a mode, and measured by the same
// tests, are added with no votes (`Symmetry_record::composed`), round after round
// until nothing new holds or `limit` symmetries are found (and at most
// 2 `limit` products are grown in all), or the work is cancelled (`progress`,
// asked before each product is grown; what was added is then incomplete).
template <class ConcurrencyTag, class Surface>
class Product_search
{
public:
  Product_search(const Extraction_context<Surface>& context, std::vector<Symmetry_record>& found, Shared_parts& parts,
                 std::size_t limit, bool with_scale, Progress* progress)
      : m_context(context), m_surface(context.surface), m_found(found), m_parts(parts), m_limit(limit),
        m_with_scale(with_scale), m_progress(progress)
  {}

  // the rounds; whether a new map of copies was found
  bool run()
  {
    std::size_t fresh = m_parts.sides.size() / 2; // symmetries from `fresh` on are new in this round
    if(fresh == m_found.size())
      return false;
    m_parts.find_components(m_surface);
    add_sides(fresh, {});
    bool new_copies = std::find(m_parts.copies.begin() + fresh, m_parts.copies.end(), 1) != m_parts.copies.end();
    for(int round = 0; round < 16 && m_found.size() < m_limit && !(m_progress && m_progress->cancelled()); ++round) {
      const std::vector<std::vector<std::size_t> > inside = sides_inside();
      const std::vector<Composition> distinct = distinct_products(candidates(inside, fresh));
      std::vector<Symmetry_record> made(distinct.size());
      std::vector<std::vector<std::size_t> > made_images(distinct.size());
      std::vector<char> kept(distinct.size(), 0);
      grow_products(distinct, made, made_images, kept);
      fresh = m_found.size();
      std::vector<std::vector<std::size_t> > images = append_products(made, made_images, kept, fresh);
      if(m_found.size() == fresh)
        break;
      add_sides(fresh, std::move(images));
      new_copies = true;
    }
    return new_copies;
  }

private:
  static constexpr std::size_t n_markers = 32;

  // the sides of the symmetries from `begin` on; `images[k - begin]`, if
  // given, is the image of symmetry k
  void add_sides(std::size_t begin, std::vector<std::vector<std::size_t> >&& images)
  {
    Shared_parts& parts = m_parts;
    std::vector<std::vector<std::size_t> >& sides = parts.sides;
    sides.resize(2 * m_found.size());
    std::vector<std::size_t> slots(m_found.size() - begin);
    std::iota(slots.begin(), slots.end(), begin);
    parts.points.resize(m_found.size());
    parts.inverses.resize(m_found.size());
    parts.means.resize(m_found.size());
    parts.copies.resize(m_found.size(), 0);
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
      const Symmetry_record& s = m_found[k];
      parts.points[k].clear();
      for(std::size_t i = 0; i < s.region_faces.size(); i += (std::max<std::size_t>)(1, s.region_faces.size() / 16))
        parts.points[k].push_back(m_surface.centroid(s.region_faces[i]));
      parts.means[k] = Eigen::Vector3d::Zero();
      for(const Eigen::Vector3d& p : parts.points[k])
        parts.means[k] += p / static_cast<double>(parts.points[k].size());
      parts.inverses[k] = s.matrix.inverse();
      sides[2 * k] = s.region_faces;
      std::sort(sides[2 * k].begin(), sides[2 * k].end());
      // only copies compose: the image of any other region is not needed
      std::vector<std::size_t> touched;
      sides[2 * k + 1].clear();
      if(parts.whole_components(m_surface, sides[2 * k], touched)) {
        sides[2 * k + 1] = k - begin < images.size() ? std::move(images[k - begin])
                                                     : image_faces(m_surface, s, m_context.tolerance);
        parts.copies[k] = parts.maps_onto_others(m_surface, touched, sides[2 * k + 1]) ? 1 : 0;
      }
      return true;
    });
    std::vector<std::pair<std::size_t, std::uint32_t> >& holders = parts.holders;
    const std::size_t old = holders.size();
    for(std::size_t side = 2 * begin; side < sides.size(); ++side)
      for(std::size_t f : parts.copies[side / 2] ? sides[side] : std::vector<std::size_t>())
        holders.emplace_back(f, static_cast<std::uint32_t>(side));
    std::sort(holders.begin() + old, holders.end());
    std::inplace_merge(holders.begin(), holders.begin() + old, holders.end());
  }

  // about `n_markers` faces of a side, evenly strided
  std::vector<std::size_t> markers(std::size_t side) const
  {
    std::vector<std::size_t> m;
    const std::vector<std::size_t>& faces = m_parts.sides[side];
    for(std::size_t k = 0; k < faces.size(); k += (std::max<std::size_t>)(1, faces.size() / n_markers))
      m.push_back(faces[k]);
    return m;
  }

  // the product through side x of a and side y of b, mapping the other side of a
  Composition compose(std::size_t x, std::size_t y) const
  {
    const Eigen::Matrix4d& A = m_found[x / 2].matrix;
    const Eigen::Matrix4d& B = m_found[y / 2].matrix;
    const Eigen::Matrix4d Ta = x % 2 ? A : Eigen::Matrix4d(A.inverse()); // onto side x
    const Eigen::Matrix4d Tb = y % 2 ? Eigen::Matrix4d(B.inverse()) : B; // from side y
    return Composition{Tb * Ta, x / 2, x % 2 ? 0u : 1u};
  }

  // inside[x]: the sides y that hold most markers of side x (sorted)
  std::vector<std::vector<std::size_t> > sides_inside() const
  {
    const std::vector<std::pair<std::size_t, std::uint32_t> >& holders = m_parts.holders;
    std::vector<std::vector<std::size_t> > inside(m_parts.sides.size());
    for(std::size_t x = 0; x < m_parts.sides.size(); ++x) {
      if(!m_parts.copies[x / 2])
        continue;
      const std::vector<std::size_t> m = markers(x);
      std::vector<std::uint32_t> hits; // the sides holding each marker
      for(std::size_t f : m) {
        auto range = std::equal_range(holders.begin(), holders.end(), std::make_pair(f, std::uint32_t(0)),
                                      [](const auto& u, const auto& v) { return u.first < v.first; });
        for(auto it = range.first; it != range.second; ++it)
          hits.push_back(it->second);
      }
      std::sort(hits.begin(), hits.end());
      for(auto it = hits.begin(); it != hits.end();) {
        const auto run_end = std::upper_bound(it, hits.end(), *it);
        if(*it != x && 2 * static_cast<std::size_t>(run_end - it) >= m.size())
          inside[x].push_back(*it);
        it = run_end;
      }
    }
    return inside;
  }

  // A symmetry whose two sides lie in those of a larger one (an accidental
  // partial similarity between two copies that a true symmetry maps
  // whole) is no factor: its products would repeat its error on every copy.
  std::vector<char> dominated(const std::vector<std::vector<std::size_t> >& inside) const
  {
    auto holds = [&](std::size_t x, std::size_t y) { return std::binary_search(inside[x].begin(), inside[x].end(), y); };
    std::vector<char> result(m_found.size(), 0);
    for(std::size_t k = 0; k < m_found.size(); ++k)
      for(std::size_t y : inside[2 * k]) {
        const std::size_t j = y / 2;
        if(j != k && m_found[j].region_area > m_found[k].region_area && holds(2 * k + 1, y % 2 ? 2 * j : 2 * j + 1))
          result[k] = 1;
      }
    return result;
  }

  // the products of pairs of sides (one of a new symmetry) where most markers of the first lie in the second
  std::vector<Composition> candidates(const std::vector<std::vector<std::size_t> >& inside, std::size_t fresh) const
  {
    const std::vector<char> no_factor = dominated(inside);
    std::vector<Composition> result;
    for(std::size_t x = 0; x < m_parts.sides.size(); ++x)
      for(std::size_t y : inside[x])
        if((x / 2 >= fresh || y / 2 >= fresh) && m_parts.copies[x / 2] && m_parts.copies[y / 2] && !no_factor[x / 2] &&
           !no_factor[y / 2])
          result.push_back(compose(x, y));
    return result;
  }

  // the new candidates (not among the found, nor the same as an earlier
  // candidate), at most 2 `limit` grown in all
  std::vector<Composition> distinct_products(const std::vector<Composition>& candidates)
  {
    std::vector<Composition> distinct;
    std::vector<Eigen::Matrix4d> distinct_inverses;
    for(const Composition& c : candidates) {
      if(m_parts.verified + distinct.size() >= 2 * m_limit)
        break;
      bool repeated = m_parts.known(m_context, m_found, c.matrix);
      for(std::size_t k = 0; k < distinct.size() && !repeated; ++k)
        repeated = m_context.same(c.matrix, distinct[k].matrix, distinct_inverses[k]);
      if(!repeated) {
        distinct.push_back(c);
        distinct_inverses.push_back(c.matrix.inverse());
      }
    }
    m_parts.verified += distinct.size();
    return distinct;
  }

  // Each product grown from the side it maps, refined and measured (in
  // parallel): `kept[k]` if it maps copies, with its image.
  void grow_products(const std::vector<Composition>& distinct, std::vector<Symmetry_record>& made,
                     std::vector<std::vector<std::size_t> >& made_images, std::vector<char>& kept) const
  {
    std::vector<std::size_t> slots(distinct.size());
    std::iota(slots.begin(), slots.end(), std::size_t(0));
    CGAL::for_each<ConcurrencyTag>(slots, [&](std::size_t k) {
      if(m_progress && !(*m_progress)(0.))
        return false;
      const std::vector<std::size_t>& seeds = m_parts.sides[2 * distinct[k].first + distinct[k].first_side];
      Eigen::Matrix4d T = distinct[k].matrix;
      std::vector<std::size_t> region = grow_region(m_surface, T, seeds, m_context.tolerance);
      if(region.size() < 4)
        return true;
      // a product carries the errors of both factors: a few ICP steps on a subset
      T = refine(m_surface, T, subset(region_points(m_surface, region), 250), m_with_scale, 3);
      region = grow_region(m_surface, T, seeds, m_context.tolerance);
      // only copies compose: a product must map whole parts too, and then
      // counts at any size (as a mode does: `Mode_extraction::maps_whole_copies()`)
      if(m_context.measure(T, region, made[k], true)) {
        made_images[k] = image_faces(m_surface, made[k], m_context.tolerance);
        kept[k] = m_parts.maps_copies(m_surface, made[k].region_faces, made_images[k]) ? 1 : 0;
      }
      made[k].composed = true;
      made[k].votes = 0;
      return true;
    });
  }

  // the kept products that are new (not found, nor added in this round since
  // `fresh`) appended to the found ones, up to `limit`; their images
  std::vector<std::vector<std::size_t> > append_products(std::vector<Symmetry_record>& made,
                                                         std::vector<std::vector<std::size_t> >& made_images,
                                                         const std::vector<char>& kept, std::size_t fresh)
  {
    std::vector<std::vector<std::size_t> > images;
    for(std::size_t k = 0; k < made.size() && m_found.size() < m_limit; ++k) {
      if(kept[k] && !m_parts.known(m_context, m_found, made[k].matrix)) {
        bool duplicate = false;
        for(std::size_t j = fresh; j < m_found.size() && !duplicate; ++j)
          duplicate = m_context.same(m_found[j].matrix, made[k].matrix);
        if(!duplicate) {
          m_found.push_back(std::move(made[k]));
          images.push_back(std::move(made_images[k]));
        }
      }
    }
    return images;
  }

  const Extraction_context<Surface>& m_context;
  const Surface& m_surface;
  std::vector<Symmetry_record>& m_found;
  Shared_parts& m_parts;
  const std::size_t m_limit;
  const bool m_with_scale;
  Progress* m_progress;
};

// The rounds of products above: whether a new map of copies was found.
template <class ConcurrencyTag, class Surface>
bool add_compositions(const Extraction_context<Surface>& context, std::vector<Symmetry_record>& found, Shared_parts& parts,
                      std::size_t limit, bool with_scale, Progress* progress = nullptr)
{
  return Product_search<ConcurrencyTag, Surface>(context, found, parts, limit, with_scale, progress).run();
}

} // namespace internal
} // namespace Symmetry_detection
} // namespace CGAL

#endif // CGAL_SYMMETRY_DETECTION_INTERNAL_COMPOSE_SYMMETRIES_H
