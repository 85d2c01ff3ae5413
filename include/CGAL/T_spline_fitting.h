// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One include for users of the package.

#ifndef CGAL_T_SPLINE_FITTING_H
#define CGAL_T_SPLINE_FITTING_H

#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>

#endif // CGAL_T_SPLINE_FITTING_H
