// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The repair policy on a polygon soup, applied before any later stage (DESIGN section 9).
// Repaired, each action counted: duplicate vertices merged, isolated vertices dropped,
// combinatorially degenerate and duplicate faces dropped, faces re-oriented to agree with their
// neighbours, non-manifold vertices split into one copy per fan, closed inward components flipped.
// Refused, with a located message: non-finite or out-of-range coordinates, non-manifold edges,
// non-orientable components, no faces. Zero-area faces and polygons are handled on the mesh
// (mesh_checks.h) because they need the mesh's connectivity.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_REPAIR_POLYGON_SOUP_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_REPAIR_POLYGON_SOUP_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/Topology_facts.h>
#include <CGAL/T_spline_fitting/internal/Signed_volume.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <numeric>
#include <string>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Largest coordinate magnitude accepted: fourth powers (areas squared, volumes times lengths)
/// must stay finite in double.
constexpr double max_coordinate_magnitude = 1e75;

struct Soup_repair_report
{
  Input_defects defects;
  Repair_counts repairs;
  bool input_manifold = true;
  Orientation_class input_orientation = Orientation_class::UNDETERMINED;
};

class Union_find
{
public:
  explicit Union_find(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x)
      x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  void unite(std::size_t a, std::size_t b) { parent_[find(a)] = find(b); }

private:
  std::vector<std::size_t> parent_;
};

// One directed use of an undirected edge by a polygon: polygon[face][corner] -> polygon[face][corner+1].
struct Edge_use
{
  std::size_t lo, hi, face, corner;
  bool forward; // lo -> hi
};

class Soup_repairer
{
public:
  Soup_repairer(Polygon_soup& soup, Soup_repair_report& report, Input_problem& problem)
    : soup_(soup), rep_(report), problem_(problem) {}

  bool run()
  {
    const bool ok = run_steps();
    rep_.input_manifold = rep_.defects.non_manifold_edges == 0 && rep_.defects.non_manifold_vertices == 0 && repeated_vertex_faces_ == 0;
    return ok;
  }

private:
  bool run_steps()
  {
    if(soup_.polygons.empty())
      return refuse("the input has " + std::to_string(soup_.points.size()) + " vertices but no faces", soup_.file_name,
                    "Point clouds are not supported: reconstruct a surface first (for example with CGAL's "
                    "Poisson or advancing-front surface reconstruction)");
    count_isolated_vertices();
    if(!check_coordinates())
      return false;
    merge_duplicate_vertices();
    drop_degenerate_and_duplicate_faces();
    if(soup_.polygons.empty())
      return refuse("every face of the input is degenerate", soup_.file_name, "Give a mesh with faces of positive area");
    build_edge_uses();
    if(!check_edge_manifoldness())
      return false;
    if(!orient_components())
      return false;
    split_non_manifold_vertices();
    flip_inward_components();
    remove_unreferenced_vertices();
    return true;
  }

  bool refuse(const std::string& what, const std::string& where, const std::string& advice)
  {
    problem_ = make_input_problem(Input_problem::REFUSED, what, where, advice);
    return false;
  }

  void count_isolated_vertices()
  {
    referenced_.assign(soup_.points.size(), false);
    for(const auto& poly : soup_.polygons)
      for(std::size_t v : poly)
        referenced_[v] = true;
    rep_.defects.isolated_vertices = std::size_t(std::count(referenced_.begin(), referenced_.end(), false));
  }

  bool check_coordinates()
  {
    for(std::size_t v = 0; v < soup_.points.size(); ++v)
    {
      if(!referenced_[v])
        continue;
      for(double c : soup_.points[v])
      {
        if(!std::isfinite(c))
          return refuse("vertex " + std::to_string(v) + " has a non-finite coordinate (" + std::to_string(c) + ")",
                        soup_.where_point(v), "Fix or remove that vertex and the faces that use it");
        if(std::abs(c) > max_coordinate_magnitude)
        {
          char buf[64];
          std::snprintf(buf, sizeof buf, "%.3g", c);
          return refuse("vertex " + std::to_string(v) + " has the coordinate " + buf +
                        ", beyond the supported range |x| <= 1e75 (squared distances would overflow)",
                        soup_.where_point(v), "Rescale the model (change its units) or remove the stray vertex");
        }
      }
    }
    return true;
  }

