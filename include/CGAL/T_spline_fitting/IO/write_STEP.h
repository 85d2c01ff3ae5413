// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a Bezier_patch_complex as a STEP AP214 file (ISO 10303-21): the package's main CAD
// output, read by OpenCASCADE and FreeCAD as one sewn shell per connected component.

#ifndef CGAL_T_SPLINE_FITTING_IO_WRITE_STEP_H
#define CGAL_T_SPLINE_FITTING_IO_WRITE_STEP_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/CAD_text.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>
#include <CGAL/T_spline_fitting/IO/internal/validate_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/write_STEP_data.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {

/// Writes `complex` to `os` as STEP AP214: one ADVANCED_FACE per face (bicubic
/// B_SPLINE_SURFACE_WITH_KNOTS), one EDGE_CURVE per edge, shared by the faces that use it, one
/// CLOSED_SHELL (every edge used twice) or OPEN_SHELL per connected component, all in one
/// SHELL_BASED_SURFACE_MODEL; lengths in millimetres.
/// Returns false, with the reason in `message`, and writes nothing when the complex is not
/// consistent (see internal::validate_patch_complex). No named parameter applies to streams yet.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_STEP(std::ostream& os, const Bezier_patch_complex& complex, std::string& message,
                const NamedParameters& /* np */ = parameters::default_values())
{
  message.clear();
  if(!internal::validate_patch_complex(complex, message))
    return false;
  internal::write_STEP_file(os, complex, internal::patch_complex_shells(complex),
                            internal::patch_complex_scale(complex).resolution, "T-spline surface");
  if(os)
    return true;
  message = "the output stream failed";
  return false;
}

/// Writes `complex` to the file `path` as STEP AP214 (see the stream version).
/// Returns false with the reason in `message`, leaving no file behind, when the complex is not
/// consistent, when `path` exists and overwrite is not set, or when the file cannot be written.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{overwrite}
///     \cgalParamDescription{whether an existing file at `path` is replaced}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_STEP(const std::string& path, const Bezier_patch_complex& complex, std::string& message,
                const NamedParameters& np = parameters::default_values())
{
  message.clear();
  if(!internal::validate_patch_complex(complex, message))
    return false;
  const bool overwrite = parameters::choose_parameter(parameters::get_parameter(np, internal_np::overwrite), false);
  const std::vector<internal::Patch_complex_shell> shells = internal::patch_complex_shells(complex);
  const double uncertainty = internal::patch_complex_scale(complex).resolution;
  return internal::write_file_atomically(
      path, overwrite,
      [&](std::ostream& os) { internal::write_STEP_file(os, complex, shells, uncertainty, internal::base_name(path)); },
      message);
}

/// The stream version without the message.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_STEP(std::ostream& os, const Bezier_patch_complex& complex,
                const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_STEP(os, complex, message, np);
}

/// The file version without the message.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_STEP(const std::string& path, const Bezier_patch_complex& complex,
                const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_STEP(path, complex, message, np);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_WRITE_STEP_H
