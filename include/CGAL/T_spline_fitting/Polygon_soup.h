// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Points and polygons as read from a file, before any check or repair, with the source line of
// every record so that problems can be reported where the user will find them.

#ifndef CGAL_T_SPLINE_FITTING_POLYGON_SOUP_H
#define CGAL_T_SPLINE_FITTING_POLYGON_SOUP_H

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

struct Polygon_soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > polygons;
  /// 1-based line of each point / polygon in a text file; empty for binary files.
  std::vector<std::size_t> point_lines, polygon_lines;
  std::string file_name; ///< as given by the user, for messages
  std::string format;    ///< e.g. "OFF (ASCII)", "PLY (binary little-endian, tristrips)"

  bool has_lines() const { return !point_lines.empty() || !polygon_lines.empty(); }

  /// "file, line 12 (vertex 7)" or "file, vertex 7" for binary input.
  std::string where_point(std::size_t i) const { return where("vertex", i, point_lines); }
  std::string where_polygon(std::size_t i) const { return where("face", i, polygon_lines); }

private:
  std::string where(const char* what, std::size_t i, const std::vector<std::size_t>& lines) const
  {
    std::string s = file_name.empty() ? std::string() : file_name + ", ";
    if(i < lines.size() && lines[i] != 0)
      return s + "line " + std::to_string(lines[i]) + " (" + what + " " + std::to_string(i) + ")";
    return s + what + " " + std::to_string(i);
  }
};

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_POLYGON_SOUP_H
