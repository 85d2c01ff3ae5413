// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The fixed 80-column layout of an IGES 5.3 file: Start, Global, Directory Entry, Parameter Data
// and Terminate sections. Entities are added with their parameters; the DE pointers, parameter
// line counts, back-pointers and sequence numbers are computed here. Numbers are zero-padded
// as OpenCASCADE writes them (notes: interop.md section 1a).

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_IGES_SECTIONS_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_IGES_SECTIONS_H

#include <cstddef>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

/// An IGES Hollerith string, e.g. 2HMM.
inline std::string IGES_string(const std::string& text) { return std::to_string(text.size()) + "H" + text; }

class IGES_sections
{
public:
  /// Adds an entity whose parameters (after the entity type) are `parameters`; `independent`
  /// marks the root (status 00000000), every other entity is physically dependent (00010000).
  /// Returns its DE pointer, the sequence number of its first Directory Entry line.
  int add_entity(int type, int form, std::vector<std::string> parameters, bool independent)
  {
    parameters.insert(parameters.begin(), std::to_string(type));
    entities_.push_back(Entity{type, form, pack(parameters, 64), independent});
    return int(2 * entities_.size() - 1);
  }

  /// Writes the file. `global` holds the 26 Global parameters, already formatted.
  void write(std::ostream& os, const std::string& start, const std::vector<std::string>& global) const
  {
    int s = 0, g = 0, d = 0, p = 0;
    record(os, start.substr(0, 72), 'S', ++s);
    for(const std::string& line : pack(global, 72))
      record(os, line, 'G', ++g);

    int first_line = 1;
    for(std::size_t k = 0; k < entities_.size(); ++k)
    {
      const Entity& e = entities_[k];
      const int count = int(e.parameter_lines.size());
      record(os, fields({e.type, first_line, 0, 0, 0, 0, 0, 0}) + (e.independent ? "00000000" : "00010000"), 'D', ++d);
      record(os, fields({e.type, 0, 0, count, e.form}) + std::string(24, ' ') + field(0), 'D', ++d);
      first_line += count;
    }
    for(std::size_t k = 0; k < entities_.size(); ++k)
      for(const std::string& line : entities_[k].parameter_lines)
      {
        char back_pointer[16];
        std::snprintf(back_pointer, sizeof(back_pointer), " %07d", int(2 * k + 1));
        record(os, line + std::string(64 - line.size(), ' ') + back_pointer, 'P', ++p);
      }
    char counts[64];
    std::snprintf(counts, sizeof(counts), "S%7dG%7dD%7dP%7d", s, g, d, p);
    record(os, counts, 'T', 1);
  }

private:
  struct Entity
  {
    int type, form;
    std::vector<std::string> parameter_lines; ///< Parameter Data, at most 64 columns each
    bool independent;
  };

  static std::string field(int value)
  {
    char text[16];
    std::snprintf(text, sizeof(text), "%8d", value);
    return text;
  }

  static std::string fields(const std::vector<int>& values)
  {
    std::string s;
    for(int v : values)
      s += field(v);
    return s;
  }

  /// One 80-column record: data padded to 72 columns, the section letter, the sequence number.
  static void record(std::ostream& os, const std::string& data, char section, int sequence)
  {
    char number[16];
    std::snprintf(number, sizeof(number), "%07d", sequence);
    os << data << std::string(72 - data.size(), ' ') << section << number << '\n';
  }

  /// Parameters separated by ',' and ended by ';', in lines of at most `width` characters;
  /// a parameter is never split over two lines.
  static std::vector<std::string> pack(const std::vector<std::string>& tokens, std::size_t width)
  {
    std::vector<std::string> lines(1);
    for(std::size_t i = 0; i < tokens.size(); ++i)
    {
      const std::string token = tokens[i] + (i + 1 == tokens.size() ? ";" : ",");
      if(!lines.back().empty() && lines.back().size() + token.size() > width)
        lines.emplace_back();
      lines.back() += token;
    }
    return lines;
  }

  std::vector<Entity> entities_;
};

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_IGES_SECTIONS_H
