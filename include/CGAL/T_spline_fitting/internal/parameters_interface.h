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
// Conformal net: LEVEL_SETS, MOTORCYCLE_GRAPH or AUTOMATIC (a CGAL::T_spline_fitting::Layout_method).
CGAL_TSF_add_named_parameter(layout_method_t, layout_method, layout_method)
// Conformal net, motorcycle graph: the angle alpha of the rotated form e^{i alpha} omega (double).
CGAL_TSF_add_named_parameter(layout_rotation_t, layout_rotation, layout_rotation)
// Conformal net, motorcycle graph: how many angles (k - 1/2) pi / (2 n), k = 1..n, are tried when no rotation is given.
CGAL_TSF_add_named_parameter(number_of_layout_rotations_t, number_of_layout_rotations, number_of_layout_rotations)
// Input repair (check_and_repair_polygon_soup, read_and_check_mesh): move spikes onto the plane of
// their neighbours (flatten_spikes.h); off unless asked.
CGAL_TSF_add_named_parameter(flatten_spikes_t, flatten_spikes, flatten_spikes)
// Fitting (fit_T_spline_on_layout): size cap, then expert overrides of the data weights, the
// reweighting and the refinement strategy.
CGAL_TSF_add_named_parameter(max_control_points_t, max_control_points, max_control_points)
CGAL_TSF_add_named_parameter(derivative_weight_t, derivative_weight, derivative_weight)
CGAL_TSF_add_named_parameter(smoothing_weight_t, smoothing_weight, smoothing_weight)
CGAL_TSF_add_named_parameter(reweighting_iterations_t, reweighting_iterations, reweighting_iterations)
CGAL_TSF_add_named_parameter(centroid_weight_t, centroid_weight, centroid_weight)
CGAL_TSF_add_named_parameter(ease_chart_at_zeros_t, ease_chart_at_zeros, ease_chart_at_zeros)
CGAL_TSF_add_named_parameter(distance_correction_weight_t, distance_correction_weight, distance_correction_weight)
CGAL_TSF_add_named_parameter(fold_stiffness_t, fold_stiffness, fold_stiffness)
CGAL_TSF_add_named_parameter(refinement_fraction_t, refinement_fraction, refinement_fraction)
CGAL_TSF_add_named_parameter(tolerance_margin_t, tolerance_margin, tolerance_margin)
CGAL_TSF_add_named_parameter(estimate_between_measurements_t, estimate_between_measurements, estimate_between_measurements)
CGAL_TSF_add_named_parameter(initial_size_factor_t, initial_size_factor, initial_size_factor)
CGAL_TSF_add_named_parameter(predict_initial_mesh_t, predict_initial_mesh, predict_initial_mesh)
CGAL_TSF_add_named_parameter(directional_refinement_t, directional_refinement, directional_refinement)
// Pipeline: meshes with more vertices than this are thinned for the parameterization (std::size_t).
CGAL_TSF_add_named_parameter(thinning_threshold_t, thinning_threshold, thinning_threshold)
// Pipeline: the vertex count the thinning aims at (std::size_t).
CGAL_TSF_add_named_parameter(thinning_target_t, thinning_target, thinning_target)
// Pipeline: whether a mesh whose own triangles give no layout is parameterized on a remeshed copy (bool).
CGAL_TSF_add_named_parameter(parameterization_remeshing_t, parameterization_remeshing, parameterization_remeshing)
