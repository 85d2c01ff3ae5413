// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes a Bezier_patch_complex as an IGES 5.3 file: the package's second CAD output, a B-rep
// (514/510/508/504/502) that OpenCASCADE reads as one sewn shell per connected component.

#ifndef CGAL_T_SPLINE_FITTING_IO_WRITE_IGES_H
#define CGAL_T_SPLINE_FITTING_IO_WRITE_IGES_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/CAD_text.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>
#include <CGAL/T_spline_fitting/IO/internal/validate_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/write_IGES_data.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {

/// Writes `complex` to `os` as IGES 5.3 in millimetres: per face a 510 face on a bicubic 128
/// surface with a 508 loop of edges of one 504 edge list (126 cubic curves, one 502 vertex list),
/// so faces share their edges; one 514 shell per connected component (form 1 closed, form 2
/// open); a single root entity: the 514, or a 402 group of the 514s for several components.
/// Returns false, with the reason in `message`, and writes nothing when the complex is not
/// consistent (see internal::validate_patch_complex). No named parameter applies to streams yet.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_IGES(std::ostream& os, const Bezier_patch_complex& complex, std::string& message,
                const NamedParameters& /* np */ = parameters::default_values())
{
  message.clear();
  if(!internal::validate_patch_complex(complex, message))
    return false;
  internal::write_IGES_file(os, complex, internal::patch_complex_shells(complex),
                            internal::patch_complex_scale(complex), "T-spline surface");
  if(os)
    return true;
  message = "the output stream failed";
  return false;
}

/// Writes `complex` to the file `path` as IGES 5.3 (see the stream version).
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
bool write_IGES(const std::string& path, const Bezier_patch_complex& complex, std::string& message,
                const NamedParameters& np = parameters::default_values())
{
  message.clear();
  if(!internal::validate_patch_complex(complex, message))
    return false;
  const bool overwrite = parameters::choose_parameter(parameters::get_parameter(np, internal_np::overwrite), false);
  const std::vector<internal::Patch_complex_shell> shells = internal::patch_complex_shells(complex);
  const internal::Patch_complex_scale scale = internal::patch_complex_scale(complex);
  return internal::write_file_atomically(
      path, overwrite,
      [&](std::ostream& os) { internal::write_IGES_file(os, complex, shells, scale, internal::base_name(path)); },
      message);
}

/// The stream version without the message.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_IGES(std::ostream& os, const Bezier_patch_complex& complex,
                const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_IGES(os, complex, message, np);
}

/// The file version without the message.
template <typename NamedParameters = parameters::Default_named_parameters>
bool write_IGES(const std::string& path, const Bezier_patch_complex& complex,
                const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_IGES(path, complex, message, np);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_WRITE_IGES_H
