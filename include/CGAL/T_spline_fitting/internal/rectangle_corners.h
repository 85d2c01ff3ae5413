// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The four boundary corners of a disk's rectangle map. Geometric corners where the boundary has
// them: the geodesic turning angle summed over +-1/40 of the loop length (single-vertex turning
// picks scan noise) above pi/3, at least 1/20 of the loop apart, each placed at the peak of the
// same sum weighted by a hat function (a sharp corner makes the plain sum a plateau). Missing corners are put
// at the arc-length middle of the longest remaining gap; a boundary without any corner gets four
// corners at equal arc length from its most turning point. Both rules keep the corners far apart,
// so that no side is a single edge and no corner is squeezed between two others. A strip's end
// narrower than the window gives one peak of about pi, which is split into its two corners.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_RECTANGLE_CORNERS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_RECTANGLE_CORNERS_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/boundary_loops.h>
#include <CGAL/T_spline_fitting/internal/cotangent_weights.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Chosen_corners
{
  enum Rule { GEOMETRIC, COMPLETED, ARC_LENGTH };
  std::array<std::size_t, 4> position{{0, 0, 0, 0}}; ///< indices into the loop, increasing
  Rule rule = ARC_LENGTH;
  std::vector<double> smoothed_turning;              ///< per loop vertex: turning within +-L/40
};

inline double cyclic_distance(double a, double b, double length)
{
  const double d = std::abs(a - b);
  return std::min(d, length - d);
}

/// Geodesic turning angle pi - (sum of interior angles) at every loop vertex.
inline std::vector<double> boundary_turning(const Indexed_triangle_mesh& m, const Boundary_loop& loop)
{
  std::vector<double> t;
  for(std::size_t v : loop.vertices)
  {
    double sum = 0;
    for(std::size_t j = 0; j < m.ring_size(v); ++j)
    {
      const std::pair<std::size_t, int> fc = m.ring_corner(v, j);
      sum += corner_angle(face_lengths(m, fc.first), fc.second);
    }
    t.push_back(M_PI - sum);
  }
  return t;
}

/// The two corners of a narrow end (a strip's end cap narrower than the window) merge into one
/// peak of about pi. Such a peak is split in two, each the vertex of most turning within 1/8 of
/// the window (`fine`), the second at least a quarter of the window from the first and two edges
/// away, both turning by at least half the threshold; a round cap, whose turning is spread, stays
/// one corner. Without the split a strip's ends become single corners and the middle of its long
/// sides the others, and the map squeezes the ends to points.
inline void split_narrow_ends(const Boundary_loop& loop, const std::vector<double>& fine,
                              const std::vector<double>& smoothed, double window, double threshold,
                              std::vector<std::size_t>& chosen)
{
  const std::size_t n = loop.vertices.size();
  const double L = loop.length;
  auto steps = [&](std::size_t a, std::size_t b) {
    const std::size_t d = a > b ? a - b : b - a;
    return (std::min)(d, n - d);
  };
  const std::vector<std::size_t> peaks = chosen;
  for(std::size_t peak : peaks)
  {
    if(chosen.size() == 4)
      break;
    if(smoothed[peak] < 2 * threshold)
      continue;
    auto best_within_window = [&](auto admissible) {
      std::size_t best = n;
      for(std::size_t j = 0; j < n; ++j)
        if(cyclic_distance(loop.arc[j], loop.arc[peak], L) <= window && admissible(j) &&
           (best == n || fine[j] > fine[best]))
          best = j;
      return best;
    };
    const std::size_t first = best_within_window([](std::size_t) { return true; });
    const std::size_t second = best_within_window([&](std::size_t j) {
      if(cyclic_distance(loop.arc[j], loop.arc[first], L) < window / 4 || steps(j, first) < 2)
        return false;
      for(std::size_t k : chosen)
        if(k != peak && steps(j, k) < 2)
          return false;
      return true;
    });
    if(second == n || fine[first] < threshold / 2 || fine[second] < threshold / 2)
      continue;
    *std::find(chosen.begin(), chosen.end(), peak) = first;
    chosen.push_back(second);
  }
}

inline Chosen_corners choose_rectangle_corners(const Indexed_triangle_mesh& m, const Boundary_loop& loop)
{
  Chosen_corners c;
  const std::size_t n = loop.vertices.size();
  const double L = loop.length, window = L / 40, separation = L / 20, threshold = M_PI / 3;
  const std::vector<double> turning = boundary_turning(m, loop);
  c.smoothed_turning.assign(n, 0.0);
  std::vector<double> peaked(n, 0.0), fine(n, 0.0);
  for(std::size_t i = 0; i < n; ++i)
    for(std::size_t j = 0; j < n; ++j)
    {
      const double d = cyclic_distance(loop.arc[i], loop.arc[j], L);
      if(d <= window)
      {
        c.smoothed_turning[i] += turning[j];
        peaked[i] += turning[j] * (1 - d / window);
        if(d <= window / 8)
          fine[i] += turning[j];
      }
    }

  std::vector<std::size_t> order(n);
  for(std::size_t i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return peaked[a] > peaked[b] || (peaked[a] == peaked[b] && a < b);
  });
  std::vector<std::size_t> chosen;
  for(std::size_t i : order)
  {
    if(chosen.size() == 4)
      break;
    if(c.smoothed_turning[i] < threshold)
      continue;
    bool far = true;
    for(std::size_t j : chosen)
      far = far && cyclic_distance(loop.arc[i], loop.arc[j], L) > separation;
    if(far)
      chosen.push_back(i);
  }
  split_narrow_ends(loop, fine, c.smoothed_turning, window, threshold, chosen);
  auto nearest_to_arc = [&](double s) {
    s = std::fmod(s + L, L);
    std::size_t best = 0;
    for(std::size_t i = 1; i < n; ++i)
      if(cyclic_distance(loop.arc[i], s, L) < cyclic_distance(loop.arc[best], s, L))
        best = i;
    return best;
  };
  if(chosen.empty())
  {
    c.rule = Chosen_corners::ARC_LENGTH;
    const double s0 = loop.arc[order.front()];
    for(int k = 0; k < 4; ++k)
      chosen.push_back(nearest_to_arc(s0 + k * L / 4));
  }
  else
  {
    c.rule = chosen.size() == 4 ? Chosen_corners::GEOMETRIC : Chosen_corners::COMPLETED;
    while(chosen.size() < 4)
    {
      std::sort(chosen.begin(), chosen.end());
      double longest = -1, middle = 0;
      for(std::size_t k = 0; k < chosen.size(); ++k)
      {
        const double a = loop.arc[chosen[k]];
        const double b = k + 1 < chosen.size() ? loop.arc[chosen[k + 1]] : loop.arc[chosen[0]] + L;
        if(b - a > longest)
        {
          longest = b - a;
          middle = 0.5 * (a + b);
        }
      }
      chosen.push_back(nearest_to_arc(middle));
    }
  }
  std::sort(chosen.begin(), chosen.end());
  for(int k = 0; k < 4; ++k)
    c.position[k] = chosen[k];
  return c;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_RECTANGLE_CORNERS_H
