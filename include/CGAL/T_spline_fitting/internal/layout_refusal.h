// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The message of a mesh refused for having no conformal layout: what failed and what to do.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_LAYOUT_REFUSAL_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_LAYOUT_REFUSAL_H

#include <string>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

constexpr const char* layout_refusal_start = "no conformal layout of this mesh could be built: ";
constexpr const char* layout_refusal_advice =
    "; its geometry defeats the parameterization (for example sheets pressed flat onto each other, sliver faces or "
    "long thin protrusions): inspect it (tspline_fit --info), remesh or repair it; if it looks sound, please report it";

/// The refusal of such a mesh: what failed and what to do.
inline std::string layout_refusal(const std::string& why)
{
  return layout_refusal_start + why + layout_refusal_advice;
}

/// The start of a note on a mesh converted or laid out on a copy: why its own triangles did not do.
inline std::string own_layout_failure(const std::string& why)
{
  return "no layout of the input's own triangles could be built (" + why + ")";
}

/// The `why` of a message made by layout_refusal(), or "" for any other message.
inline std::string layout_refusal_reason(const std::string& message)
{
  const std::string start = layout_refusal_start, advice = layout_refusal_advice;
  if(message.size() < start.size() + advice.size() || message.compare(0, start.size(), start) != 0 ||
     message.compare(message.size() - advice.size(), advice.size(), advice) != 0)
    return std::string();
  return message.substr(start.size(), message.size() - start.size() - advice.size());
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_LAYOUT_REFUSAL_H
