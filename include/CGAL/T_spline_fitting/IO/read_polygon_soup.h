// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Reads OFF, OBJ, PLY or STL into a Polygon_soup, keeping the source line of every record.
//
// Why not CGAL::IO::read_polygon_soup: on the inputs this package must refuse with a located
// message, CGAL 5.5's readers return `false` without saying where (truncated OFF, NaN, index out
// of range), accept some of them silently (negative OBJ indices read as other vertices, 1e300),
// and return no faces at all for PLY `tristrips`. A located, strict reader is part of the
// contract (DESIGN section 9), so the four formats are read here; everything after reading uses CGAL.

#ifndef CGAL_T_SPLINE_FITTING_IO_READ_POLYGON_SOUP_H
#define CGAL_T_SPLINE_FITTING_IO_READ_POLYGON_SOUP_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/Text_scanner.h>
#include <CGAL/T_spline_fitting/IO/internal/read_OBJ_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/read_OFF_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/read_PLY_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/read_STL_soup.h>

#include <algorithm>
#include <cctype>
#include <string>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {

/// Lower-case extension of a file name without the dot ("" if none).
inline std::string file_extension(const std::string& file_name)
{
  const std::size_t slash = file_name.find_last_of("/\\");
  const std::size_t dot = file_name.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = file_name.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

/// Reads `file_name` (format chosen by the extension: off, obj, ply, stl) into `soup`.
/// Returns false and fills `problem` (kind UNREADABLE) when the file cannot be read.
inline bool read_polygon_soup(const std::string& file_name, Polygon_soup& soup, Input_problem& problem)
{
  soup = Polygon_soup();
  soup.file_name = file_name;
  const std::string ext = file_extension(file_name);
  if(ext != "off" && ext != "obj" && ext != "ply" && ext != "stl")
  {
    problem = make_input_problem(Input_problem::UNREADABLE, "unsupported file extension '" + ext + "'", file_name,
                                 "Give an OFF, OBJ, PLY or STL file");
    return false;
  }
  std::string data;
  if(!internal::read_file_to_string(file_name, data))
  {
    problem = make_input_problem(Input_problem::UNREADABLE, "the file cannot be opened", file_name,
                                 "Check the path and the read permission");
    return false;
  }
  if(std::all_of(data.begin(), data.end(), [](char c) { return internal::is_space(c); }))
  {
    problem = make_input_problem(Input_problem::UNREADABLE, "the file is empty", file_name, "Give a file that contains a mesh");
    return false;
  }
  if(ext == "off")
    return internal::read_OFF_soup(data, soup, problem);
  if(ext == "obj")
    return internal::read_OBJ_soup(data, soup, problem);
  if(ext == "ply")
    return internal::read_PLY_soup(data, soup, problem);
  return internal::read_STL_soup(data, soup, problem);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_READ_POLYGON_SOUP_H