  void merge_duplicate_vertices()
  {
    typedef std::array<std::uint64_t, 3> Key;
    struct Key_hash
    {
      std::size_t operator()(const Key& k) const { return std::size_t(k[0] * 0x9E3779B97F4A7C15ull ^ (k[1] + (k[2] << 21) + (k[2] >> 7))); }
    };
    std::unordered_map<Key, std::size_t, Key_hash> first;
    first.reserve(soup_.points.size());
    remap_.resize(soup_.points.size());
    for(std::size_t v = 0; v < soup_.points.size(); ++v)
    {
      Key k;
      // +0.0 for -0.0 so that the two zeros merge; otherwise bit-identical coordinates only.
      std::array<double, 3> p = soup_.points[v];
      for(double& c : p) c += 0.0;
      std::memcpy(k.data(), p.data(), sizeof k);
      auto res = first.emplace(k, v);
      remap_[v] = res.first->second;
      if(!res.second)
        ++rep_.defects.duplicate_vertices;
    }
    for(auto& poly : soup_.polygons)
      for(std::size_t& v : poly)
        v = remap_[v];
    rep_.repairs.merged_duplicate_vertices = rep_.defects.duplicate_vertices;
  }

  void drop_degenerate_and_duplicate_faces()
  {
    typedef CGAL::Exact_predicates_inexact_constructions_kernel EPICK;
    auto point = [&](std::size_t v) { const auto& p = soup_.points[v]; return EPICK::Point_3(p[0], p[1], p[2]); };
    struct Vector_hash
    {
      std::size_t operator()(const std::vector<std::size_t>& k) const
      {
        std::size_t h = 0;
        for(std::size_t x : k) h = h * 1000003u ^ x;
        return h;
      }
    };
    std::unordered_map<std::vector<std::size_t>, std::size_t, Vector_hash> seen;
    seen.reserve(soup_.polygons.size());
    std::vector<std::size_t> key;
    std::size_t out = 0;
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
    {
      const auto& poly = soup_.polygons[f];
      key.assign(poly.begin(), poly.end());
      std::sort(key.begin(), key.end());
      const bool repeats = std::adjacent_find(key.begin(), key.end()) != key.end();
      if(poly.size() < 3 || repeats)
      {
        if(repeats) ++repeated_vertex_faces_;
        ++rep_.defects.degenerate_faces;
        ++rep_.repairs.removed_degenerate_faces;
        continue;
      }
      if(!seen.emplace(key, f).second)
      {
        ++rep_.defects.duplicate_faces;
        ++rep_.repairs.removed_duplicate_faces;
        continue;
      }
      if(poly.size() > 3)
        ++rep_.defects.polygons;
      else if(CGAL::collinear(point(poly[0]), point(poly[1]), point(poly[2])))
        ++rep_.defects.degenerate_faces; // zero area: removed on the mesh, where edges can be collapsed
      if(out != f)
      {
        soup_.polygons[out] = std::move(soup_.polygons[f]);
        if(soup_.has_lines() && f < soup_.polygon_lines.size())
          soup_.polygon_lines[out] = soup_.polygon_lines[f];
      }
      ++out;
    }
    soup_.polygons.resize(out);
    if(soup_.polygon_lines.size() > out)
      soup_.polygon_lines.resize(out);
  }

  void build_edge_uses()
  {
    uses_.clear();
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
    {
      const auto& poly = soup_.polygons[f];
      for(std::size_t i = 0; i < poly.size(); ++i)
      {
        std::size_t a = poly[i], b = poly[(i + 1) % poly.size()];
        uses_.push_back({std::min(a, b), std::max(a, b), f, i, a < b});
      }
    }
    std::sort(uses_.begin(), uses_.end(), [](const Edge_use& x, const Edge_use& y) {
      return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.face < y.face;
    });
    groups_.clear();
    for(std::size_t i = 0; i < uses_.size();)
    {
      std::size_t j = i;
      while(j < uses_.size() && uses_[j].lo == uses_[i].lo && uses_[j].hi == uses_[i].hi)
        ++j;
      groups_.push_back({i, j});
      i = j;
    }
  }

