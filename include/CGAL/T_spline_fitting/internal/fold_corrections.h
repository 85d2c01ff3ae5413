// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A stiffer thin plate where the surface folds. A patch whose mean normal error is above 1 has
// turned by more than 60 degrees on average from the mesh's normals: it stands across the mesh or
// lies upside down, a pleat that can stay within the position tolerance. Such patches sit where
// no data holds the surface, and refining them adds nothing to hold it. fertility at 0.2% had
// 28 of them at the corner of a rectangle next to a zero of the form (an EP, where the sectors
// meet with C0 only), the cells smaller than the triangles and none with a mesh sample; the worst
// was upside down (mean normal error 1.996).
//
// After every honest measurement the centre of each such patch is recorded
// (Fitting_samples::folds). In every later fit, the element that holds a recorded point gets its
// thin-plate weight multiplied by `stiffness`, so that it bends as little as its neighbours let
// it instead of folding. The points stay across refinements: the child that holds one stays stiff.
//
// Only folds of the surface are treated so, not folds of the mesh: where the mesh's own faces
// turn from its normals by 0.5 or more on average (its facet deviation), the mesh is crumpled
// itself, and stiffening the patch keeps the surface from its vertices (rocker_arm at 0.15%: the
// distance went from 0.145% to 0.232% after one such patch was made stiff). And only isolated
// folds: when more than 1% of the patches are folded, the layout does not fit the mesh over whole
// regions, and stiffening them all keeps the surface from the mesh there (casting at 0.2%, 1380
// of 47577 patches folded: 1.49% instead of 1.28% at the same round, 0.97% at the end without).

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FOLD_CORRECTIONS_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FOLD_CORRECTIONS_H

#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/T_spline_surface.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// Mean normal errors above this mark a folded patch (|n - n'| = 1 at 60 degrees).
constexpr double folded_patch_normal_error = 1.0;
/// Above this share of folded patches, none is made stiff.
constexpr double largest_folded_share = 0.01;
/// A folded patch whose mesh faces turn by this much from the mesh's normals follows a crumple of the mesh.
constexpr double crumpled_mesh_facet_deviation = 0.5;

/// The thin-plate factor of every element of `surface`: `stiffness` where it holds a point of
/// `folds`, 1 elsewhere.
template <typename GeomTraits>
std::vector<double> element_stiffness(const T_spline_surface<GeomTraits>& surface, const std::vector<Chart_point>& folds,
                                      double stiffness)
{
  std::vector<double> factor(surface.number_of_bezier_elements(), 1.0);
  for(const Chart_point& f : folds)
    factor[surface.locate_element(f.patch, f.u, f.v)] = stiffness;
  return factor;
}

/// Appends to `folds` the centre of every folded patch of `e` (measured on `surface`, patch i being
/// Bezier element i) where the mesh is not crumpled and whose element is not stiff yet
/// (`stiffness[i]` is 1), unless more than `largest_folded_share` of the patches are folded;
/// returns how many.
template <typename GeomTraits>
std::size_t add_fold_corrections(const T_spline_surface<GeomTraits>& surface, const Fitting_error& e,
                                 const std::vector<double>& stiffness, std::vector<Chart_point>& folds)
{
  const T_mesh& mesh = surface.mesh();
  if(e.patches.size() != mesh.number_of_elements() || stiffness.size() != mesh.number_of_elements())
    return 0;
  auto folded = [&e](std::size_t i) { return e.patches[i].mean_normal_error > folded_patch_normal_error; };
  std::size_t count = 0;
  for(std::size_t i = 0; i < e.patches.size(); ++i)
    count += folded(i) ? 1 : 0;
  if(double(count) > largest_folded_share * double(e.patches.size()))
    return 0;
  std::size_t added = 0;
  for(std::size_t i = 0; i < e.patches.size(); ++i)
  {
    if(!folded(i) || !(e.patches[i].mean_facet_deviation < crumpled_mesh_facet_deviation) || stiffness[i] != 1.0)
      continue;
    const T_mesh::Element& el = mesh.elements()[i];
    Chart_point centre;
    centre.patch = el.rectangle;
    centre.u = 0.5 * double(el.box.x0 + el.box.x1) * surface.unit();
    centre.v = 0.5 * double(el.box.y0 + el.box.y1) * surface.unit();
    folds.push_back(centre);
    ++added;
  }
  return added;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FOLD_CORRECTIONS_H
