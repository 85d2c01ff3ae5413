// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Which cells the adaptive loop refines. Every Bezier element has a position error (the largest
// distance of either direction attributed to it) and a normal error (the mean over its normal
// samples); its score is the larger of the two relative to their targets. The elements with a
// score above 1 are the candidates; the worst `fraction` of them (at least one) are refined, each
// through the T-mesh cell it lies in. Errors come from the honest measurement or, between honest
// measurements, from a cheap estimate on the fitting samples (estimate_element_errors.h).
//
// Refinement stops at the resolution of the data. The mean normal error |n_mesh - n_S| of an
// element is a mean of absolute values: the facets of the mesh scatter around any smooth surface,
// and that part does not go down with refinement. What refinement removes is the systematic
// part, the length of the mean of n_mesh - n_S, which the scatter hardly moves (it averages out).
// So an element is refined for its normal error only when that bias is at least `bias_share` of
// its mean error and the element is at least `normal_resolution` vertex spacings across; and for
// its position error while it is at least `position_resolution` spacings across. Without this the
// loop refines facet noise forever. The normal floor is 6 spacings, not 1.5: below that a few dozen
// faces make any mean look systematic, and refining there for the normals cost a quarter of the
// control points at 0.2% while the worst cells got worse as often as better (design notes,
// "Refining for the normals stops at 6 vertex spacings").

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_REFINEMENT_MARKING_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_REFINEMENT_MARKING_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/T_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

struct Element_error
{
  double distance = 0;    ///< model units
  double normal = 0;      ///< mean |n_mesh - n_S|
  double normal_bias = 0; ///< |mean (n_mesh - n_S)|
};

struct Marking_options
{
  double distance_target = 0;      ///< model units
  double normal_target = 0;        ///< |n - n'|
  double fraction = 1;             ///< of the candidates, worst first
  double position_resolution = 0.5; ///< smallest element refined for position, in vertex spacings
  double normal_resolution = 6;     ///< smallest element refined for normals, in vertex spacings
  double bias_share = 0.5;          ///< normal bias / normal error needed to refine for normals
};

/// The per-element errors of an honest measurement (patch i of the complex is element i), with
/// the normal bias of the estimate (the measurement does not give it).
inline std::vector<Element_error> element_errors(const Fitting_error& e, const std::vector<Element_error>& estimate)
{
  std::vector<Element_error> result(e.patches.size());
  for(std::size_t i = 0; i < e.patches.size(); ++i)
  {
    result[i] = Element_error{e.patches[i].max_distance, e.patches[i].mean_normal_error, 0};
    if(i < estimate.size() && estimate[i].normal > 0)
      result[i].normal_bias = e.patches[i].mean_normal_error * estimate[i].normal_bias / estimate[i].normal;
  }
  return result;
}

/// The elements to refine, worst first; `resolution[e]` is the size of element e on the surface
/// in vertex spacings.
inline std::vector<std::size_t> elements_to_refine(const T_mesh& mesh, const std::vector<Element_error>& errors,
                                                   const std::vector<double>& resolution, const Marking_options& options)
{
  std::vector<std::pair<double, std::size_t>> candidates;
  for(std::size_t e = 0; e < errors.size() && e < mesh.number_of_elements(); ++e)
  {
    const double position = resolution[e] >= options.position_resolution ? errors[e].distance / options.distance_target : 0;
    const bool systematic = errors[e].normal_bias >= options.bias_share * errors[e].normal;
    const double normal =
        resolution[e] >= options.normal_resolution && systematic ? errors[e].normal / options.normal_target : 0;
    const double score = std::max(position, normal);
    if(score > 1)
      candidates.emplace_back(score, e);
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  const std::size_t keep =
      std::min(candidates.size(), std::max<std::size_t>(1, std::size_t(std::ceil(options.fraction * double(candidates.size())))));
  std::vector<std::size_t> elements;
  for(std::size_t k = 0; k < keep; ++k)
    elements.push_back(candidates[k].second);
  return elements;
}

/// The cells of the given elements.
inline std::vector<std::size_t> cells_of(const T_mesh& mesh, const std::vector<std::size_t>& elements)
{
  std::vector<std::size_t> cells;
  for(std::size_t e : elements)
    cells.push_back(mesh.elements()[e].cell);
  std::sort(cells.begin(), cells.end());
  cells.erase(std::unique(cells.begin(), cells.end()), cells.end());
  return cells;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_REFINEMENT_MARKING_H
