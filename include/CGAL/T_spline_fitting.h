// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One include for users of the package.

#ifndef CGAL_T_SPLINE_FITTING_H
#define CGAL_T_SPLINE_FITTING_H

#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/convert_mesh.h>
#include <CGAL/T_spline_fitting/mesh_faceting.h>
#include <CGAL/T_spline_fitting/IO/tspline_format.h>
#include <CGAL/T_spline_fitting/IO/write_IGES.h>
#include <CGAL/T_spline_fitting/IO/write_OBJ.h>
#include <CGAL/T_spline_fitting/IO/write_STEP.h>
#include <CGAL/T_spline_fitting/IO/write_error_PLY.h>
#include <CGAL/T_spline_fitting/IO/write_layout_SVG.h>

#endif // CGAL_T_SPLINE_FITTING_H
