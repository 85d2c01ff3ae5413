// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own named parameters, one line each: (tag type, tag value, function name).
// Like CGAL's `parameters_interface.h` this file has no include guard: it is included several
// times with different definitions of CGAL_TSF_add_named_parameter.

// Tolerances of the contract (relative to the bounding-box diagonal / unit normals).
CGAL_TSF_add_named_parameter(position_tolerance_t, position_tolerance, position_tolerance)
CGAL_TSF_add_named_parameter(normal_tolerance_t, normal_tolerance, normal_tolerance)

// Writers: replace an existing output file (default false: refuse).
CGAL_TSF_add_named_parameter(overwrite_t, overwrite, overwrite)
// Conformal structure: how many of the lowest-energy integral classes are evaluated.
CGAL_TSF_add_named_parameter(number_of_candidate_forms_t, number_of_candidate_forms, number_of_candidate_forms)
// Error measurement: k of the k x k grid per Bezier patch (surface-to-mesh samples, foot point seeds).
CGAL_TSF_add_named_parameter(samples_per_patch_t, samples_per_patch, samples_per_patch)
// Disk rectangle map: the four corner vertices (std::array of vertex descriptors, ccw on the boundary).
CGAL_TSF_add_named_parameter(rectangle_corners_t, rectangle_corners, rectangle_corners)
// Holomorphic basis: work on the intrinsic Delaunay triangulation of the input (bool).
CGAL_TSF_add_named_parameter(intrinsic_delaunay_t, intrinsic_delaunay, intrinsic_delaunay)
