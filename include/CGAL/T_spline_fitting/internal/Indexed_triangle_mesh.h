// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A compact, index-based copy of the combinatorics of a triangle FaceGraph, with its edge lengths.
// The conformal-structure stages run their linear algebra and their combinatorial sweeps on it, so
// they work on any FaceGraph and on intrinsic triangulations (which have no vertex positions).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_INDEXED_TRIANGLE_MESH_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_INDEXED_TRIANGLE_MESH_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

constexpr std::size_t no_index = std::numeric_limits<std::size_t>::max();

struct Vertex_pair_hash
{
  std::size_t operator()(const std::pair<std::size_t, std::size_t>& p) const
  {
    return std::hash<std::size_t>()(p.first * 0x9E3779B97F4A7C15ull ^ p.second);
  }
};

/// Faces are ccw corner triples; edge `i` of a face goes from corner `i` to corner `i+1`; every edge
/// has a canonical orientation (the one of `halfedge(e)` in the source graph) and `face_sign[f][i]`
/// is +1 when edge `i` of `f` runs along it. A 1-cochain is a value per edge on its canonical
/// orientation. Vertex rings are stored ccw as (face, corner) pairs.
struct Indexed_triangle_mesh
{
  std::size_t nv = 0, ne = 0, nf = 0;
  std::vector<std::array<std::size_t, 3> > face_vertex, face_edge;
  std::vector<std::array<int, 3> > face_sign;
  std::vector<std::array<std::size_t, 2> > edge_vertex;     ///< canonical source, target
  std::vector<std::array<std::size_t, 2> > edge_face;       ///< face left of the canonical orientation, then right (no_index on a border)
  std::vector<std::array<int, 2> > edge_local;              ///< index of the edge inside each of its faces
  std::vector<double> length;                               ///< per edge

  // ccw rings: ring[ring_begin[v] .. ring_begin[v+1]) ; a border ring starts at the face after the border
  std::vector<std::size_t> ring_begin;
  std::vector<std::pair<std::size_t, int> > ring;
  std::vector<bool> on_border;

  bool is_border_edge(std::size_t e) const { return edge_face[e][0] == no_index || edge_face[e][1] == no_index; }

  /// The face across edge `i` of face `f` (no_index on the border).
  std::size_t opposite_face(std::size_t f, int i) const
  {
    const std::size_t e = face_edge[f][i];
    return edge_face[e][0] == f && edge_local[e][0] == i ? edge_face[e][1] : edge_face[e][0];
  }

  /// Value of cochain `c` on edge `i` of face `f`, oriented along the face.
  template <typename Cochain>
  typename Cochain::value_type along_face(const Cochain& c, std::size_t f, int i) const
  {
    return face_sign[f][i] > 0 ? c[face_edge[f][i]] : -c[face_edge[f][i]];
  }

  /// Builds the ccw rings; returns false (and the offending vertex) if a vertex is non-manifold.
  bool build_rings(std::size_t& bad_vertex)
  {
    // corners per vertex, then walk around each vertex from a border start if there is one
    std::vector<std::size_t> count(nv + 1, 0);
    for(std::size_t f = 0; f < nf; ++f)
      for(int c = 0; c < 3; ++c)
        ++count[face_vertex[f][c] + 1];
    for(std::size_t v = 0; v < nv; ++v)
      count[v + 1] += count[v];
    std::vector<std::pair<std::size_t, int> > corners(count[nv]);
    std::vector<std::size_t> fill(count.begin(), count.end() - 1);
    for(std::size_t f = 0; f < nf; ++f)
      for(int c = 0; c < 3; ++c)
        corners[fill[face_vertex[f][c]]++] = std::make_pair(f, c);

    ring_begin.assign(nv + 1, 0);
    ring.assign(corners.size(), std::make_pair(no_index, 0));
    on_border.assign(nv, false);
    for(std::size_t v = 0; v < nv; ++v)
    {
      const std::size_t b = count[v], n = count[v + 1] - count[v];
      ring_begin[v] = b;
      if(n == 0)
      {
        bad_vertex = v;
        return false;
      }
      // start: a corner whose clockwise neighbour (across edge c) does not exist
      std::pair<std::size_t, int> start = corners[b];
      for(std::size_t k = b; k < b + n; ++k)
        if(opposite_face(corners[k].first, corners[k].second) == no_index)
        {
          start = corners[k];
          on_border[v] = true;
          break;
        }
      std::pair<std::size_t, int> cur = start;
      std::size_t k = 0;
      do
      {
        if(k == n)
        {
          bad_vertex = v;
          return false;
        }
        ring[b + k++] = cur;
        const std::size_t g = opposite_face(cur.first, (cur.second + 2) % 3);
        if(g == no_index)
          break;
        int cg = 0;
        while(cg < 3 && face_vertex[g][cg] != v)
          ++cg;
        if(cg == 3)
        {
          bad_vertex = v;
          return false;
        }
        cur = std::make_pair(g, cg);
      } while(cur != start);
      if(k != n)
      {
        bad_vertex = v;
        return false;
      }
    }
    ring_begin[nv] = corners.size();
    return true;
  }

  std::size_t ring_size(std::size_t v) const { return ring_begin[v + 1] - ring_begin[v]; }
  const std::pair<std::size_t, int>& ring_corner(std::size_t v, std::size_t j) const { return ring[ring_begin[v] + j]; }
};

/// Descriptors of the source graph in the order of the indices of an `Indexed_triangle_mesh`.
template <typename TriangleMesh>
struct Mesh_indexing
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  std::vector<vertex_descriptor> vertices;
  std::vector<edge_descriptor> edges;
  std::vector<face_descriptor> faces;
};

