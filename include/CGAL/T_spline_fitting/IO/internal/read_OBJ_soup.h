// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Wavefront OBJ (`v` and `f` records) into a Polygon_soup with line numbers. Face corners may be
// `i`, `i/t`, `i//n` or `i/t/n`; negative indices count back from the last vertex read so far.
// Everything else (texture coordinates, normals, groups, materials, lines, points) is ignored.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OBJ_SOUP_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OBJ_SOUP_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/Text_scanner.h>

#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

inline bool read_OBJ_soup(std::string_view text, Polygon_soup& soup, Input_problem& problem)
{
  const std::string& file = soup.file_name;
  auto fail = [&](std::size_t line, const std::string& what, const std::string& advice) {
    problem = make_input_problem(Input_problem::UNREADABLE, what, file + ", line " + std::to_string(line), advice);
    return false;
  };
  const std::string fix = "Repair the record or export the mesh again";
  soup.format = "OBJ (ASCII)";

  // Positive indices may refer to vertices defined later in the file: check them at the end.
  std::vector<long long> raw_index;
  std::vector<std::size_t> polygon_starts;

  Line_reader reader(text);
  std::vector<std::string_view> tok;
  while(reader.next_tokens(tok))
  {
    if(tok[0] == "v")
    {
      if(tok.size() < 4)
        return fail(reader.line_number(), "vertex record with " + std::to_string(tok.size() - 1) + " coordinates instead of 3", fix);
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k)
        if(parse_double(tok[k + 1], p[k]) == Number_status::MALFORMED)
          return fail(reader.line_number(), "vertex " + std::to_string(soup.points.size()) + " has the coordinate " +
                      quote(tok[k + 1]) + ", which is not a number", fix);
      soup.points.push_back(p);
      soup.point_lines.push_back(reader.line_number());
    }
    else if(tok[0] == "f")
    {
      polygon_starts.push_back(raw_index.size());
      for(std::size_t j = 1; j < tok.size(); ++j)
      {
        std::string_view corner = tok[j].substr(0, tok[j].find('/'));
        long long idx = 0;
        if(!parse_integer(corner, idx) || idx == 0)
          return fail(reader.line_number(), "face " + std::to_string(polygon_starts.size() - 1) + " has the corner " +
                      quote(tok[j]) + ", which is not a valid vertex reference", fix);
        if(idx < 0)
        {
          idx += static_cast<long long>(soup.points.size());
          if(idx < 0)
            return fail(reader.line_number(), "face " + std::to_string(polygon_starts.size() - 1) + " has the relative index " +
                        quote(corner) + ", which points before the first vertex", fix);
        }
        else
          idx -= 1;
        raw_index.push_back(idx);
      }
      soup.polygon_lines.push_back(reader.line_number());
    }
  }

  polygon_starts.push_back(raw_index.size());
  const long long nv = static_cast<long long>(soup.points.size());
  soup.polygons.resize(polygon_starts.size() - 1);
  for(std::size_t f = 0; f + 1 < polygon_starts.size(); ++f)
  {
    for(std::size_t j = polygon_starts[f]; j < polygon_starts[f + 1]; ++j)
    {
      if(raw_index[j] >= nv)
        return fail(soup.polygon_lines[f], "face " + std::to_string(f) + " uses vertex " + std::to_string(raw_index[j] + 1) +
                    " but the file defines only " + std::to_string(nv) + " vertices",
                    "Repair the face list or export the mesh again");
      soup.polygons[f].push_back(static_cast<std::size_t>(raw_index[j]));
    }
  }
  return true;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OBJ_SOUP_H
