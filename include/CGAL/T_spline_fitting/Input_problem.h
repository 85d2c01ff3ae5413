// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A problem with the user's input, told the way a user can act on it: what is wrong, where it is
// (file, line, vertex or face index) and what to do about it.

#ifndef CGAL_T_SPLINE_FITTING_INPUT_PROBLEM_H
#define CGAL_T_SPLINE_FITTING_INPUT_PROBLEM_H

#include <string>

namespace CGAL {
namespace T_spline_fitting {

struct Input_problem
{
  /// `unreadable`: the file cannot be read or parsed; `refused`: it parses but cannot be repaired safely.
  enum Kind { NONE, UNREADABLE, REFUSED };

  Kind kind = NONE;
  std::string what;   ///< e.g. "non-manifold edge shared by 3 faces"
  std::string where;  ///< e.g. "mesh.off, line 12 (face 7)"
  std::string advice; ///< e.g. "remove the extra faces or split the edge in a mesh editor"

  bool has_problem() const { return kind != NONE; }

  /// One readable paragraph: "what (where). advice".
  std::string message() const
  {
    std::string m = what;
    if(!where.empty())
      m += " (" + where + ")";
    if(!advice.empty())
      m += ". " + advice;
    return m;
  }
};

inline Input_problem make_input_problem(Input_problem::Kind kind, std::string what, std::string where,
                                        std::string advice)
{
  Input_problem p;
  p.kind = kind;
  p.what = std::move(what);
  p.where = std::move(where);
  p.advice = std::move(advice);
  return p;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INPUT_PROBLEM_H