/// Copies the combinatorics and the edge lengths of `tm`. Returns an empty string on success,
/// otherwise what is wrong (not a triangle mesh, non-manifold vertex, zero-length edge).
template <typename TriangleMesh, typename VertexPointMap, typename GeomTraits>
std::string build_indexed_triangle_mesh(const TriangleMesh& tm, VertexPointMap vpm, const GeomTraits& gt,
                                        Indexed_triangle_mesh& m, Mesh_indexing<TriangleMesh>& ix)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typename GeomTraits::Compute_squared_distance_3 sqd = gt.compute_squared_distance_3_object();

  ix.vertices.assign(vertices(tm).begin(), vertices(tm).end());
  ix.edges.assign(edges(tm).begin(), edges(tm).end());
  ix.faces.assign(faces(tm).begin(), faces(tm).end());
  auto vid = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  auto eid = get(CGAL::dynamic_edge_property_t<std::size_t>(), tm);
  auto fid = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  for(std::size_t i = 0; i < ix.vertices.size(); ++i) put(vid, ix.vertices[i], i);
  for(std::size_t i = 0; i < ix.edges.size(); ++i) put(eid, ix.edges[i], i);
  for(std::size_t i = 0; i < ix.faces.size(); ++i) put(fid, ix.faces[i], i);

  m = Indexed_triangle_mesh();
  m.nv = ix.vertices.size();
  m.ne = ix.edges.size();
  m.nf = ix.faces.size();
  m.edge_vertex.resize(m.ne);
  m.edge_face.assign(m.ne, {{no_index, no_index}});
  m.edge_local.assign(m.ne, {{-1, -1}});
  m.length.resize(m.ne);
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const halfedge_descriptor h = halfedge(ix.edges[e], tm);
    m.edge_vertex[e] = {{get(vid, source(h, tm)), get(vid, target(h, tm))}};
    m.length[e] = std::sqrt(CGAL::to_double(sqd(get(vpm, source(h, tm)), get(vpm, target(h, tm)))));
    if(!(m.length[e] > 0))
      return "edge " + std::to_string(e) + " has zero length";
  }
  m.face_vertex.resize(m.nf);
  m.face_edge.resize(m.nf);
  m.face_sign.resize(m.nf);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const halfedge_descriptor h0 = halfedge(ix.faces[f], tm);
    if(next(next(next(h0, tm), tm), tm) != h0)
      return "face " + std::to_string(f) + " is not a triangle";
    halfedge_descriptor h = h0;
    for(int i = 0; i < 3; ++i, h = next(h, tm))
    {
      const std::size_t e = get(eid, edge(h, tm));
      m.face_vertex[f][i] = get(vid, source(h, tm));
      m.face_edge[f][i] = e;
      const bool canonical = (h == halfedge(ix.edges[e], tm));
      m.face_sign[f][i] = canonical ? 1 : -1;
      m.edge_face[e][canonical ? 0 : 1] = f;
      m.edge_local[e][canonical ? 0 : 1] = i;
    }
  }
  std::size_t bad = 0;
  if(!m.build_rings(bad))
    return "vertex " + std::to_string(bad) + " is isolated or non-manifold";
  return std::string();
}

/// Builds the mesh from ccw vertex triples and the vertex positions (edge lengths from them). An
/// edge's canonical orientation is the one of the first face that uses it. Returns "" on success.
inline std::string build_indexed_triangle_mesh(const std::vector<std::array<std::size_t, 3> >& faces,
                                               const std::vector<std::array<double, 3> >& points,
                                               Indexed_triangle_mesh& m)
{
  m = Indexed_triangle_mesh();
  m.nv = points.size();
  m.nf = faces.size();
  m.face_vertex = faces;
  m.face_edge.resize(m.nf);
  m.face_sign.resize(m.nf);
  std::unordered_map<std::pair<std::size_t, std::size_t>, std::size_t, Vertex_pair_hash> index;
  for(std::size_t f = 0; f < m.nf; ++f)
    for(int i = 0; i < 3; ++i)
    {
      const std::size_t a = faces[f][i], b = faces[f][(i + 1) % 3];
      const auto found = index.find(std::make_pair(b, a));
      if(found != index.end())
      {
        const std::size_t e = found->second;
        if(m.edge_face[e][1] != no_index)
          return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") has more than two faces";
        m.edge_face[e][1] = f;
        m.edge_local[e][1] = i;
        m.face_edge[f][i] = e;
        m.face_sign[f][i] = -1;
        continue;
      }
      if(!index.emplace(std::make_pair(a, b), m.edge_vertex.size()).second)
        return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") is used twice in the same direction";
      const std::size_t e = m.edge_vertex.size();
      m.edge_vertex.push_back({{a, b}});
      m.edge_face.push_back({{f, no_index}});
      m.edge_local.push_back({{i, -1}});
      double d = 0;
      for(int k = 0; k < 3; ++k) d += (points[a][k] - points[b][k]) * (points[a][k] - points[b][k]);
      m.length.push_back(std::sqrt(d));
      if(!(m.length.back() > 0))
        return "edge (" + std::to_string(a) + ", " + std::to_string(b) + ") has zero length";
      m.face_edge[f][i] = e;
      m.face_sign[f][i] = 1;
    }
  m.ne = m.edge_vertex.size();
  std::size_t bad = 0;
  if(!m.build_rings(bad))
    return "vertex " + std::to_string(bad) + " is isolated or non-manifold";
  return std::string();
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_INDEXED_TRIANGLE_MESH_H
