// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// How a conformal-structure stage ended: success, or the reason it refused the input, in words a
// user can act on. The stages return it instead of asserting.

#ifndef CGAL_T_SPLINE_FITTING_CONFORMAL_STATUS_H
#define CGAL_T_SPLINE_FITTING_CONFORMAL_STATUS_H

#include <string>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
struct Conformal_status
{
  enum Code
  {
    OK,
    NOT_A_TRIANGLE_MESH,  ///< a face is not a triangle, a vertex is isolated or non-manifold, an edge has length 0
    DEGENERATE_FACE,      ///< a face has zero area (its cotangents are undefined)
    WRONG_TOPOLOGY,       ///< e.g. a disk given to a method for closed surfaces
    SOLVER_FAILED,        ///< the sparse factorization or a solve failed
    COLLAPSED,            ///< the conformal factor spans more than double precision can carry
    NO_ADMISSIBLE_FORM,   ///< no candidate form passed the layout checks
    INCONSISTENT          ///< an exact identity failed (a bug or a mesh the method cannot handle)
  };

  Code code = OK;
  std::string message;

  bool is_ok() const { return code == OK; }

  static Conformal_status failure(Code c, std::string what)
  {
    Conformal_status s;
    s.code = c;
    s.message = std::move(what);
    return s;
  }
};

inline const char* to_string(Conformal_status::Code c)
{
  switch(c)
  {
    case Conformal_status::OK: return "ok";
    case Conformal_status::NOT_A_TRIANGLE_MESH: return "not a manifold triangle mesh";
    case Conformal_status::DEGENERATE_FACE: return "degenerate face";
    case Conformal_status::WRONG_TOPOLOGY: return "wrong topology";
    case Conformal_status::SOLVER_FAILED: return "solver failed";
    case Conformal_status::COLLAPSED: return "conformal factor collapsed";
    case Conformal_status::NO_ADMISSIBLE_FORM: return "no admissible form";
    default: return "inconsistent";
  }
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_CONFORMAL_STATUS_H
