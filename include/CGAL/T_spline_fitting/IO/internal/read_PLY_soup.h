// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// PLY (ASCII, binary little- and big-endian) into a Polygon_soup. Reads the `vertex` element
// (x, y, z of any numeric type; other properties skipped), the `face` element (list property
// `vertex_indices` or `vertex_index`) and the `tristrips` element (strips separated by -1, with
// alternating winding), and skips every other element. CGAL 5.5's PLY reader returns no faces for
// `tristrips` files, which real scanners write, hence this reader.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_PLY_SOUP_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_PLY_SOUP_H

#include <CGAL/T_spline_fitting/Input_problem.h>
#include <CGAL/T_spline_fitting/Polygon_soup.h>
#include <CGAL/T_spline_fitting/IO/internal/Text_scanner.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

struct PLY_property
{
  std::string name;
  int size = 0;             // bytes of the value (or of the list items)
  bool is_float = false, is_signed = false;
  bool is_list = false;
  int count_size = 0;       // bytes of the list count
  bool count_signed = false;
};

struct PLY_element
{
  std::string name;
  std::size_t count = 0;
  std::vector<PLY_property> properties;
};

// Maps a PLY type name to (size, float, signed); false for an unknown name.
inline bool PLY_type(std::string_view t, int& size, bool& is_float, bool& is_signed)
{
  struct Entry { const char* a; const char* b; int size; bool f, s; };
  static const Entry table[] = {{"char", "int8", 1, false, true},     {"uchar", "uint8", 1, false, false},
                                {"short", "int16", 2, false, true},   {"ushort", "uint16", 2, false, false},
                                {"int", "int32", 4, false, true},     {"uint", "uint32", 4, false, false},
                                {"float", "float32", 4, true, true},  {"double", "float64", 8, true, true}};
  for(const Entry& e : table)
    if(t == e.a || t == e.b)
    {
      size = e.size; is_float = e.f; is_signed = e.s;
      return true;
    }
  return false;
}

// Values of the body, read one at a time from ASCII tokens or binary bytes.
class PLY_ascii_source
{
public:
  PLY_ascii_source(std::string_view body, std::size_t first_line)
    : reader_(body), line_offset_(first_line), size_(body.size()) {}
  bool next(double& v, int, bool, bool)
  {
    while(i_ >= tok_.size())
    {
      if(!reader_.next_tokens(tok_, '\0'))
        return false;
      i_ = 0;
    }
    return parse_double(tok_[i_++], v) != Number_status::MALFORMED;
  }
  std::size_t line() const { return reader_.line_number() + line_offset_; }
  // Each ASCII value takes at least two bytes, which bounds any honest list length.
  std::size_t remaining_bytes() const { return size_; }

private:
  Line_reader reader_;
  std::vector<std::string_view> tok_;
  std::size_t i_ = 0, line_offset_, size_;
};

class PLY_binary_source
{
public:
  PLY_binary_source(std::string_view body, bool big_endian) : data_(body), big_(big_endian) {}
  bool next(double& v, int size, bool is_float, bool is_signed)
  {
    if(pos_ + size > data_.size())
      return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, size);
    pos_ += size;
    if(big_)
      for(int i = 0; i < size / 2; ++i)
        std::swap(b[i], b[size - 1 - i]);
    std::uint64_t u = 0;
    for(int i = size - 1; i >= 0; --i)
      u = (u << 8) | b[i];
    if(is_float)
    {
      if(size == 4) { std::uint32_t u32 = static_cast<std::uint32_t>(u); float f; std::memcpy(&f, &u32, 4); v = f; }
      else { double d; std::memcpy(&d, &u, 8); v = d; }
    }
    else if(is_signed)
    {
      const int shift = 64 - 8 * size; // sign-extend
      v = static_cast<double>(static_cast<std::int64_t>(u << shift) >> shift);
    }
    else
      v = static_cast<double>(u);
    return true;
  }
  std::size_t line() const { return 0; }
  std::size_t remaining_bytes() const { return data_.size() - pos_; }

