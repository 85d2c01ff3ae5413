// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// ASCII OFF (and its COFF / NOFF / STOFF variants) into a Polygon_soup with line numbers.
// One record per line, as every common writer does; extra values after the coordinates or the
// face indices (colours, normals, texture coordinates) are ignored.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OFF_SOUP_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OFF_SOUP_H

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

inline bool read_OFF_soup(std::string_view text, Polygon_soup& soup, Input_problem& problem)
{
  const std::string& file = soup.file_name;
  auto fail = [&](std::size_t line, const std::string& what, const std::string& advice) {
    problem = make_input_problem(Input_problem::UNREADABLE, what, file + ", line " + std::to_string(line), advice);
    return false;
  };
  const std::string fix = "Check that the file is a complete OFF file (header, counts, vertices, faces)";

  Line_reader reader(text);
  std::vector<std::string_view> tok;
  if(!reader.next_tokens(tok))
    return fail(reader.line_number(), "the file has no OFF header", fix);

  std::string_view keyword = tok[0];
  if(keyword.size() < 3 || keyword.substr(keyword.size() - 3) != "OFF")
    return fail(reader.line_number(), "the first keyword is " + quote(keyword) + ", not OFF", fix);
  if(keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
    return fail(reader.line_number(), "4D and nD OFF files are not supported", "Write the mesh as a 3D OFF file");
  if(tok.size() > 1 && tok[1] == "BINARY")
    return fail(reader.line_number(), "binary OFF is not supported", "Convert the file to ASCII OFF, OBJ, PLY or STL");
  soup.format = "OFF (ASCII)";

  // The counts may follow the keyword on the same line.
  std::vector<std::string_view> counts(tok.begin() + 1, tok.end());
  if(counts.empty())
  {
    if(!reader.next_tokens(tok))
      return fail(reader.line_number(), "the file ends before the vertex and face counts", fix);
    counts = tok;
  }
  long long nv = 0, nf = 0;
  if(counts.size() < 2 || !parse_integer(counts[0], nv) || !parse_integer(counts[1], nf) || nv < 0 || nf < 0)
    return fail(reader.line_number(), "expected the vertex, face and edge counts, found " + quote(counts.empty() ? "" : counts[0]), fix);
  // A count larger than the file could hold means a corrupt header; do not reserve for it.
  if(static_cast<unsigned long long>(nv) + static_cast<unsigned long long>(nf) > text.size())
    return fail(reader.line_number(), "the header announces " + std::to_string(nv) + " vertices and " + std::to_string(nf) +
                " faces, more than the file can hold", fix);
  const std::size_t counts_line = reader.line_number();

  soup.points.reserve(nv);
  soup.point_lines.reserve(nv);
  for(long long i = 0; i < nv; ++i)
  {
    if(!reader.next_tokens(tok))
      return fail(reader.line_number(), "the file ends after " + std::to_string(i) + " of the " + std::to_string(nv) +
                  " vertices announced on line " + std::to_string(counts_line), "The file is truncated: export it again");
    if(tok.size() < 3)
      return fail(reader.line_number(), "vertex " + std::to_string(i) + " has " + std::to_string(tok.size()) + " coordinates instead of 3", fix);
    std::array<double, 3> p;
    for(int k = 0; k < 3; ++k)
      if(parse_double(tok[k], p[k]) == Number_status::MALFORMED)
        return fail(reader.line_number(), "vertex " + std::to_string(i) + " has the coordinate " + quote(tok[k]) + ", which is not a number", fix);
    soup.points.push_back(p);
    soup.point_lines.push_back(reader.line_number());
  }

  soup.polygons.reserve(nf);
  soup.polygon_lines.reserve(nf);
  for(long long i = 0; i < nf; ++i)
  {
    if(!reader.next_tokens(tok))
      return fail(reader.line_number(), "the file ends after " + std::to_string(i) + " of the " + std::to_string(nf) +
                  " faces announced on line " + std::to_string(counts_line), "The file is truncated: export it again");
    long long k = 0;
    if(!parse_integer(tok[0], k) || k < 0)
      return fail(reader.line_number(), "face " + std::to_string(i) + " starts with " + quote(tok[0]) + " instead of its vertex count", fix);
    if(static_cast<long long>(tok.size()) < k + 1)
      return fail(reader.line_number(), "face " + std::to_string(i) + " announces " + std::to_string(k) + " vertices but lists " +
                  std::to_string(tok.size() - 1), fix);
    std::vector<std::size_t> polygon(k);
    for(long long j = 0; j < k; ++j)
    {
      long long idx = 0;
      if(!parse_integer(tok[j + 1], idx))
        return fail(reader.line_number(), "face " + std::to_string(i) + " has the vertex index " + quote(tok[j + 1]) + ", which is not an integer", fix);
      if(idx < 0 || idx >= nv)
        return fail(reader.line_number(), "face " + std::to_string(i) + " uses vertex index " + std::to_string(idx) +
                    ", outside the valid range 0.." + std::to_string(nv - 1),
                    "Repair the face list or export the mesh again");
      polygon[j] = static_cast<std::size_t>(idx);
    }
    soup.polygons.push_back(std::move(polygon));
    soup.polygon_lines.push_back(reader.line_number());
  }
  return true;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_OFF_SOUP_H
