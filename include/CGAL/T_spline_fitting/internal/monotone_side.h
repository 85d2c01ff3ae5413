// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A side of the rectangle map that turns back on itself. Along a side where a coordinate is free
// (Neumann), a border vertex whose edges have negative cotangent weights (an obtuse angle across a
// border edge, as at one half of every split ear: the two angles at the chord's midpoint add up to
// pi) is no convex combination of its neighbours, and its free coordinate can overshoot theirs.
// The side then runs back and forth in the chart (face_scan: 22 turns at its ear tips), and the
// surface's edge, which follows the side, is asked for a zigzag between samples that are out of
// order. No edge flip mends a border edge, and setting such weights to 0 costs the map its linear
// precision (a planar mesh is no longer mapped exactly), so the side is put in order after the
// solve instead: by the pool-adjacent-violators fit (the closest monotone sequence in least
// squares), whose pooled runs are then spread evenly around their value. A side already in order
// is left exactly as it is.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_MONOTONE_SIDE_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_MONOTONE_SIDE_H

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Makes `t`, the free coordinate of the vertices of one side in order along it (its two corners
/// first and last, kept), strictly monotone from t.front() to t.back(), changing only the runs of
/// vertices that are out of order. Returns how many values changed.
inline std::size_t make_side_monotone(std::vector<double>& t)
{
  const std::size_t n = t.size();
  if(n < 3)
    return 0;
  const double sign = t.back() >= t.front() ? 1 : -1;
  // pool adjacent violators over the inner vertices, on s = sign * t (increasing)
  struct Block { double sum; std::size_t first, count; double value() const { return sum / double(count); } };
  std::vector<Block> blocks;
  for(std::size_t i = 1; i + 1 < n; ++i)
  {
    blocks.push_back({sign * t[i], i, 1});
    while(blocks.size() > 1 && blocks[blocks.size() - 2].value() >= blocks.back().value())
    {
      const Block b = blocks.back();
      blocks.pop_back();
      blocks.back().sum += b.sum;
      blocks.back().count += b.count;
    }
  }
  const double low = sign * t.front(), high = sign * t.back();
  std::size_t changed = 0;
  for(std::size_t k = 0; k < blocks.size(); ++k)
  {
    const Block& b = blocks[k];
    if(b.count == 1 && b.value() > low && b.value() < high)
      continue;
    // spread the run evenly over the middle halves of the gaps to its neighbours
    const double c = std::min(high, std::max(low, b.value()));
    const double below = k > 0 ? std::min(high, std::max(low, blocks[k - 1].value())) : low;
    const double above = k + 1 < blocks.size() ? std::min(high, std::max(low, blocks[k + 1].value())) : high;
    const double from = 0.5 * (below + c), to = 0.5 * (c + above);
    for(std::size_t j = 0; j < b.count; ++j)
    {
      t[b.first + j] = sign * (from + (to - from) * double(j + 1) / double(b.count + 1));
      ++changed;
    }
  }
  return changed;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_MONOTONE_SIDE_H