  bool check_edge_manifoldness()
  {
    const std::pair<std::size_t, std::size_t>* first_bad = nullptr;
    for(const auto& g : groups_)
      if(g.second - g.first > 2)
      {
        ++rep_.defects.non_manifold_edges;
        if(!first_bad) first_bad = &g;
      }
    if(!first_bad)
      return true;
    const Edge_use& e = uses_[first_bad->first];
    std::string faces;
    for(std::size_t i = first_bad->first; i < first_bad->second && i < first_bad->first + 4; ++i)
      faces += (i > first_bad->first ? "; " : "") + soup_.where_polygon(uses_[i].face);
    return refuse(std::to_string(rep_.defects.non_manifold_edges) + " non-manifold edge(s); the first, between vertices " +
                  std::to_string(e.lo) + " and " + std::to_string(e.hi) + ", is shared by " +
                  std::to_string(first_bad->second - first_bad->first) + " faces",
                  faces,
                  "A surface edge borders at most 2 faces. Remove the extra faces or separate the sheets in a mesh editor "
                  "(for example MeshLab: Cleaning and Repairing > Repair non Manifold Edges)");
  }

  // Faces are connected across edges used by exactly 2 faces; within a component each face gets a
  // flip bit so that every such edge is traversed once in each direction.
  bool orient_components()
  {
    const std::size_t nf = soup_.polygons.size();
    std::vector<std::vector<std::pair<std::size_t, bool> > > adj(nf); // (neighbour, same direction)
    for(const auto& g : groups_)
    {
      if(g.second - g.first != 2)
        continue;
      const Edge_use& a = uses_[g.first];
      const Edge_use& b = uses_[g.first + 1];
      const bool same = a.forward == b.forward;
      if(same) ++rep_.defects.inconsistent_orientation_edges;
      adj[a.face].push_back({b.face, same});
      adj[b.face].push_back({a.face, same});
    }
    flip_.assign(nf, -1);
    component_.assign(nf, std::size_t(-1));
    std::vector<std::size_t> stack, members;
    for(std::size_t seed = 0; seed < nf; ++seed)
    {
      if(flip_[seed] >= 0)
        continue;
      const std::size_t c = n_components_++;
      members.clear();
      flip_[seed] = 0;
      component_[seed] = c;
      stack.push_back(seed);
      while(!stack.empty())
      {
        std::size_t f = stack.back();
        stack.pop_back();
        members.push_back(f);
        for(const auto& nb : adj[f])
        {
          const int wanted = flip_[f] ^ int(nb.second);
          if(flip_[nb.first] < 0)
          {
            flip_[nb.first] = wanted;
            component_[nb.first] = c;
            stack.push_back(nb.first);
          }
          else if(flip_[nb.first] != wanted)
            return refuse("the surface is not orientable (a Moebius strip or a Klein bottle): no choice of face "
                          "orientations agrees across every edge",
                          soup_.where_polygon(f) + " and " + soup_.where_polygon(nb.first),
                          "A one-sided surface cannot be the boundary of a CAD shell; cut it open along a curve "
                          "or fix it in a mesh editor");
        }
      }
      // Keep the orientation of the majority of the component's faces.
      std::size_t flipped = 0;
      for(std::size_t f : members) flipped += std::size_t(flip_[f]);
      const int reverse = (2 * flipped > members.size()) ? 1 : 0;
      for(std::size_t f : members)
      {
        flip_[f] ^= reverse;
        if(flip_[f])
        {
          std::reverse(soup_.polygons[f].begin(), soup_.polygons[f].end());
          ++rep_.repairs.reoriented_faces;
        }
      }
    }
    return true;
  }

  // Corners around a vertex are joined across manifold edges; each extra group (fan) gets its own
  // copy of the vertex.
  void split_non_manifold_vertices()
  {
    std::vector<std::size_t> corner_start(soup_.polygons.size() + 1, 0);
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
      corner_start[f + 1] = corner_start[f] + soup_.polygons[f].size();
    auto corner_of = [&](std::size_t f, std::size_t v) {
      const auto& poly = soup_.polygons[f];
      return corner_start[f] + std::size_t(std::find(poly.begin(), poly.end(), v) - poly.begin());
    };
    Union_find uf(corner_start.back());
    for(const auto& g : groups_)
    {
      if(g.second - g.first != 2)
        continue;
      const Edge_use& a = uses_[g.first];
      const Edge_use& b = uses_[g.first + 1];
      for(std::size_t v : {a.lo, a.hi})
        uf.unite(corner_of(a.face, v), corner_of(b.face, v));
    }
    // For each vertex, the fan root seen first keeps the vertex; other roots get copies.
    std::unordered_map<std::size_t, std::size_t> root_to_vertex;
    std::vector<bool> has_fan(soup_.points.size(), false), counted(soup_.points.size(), false);
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
    {
      for(std::size_t i = 0; i < soup_.polygons[f].size(); ++i)
      {
        std::size_t& v = soup_.polygons[f][i];
        const std::size_t root = uf.find(corner_start[f] + i);
        auto it = root_to_vertex.find(root);
        if(it != root_to_vertex.end())
        {
          v = it->second;
          continue;
        }
        if(!has_fan[v])
        {
          has_fan[v] = true;
          root_to_vertex.emplace(root, v);
          continue;
        }
        if(!counted[v])
        {
          counted[v] = true;
          ++rep_.defects.non_manifold_vertices;
          ++rep_.repairs.split_non_manifold_vertices;
        }
        const std::size_t copy = soup_.points.size();
        soup_.points.push_back(soup_.points[v]);
        if(!soup_.point_lines.empty())
          soup_.point_lines.push_back(soup_.point_lines[v]);
        root_to_vertex.emplace(root, copy);
        v = copy;
      }
    }
  }

