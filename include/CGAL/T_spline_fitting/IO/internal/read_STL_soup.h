// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// STL (binary or ASCII) into a Polygon_soup. STL is a triangle soup: corners with bit-identical
// coordinates are welded into one vertex (nothing else is merged, so distinct vertices that
// merely lie close together stay distinct and show up in the checks).

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_STL_SOUP_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_STL_SOUP_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/Text_scanner.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

// Welds by the bit pattern of the coordinates: exact, and safe for NaN (no comparisons).
class Corner_welder
{
public:
  explicit Corner_welder(Polygon_soup& soup) : soup_(soup) {}

  std::size_t index(const std::array<double, 3>& p, std::size_t line)
  {
    Key key;
    std::memcpy(key.data(), p.data(), sizeof(Key));
    auto res = map_.emplace(key, soup_.points.size());
    if(res.second)
    {
      soup_.points.push_back(p);
      if(line != 0)
        soup_.point_lines.push_back(line);
    }
    return res.first->second;
  }

private:
  typedef std::array<std::uint64_t, 3> Key;
  struct Key_hash
  {
    std::size_t operator()(const Key& k) const
    {
      std::uint64_t h = 1469598103934665603ull;
      for(std::uint64_t x : k)
        h = (h ^ x) * 1099511628211ull + (h >> 29);
      return static_cast<std::size_t>(h);
    }
  };
  Polygon_soup& soup_;
  std::unordered_map<Key, std::size_t, Key_hash> map_;
};

inline float read_le_float(const unsigned char* p)
{
  std::uint32_t u = std::uint32_t(p[0]) | (std::uint32_t(p[1]) << 8) | (std::uint32_t(p[2]) << 16) | (std::uint32_t(p[3]) << 24);
  float f;
  std::memcpy(&f, &u, 4);
  return f;
}

inline bool read_binary_STL_soup(std::string_view data, Polygon_soup& soup, Input_problem& problem)
{
  const unsigned char* bytes = reinterpret_cast<const unsigned char*>(data.data());
  const std::uint32_t n = std::uint32_t(bytes[80]) | (std::uint32_t(bytes[81]) << 8) | (std::uint32_t(bytes[82]) << 16) |
                          (std::uint32_t(bytes[83]) << 24);
  const unsigned long long needed = 84ull + 50ull * n;
  if(needed > data.size())
  {
    problem = make_input_problem(Input_problem::UNREADABLE,
                                 "binary STL announces " + std::to_string(n) + " triangles (" + std::to_string(needed) +
                                 " bytes) but the file has only " + std::to_string(data.size()) + " bytes",
                                 soup.file_name, "The file is truncated: export it again");
    return false;
  }
  soup.format = "STL (binary)";
  Corner_welder welder(soup);
  soup.polygons.reserve(n);
  for(std::uint32_t t = 0; t < n; ++t)
  {
    const unsigned char* rec = bytes + 84 + 50ull * t + 12; // skip the facet normal
    std::vector<std::size_t> tri(3);
    for(int c = 0; c < 3; ++c)
    {
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k)
        p[k] = read_le_float(rec + 12 * c + 4 * k);
      tri[c] = welder.index(p, 0);
    }
    soup.polygons.push_back(std::move(tri));
  }
  return true;
}

inline bool read_ASCII_STL_soup(std::string_view text, Polygon_soup& soup, Input_problem& problem)
{
  auto fail = [&](std::size_t line, const std::string& what) {
    problem = make_input_problem(Input_problem::UNREADABLE, what, soup.file_name + ", line " + std::to_string(line),
                                 "Check that the file is a complete ASCII STL file or export it again");
    return false;
  };
  soup.format = "STL (ASCII)";
  Corner_welder welder(soup);
  Line_reader reader(text);
  std::vector<std::string_view> tok;
  std::vector<std::size_t> facet;
  std::size_t facet_line = 0;
  bool in_facet = false, ended = false;
  while(reader.next_tokens(tok, '\0'))
  {
    const std::string_view key = tok[0];
    if(key == "facet")
    {
      if(in_facet)
        return fail(reader.line_number(), "a new facet starts before the previous one ends");
      in_facet = true;
      facet.clear();
      facet_line = reader.line_number();
    }
    else if(key == "vertex")
    {
      if(!in_facet)
        return fail(reader.line_number(), "vertex record outside a facet");
      if(tok.size() < 4)
        return fail(reader.line_number(), "vertex record with fewer than 3 coordinates");
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k)
        if(parse_double(tok[k + 1], p[k]) == Number_status::MALFORMED)
          return fail(reader.line_number(), "the coordinate " + quote(tok[k + 1]) + " is not a number");
      facet.push_back(welder.index(p, reader.line_number()));
    }
    else if(key == "endfacet")
    {
      if(!in_facet)
        return fail(reader.line_number(), "endfacet without facet");
      if(facet.size() != 3)
        return fail(reader.line_number(), "facet with " + std::to_string(facet.size()) + " vertices instead of 3");
      soup.polygons.push_back(facet);
      soup.polygon_lines.push_back(facet_line);
      in_facet = false;
    }
    else if(key == "endsolid")
      ended = true;
  }
  if(in_facet || !ended)
    return fail(reader.line_number(), "the file ends inside a solid (no endsolid)");
  return true;
}

inline bool read_STL_soup(std::string_view data, Polygon_soup& soup, Input_problem& problem)
{
  // Binary files may also start with "solid" in their header: the size decides first.
  if(data.size() >= 84)
  {
    const unsigned char* b = reinterpret_cast<const unsigned char*>(data.data());
    const unsigned long long n = std::uint32_t(b[80]) | (std::uint32_t(b[81]) << 8) | (std::uint32_t(b[82]) << 16) |
                                 (std::uint32_t(b[83]) << 24);
    if(84ull + 50ull * n == data.size())
      return read_binary_STL_soup(data, soup, problem);
  }
  std::size_t first = 0;
  while(first < data.size() && is_space(data[first]))
    ++first;
  // A binary header may start with "solid" as well; text never holds NUL bytes.
  const bool text = data.substr(0, 1024).find('\0') == std::string_view::npos;
  if(data.substr(first, 5) == "solid" && text)
    return read_ASCII_STL_soup(data, soup, problem);
  if(data.size() >= 84)
    return read_binary_STL_soup(data, soup, problem);
  problem = make_input_problem(Input_problem::UNREADABLE, "the file is neither ASCII STL nor a complete binary STL",
                               soup.file_name, "Export the mesh again as STL, OFF, OBJ or PLY");
  return false;
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_STL_SOUP_H