private:
  std::string_view data_;
  std::size_t pos_ = 0;
  bool big_;
};

template <typename Source>
bool read_PLY_body(Source& src, const std::vector<PLY_element>& elements, Polygon_soup& soup, Input_problem& problem)
{
  auto fail = [&](const std::string& what) {
    std::string where = soup.file_name;
    if(src.line() != 0)
      where += ", line " + std::to_string(src.line());
    problem = make_input_problem(Input_problem::UNREADABLE, what, where, "The file is truncated or corrupt: export it again");
    return false;
  };
  const bool has_lines = std::is_same<Source, PLY_ascii_source>::value;
  std::vector<double> list;
  std::size_t vertex_count = 0;

  for(const PLY_element& el : elements)
  {
    const bool is_vertex = el.name == "vertex", is_face = el.name == "face", is_strip = el.name == "tristrips";
    int ix = -1, iy = -1, iz = -1, ilist = -1;
    for(std::size_t k = 0; k < el.properties.size(); ++k)
    {
      const PLY_property& p = el.properties[k];
      if(is_vertex && !p.is_list)
      {
        if(p.name == "x") ix = int(k);
        if(p.name == "y") iy = int(k);
        if(p.name == "z") iz = int(k);
      }
      if((is_face || is_strip) && p.is_list && (ilist < 0 || p.name == "vertex_indices" || p.name == "vertex_index"))
        ilist = int(k);
    }
    if(is_vertex && (ix < 0 || iy < 0 || iz < 0))
    {
      problem = make_input_problem(Input_problem::UNREADABLE, "the PLY vertex element has no x, y and z properties",
                                   soup.file_name, "Export the mesh again with vertex positions");
      return false;
    }
    if(is_vertex)
      vertex_count = el.count;

    for(std::size_t r = 0; r < el.count; ++r)
    {
      std::array<double, 3> p{{0, 0, 0}};
      const std::size_t record_line = src.line() + (has_lines ? 1 : 0);
      for(std::size_t k = 0; k < el.properties.size(); ++k)
      {
        const PLY_property& prop = el.properties[k];
        if(!prop.is_list)
        {
          double v;
          if(!src.next(v, prop.size, prop.is_float, prop.is_signed))
            return fail("the file ends or has a malformed value in " + el.name + " " + std::to_string(r) + " of " + std::to_string(el.count));
          if(int(k) == ix) p[0] = v;
          if(int(k) == iy) p[1] = v;
          if(int(k) == iz) p[2] = v;
          continue;
        }
        double c;
        if(!src.next(c, prop.count_size, false, prop.count_signed) || c < 0 || c != std::floor(c) ||
           c * prop.size > double(src.remaining_bytes()))
          return fail("bad list length in " + el.name + " " + std::to_string(r) + " of " + std::to_string(el.count));
        list.resize(static_cast<std::size_t>(c));
        for(double& v : list)
          if(!src.next(v, prop.size, prop.is_float, prop.is_signed))
            return fail("the file ends inside " + el.name + " " + std::to_string(r) + " of " + std::to_string(el.count));
        if(int(k) != ilist)
          continue;
        for(double v : list)
          if(v != std::floor(v) || v < -1 || (v < 0 && !is_strip))
            return fail("invalid vertex index " + std::to_string(v) + " in " + el.name + " " + std::to_string(r));
        if(is_face)
        {
          soup.polygons.emplace_back(list.begin(), list.end());
          if(has_lines) soup.polygon_lines.push_back(record_line);
        }
        else
        {
          // Triangle strips: -1 ends a strip; winding alternates; repeated indices only join strips.
          std::size_t start = 0;
          for(std::size_t i = 0; i <= list.size(); ++i)
          {
            if(i < list.size() && list[i] >= 0)
              continue;
            for(std::size_t t = start; t + 2 < i; ++t)
            {
              std::size_t a = std::size_t(list[t]), b = std::size_t(list[t + 1]), d = std::size_t(list[t + 2]);
              if(a == b || b == d || a == d)
                continue;
              if((t - start) % 2 == 1)
                std::swap(a, b);
              soup.polygons.push_back({a, b, d});
              if(has_lines) soup.polygon_lines.push_back(record_line);
            }
            start = i + 1;
          }
        }
      }
      if(is_vertex)
      {
        soup.points.push_back(p);
        if(has_lines) soup.point_lines.push_back(record_line);
      }
    }
  }
  for(std::size_t f = 0; f < soup.polygons.size(); ++f)
    for(std::size_t v : soup.polygons[f])
      if(v >= vertex_count)
      {
        problem = make_input_problem(Input_problem::UNREADABLE,
                                     "face " + std::to_string(f) + " uses vertex index " + std::to_string(v) +
                                     ", outside the valid range 0.." + std::to_string(vertex_count) + "-1",
                                     soup.where_polygon(f), "Repair the face list or export the mesh again");
        return false;
      }
  return true;
}