  void flip_inward_components()
  {
    std::vector<bool> open(n_components_, false);
    for(const auto& g : groups_)
      if(g.second - g.first == 1)
        open[component_[uses_[g.first].face]] = true;
    std::vector<Signed_volume> volume(n_components_);
    std::vector<bool> inward(n_components_, false);
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
    {
      const auto& poly = soup_.polygons[f];
      for(std::size_t i = 1; i + 1 < poly.size(); ++i)
        volume[component_[f]].add_triangle(soup_.points[poly[0]], soup_.points[poly[i]], soup_.points[poly[i + 1]]);
    }
    bool any_open = false, any_inward = false, any_undetermined = false;
    for(std::size_t c = 0; c < n_components_; ++c)
    {
      if(open[c]) { any_open = true; continue; }
      const Orientation_class o = volume[c].orientation();
      if(o == Orientation_class::UNDETERMINED) { any_undetermined = true; continue; }
      if(o == Orientation_class::INWARD)
      {
        any_inward = true;
        inward[c] = true;
        ++rep_.repairs.flipped_inward_components;
      }
    }
    for(std::size_t f = 0; f < soup_.polygons.size(); ++f)
      if(inward[component_[f]])
        std::reverse(soup_.polygons[f].begin(), soup_.polygons[f].end());

    Orientation_class& o = rep_.input_orientation;
    if(rep_.defects.inconsistent_orientation_edges > 0) o = Orientation_class::INCONSISTENT;
    else if(any_inward) o = Orientation_class::INWARD;
    else if(any_open) o = Orientation_class::OPEN;
    else if(any_undetermined) o = Orientation_class::UNDETERMINED;
    else o = Orientation_class::OUTWARD;
  }

  void remove_unreferenced_vertices()
  {
    std::vector<std::size_t> new_index(soup_.points.size(), std::size_t(-1));
    for(const auto& poly : soup_.polygons)
      for(std::size_t v : poly)
        new_index[v] = 0;
    std::size_t n = 0;
    for(std::size_t v = 0; v < soup_.points.size(); ++v)
    {
      if(new_index[v] == std::size_t(-1))
        continue;
      new_index[v] = n;
      soup_.points[n] = soup_.points[v];
      if(!soup_.point_lines.empty())
        soup_.point_lines[n] = soup_.point_lines[v];
      ++n;
    }
    // Merged duplicates are not isolated vertices: count only those no face ever used.
    rep_.repairs.removed_isolated_vertices = soup_.points.size() - n - rep_.defects.duplicate_vertices;
    soup_.points.resize(n);
    if(!soup_.point_lines.empty())
      soup_.point_lines.resize(n);
    for(auto& poly : soup_.polygons)
      for(std::size_t& v : poly)
        v = new_index[v];
  }

  Polygon_soup& soup_;
  Soup_repair_report& rep_;
  Input_problem& problem_;
  std::vector<bool> referenced_;
  std::vector<std::size_t> remap_;
  std::vector<Edge_use> uses_;
  std::vector<std::pair<std::size_t, std::size_t> > groups_; // [first, last) ranges of uses_ per edge
  std::vector<int> flip_;
  std::vector<std::size_t> component_;
  std::size_t n_components_ = 0;
  std::size_t repeated_vertex_faces_ = 0;
};

/// Applies the repair policy to `soup` in place. Returns false and fills `problem` (REFUSED)
/// when the input cannot be repaired safely.
inline bool repair_polygon_soup(Polygon_soup& soup, Soup_repair_report& report, Input_problem& problem)
{
  return Soup_repairer(soup, report, problem).run();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_REPAIR_POLYGON_SOUP_H