inline bool read_PLY_soup(std::string_view data, Polygon_soup& soup, Input_problem& problem)
{
  auto fail = [&](std::size_t line, const std::string& what) {
    problem = make_input_problem(Input_problem::UNREADABLE, what, soup.file_name + ", line " + std::to_string(line),
                                 "Check that the file is a valid PLY file or export it again");
    return false;
  };
  const std::size_t header_end = data.find("end_header");
  if(data.substr(0, 3) != "ply" || header_end == std::string_view::npos)
    return fail(1, "the file does not start with a PLY header ending in end_header");
  std::size_t body = data.find('\n', header_end);
  body = (body == std::string_view::npos) ? data.size() : body + 1;

  Line_reader reader(data.substr(0, body));
  std::vector<std::string_view> tok;
  std::vector<PLY_element> elements;
  std::string format;
  while(reader.next_tokens(tok, '\0'))
  {
    if(tok[0] == "format" && tok.size() >= 2)
      format = std::string(tok[1]);
    else if(tok[0] == "element")
    {
      long long n = 0;
      if(tok.size() < 3 || !parse_integer(tok[2], n) || n < 0 || static_cast<unsigned long long>(n) > data.size())
        return fail(reader.line_number(), "malformed element line");
      elements.push_back({std::string(tok[1]), static_cast<std::size_t>(n), {}});
    }
    else if(tok[0] == "property")
    {
      if(elements.empty())
        return fail(reader.line_number(), "property before any element");
      PLY_property p;
      bool ok;
      if(tok.size() >= 5 && tok[1] == "list")
      {
        bool cf;
        ok = PLY_type(tok[2], p.count_size, cf, p.count_signed) && !cf && PLY_type(tok[3], p.size, p.is_float, p.is_signed);
        p.is_list = true;
        p.name = std::string(tok[4]);
      }
      else
      {
        ok = tok.size() >= 3 && PLY_type(tok[1], p.size, p.is_float, p.is_signed);
        if(ok) p.name = std::string(tok[2]);
      }
      if(!ok)
        return fail(reader.line_number(), "unknown property type in " + quote(tok.size() > 1 ? tok[1] : tok[0]));
      elements.back().properties.push_back(p);
    }
  }

  const bool has_strips = std::any_of(elements.begin(), elements.end(), [](const PLY_element& e) { return e.name == "tristrips"; });
  const std::string layout = has_strips ? ", tristrips" : "";
  std::string_view payload = data.substr(body);
  if(format == "ascii")
  {
    soup.format = "PLY (ASCII" + layout + ")";
    PLY_ascii_source src(payload, reader.line_number());
    return read_PLY_body(src, elements, soup, problem);
  }
  if(format == "binary_little_endian" || format == "binary_big_endian")
  {
    const bool big = format == "binary_big_endian";
    soup.format = std::string("PLY (binary ") + (big ? "big" : "little") + "-endian" + layout + ")";
    PLY_binary_source src(payload, big);
    return read_PLY_body(src, elements, soup, problem);
  }
  return fail(1, "unknown PLY format " + quote(format));
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_READ_PLY_SOUP_H
