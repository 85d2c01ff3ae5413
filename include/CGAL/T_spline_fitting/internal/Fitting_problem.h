// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Everything a fit needs on one T-mesh, built once per T-mesh and reused by every reweighting:
// the samples sorted by element, the flat size and the cell statistics of every element,
// the normal equations' extraction and pattern, and the analysed solver.
//
// The regularisation of an element depends on the conformal scale and the sample spacing of the
// mesh in its cell; a cell without samples (smaller than the mesh's faces) inherits the values
// of the nearest ancestor that had some, which is why they are kept by cell id across
// refinements.

#ifndef CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_PROBLEM_H
#define CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_PROBLEM_H

#include <CGAL/T_spline_fitting/T_spline_surface.h>
#include <CGAL/T_spline_fitting/internal/Element_samples.h>
#include <CGAL/T_spline_fitting/internal/Fitting_samples.h>
#include <CGAL/T_spline_fitting/internal/fold_corrections.h>
#include <CGAL/T_spline_fitting/internal/Normal_equations.h>
#include <CGAL/T_spline_fitting/internal/Sparse_SPD_solver.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace internal {

/// What the regularisation needs to know about a T-mesh cell: the squared conformal scale (3D
/// length per flat length) and the mean vertex area of the mesh there (the squared sample
/// spacing), by cell id and kept across refinements (0: unknown, use the nearest ancestor).
class Cell_statistics
{
public:
  struct Value
  {
    double scale2 = 0, spacing2 = 0;
  };

  /// Records the cells of `mesh` that contain samples.
  void update(const T_mesh& mesh, const Element_bins& positions, const Element_bins& tangents,
              const Fitting_samples& samples)
  {
    if(global_.scale2 == 0)
    {
      for(const Tangent_sample& t : samples.tangents)
        global_.scale2 += t.scale2() / double(samples.tangents.size());
      global_.spacing2 = samples.mean_vertex_area();
      if(!(global_.scale2 > 0))
        global_.scale2 = 1;
    }
    struct Sum
    {
      double scale2 = 0, area = 0;
      std::size_t faces = 0, vertices = 0;
    };
    std::vector<Sum> sum;
    for(std::size_t e = 0; e < mesh.number_of_elements(); ++e)
    {
      const std::size_t c = mesh.elements()[e].cell;
      if(c >= sum.size())
        sum.resize(c + 1);
      for(const Located_sample* s = tangents.first(e); s != tangents.last(e); ++s)
      {
        sum[c].scale2 += samples.tangents[s->sample].scale2();
        ++sum[c].faces;
      }
      for(const Located_sample* s = positions.first(e); s != positions.last(e); ++s)
        if(samples.positions[s->sample].vertex)
        {
          sum[c].area += samples.positions[s->sample].weight;
          ++sum[c].vertices;
        }
    }
    if(value_.size() < sum.size())
      value_.resize(sum.size());
    for(std::size_t c = 0; c < sum.size(); ++c)
    {
      if(sum[c].faces > 0)
        value_[c].scale2 = sum[c].scale2 / double(sum[c].faces);
      if(sum[c].vertices > 0 && sum[c].area > 0)
        value_[c].spacing2 = sum[c].area / double(sum[c].vertices);
    }
  }

  Value at(const T_mesh& mesh, std::size_t c) const
  {
    Value v;
    for(;;)
    {
      if(c < value_.size())
      {
        if(v.scale2 == 0)
          v.scale2 = value_[c].scale2;
        if(v.spacing2 == 0)
          v.spacing2 = value_[c].spacing2;
      }
      const std::size_t parent = mesh.cell(c).parent;
      if((v.scale2 > 0 && v.spacing2 > 0) || parent == c)
        break;
      c = parent;
    }
    if(!(v.scale2 > 0))
      v.scale2 = global_.scale2;
    if(!(v.spacing2 > 0))
      v.spacing2 = global_.spacing2;
    return v;
  }

private:
  std::vector<Value> value_;
  Value global_;
};

struct Fitting_problem
{
  const Fitting_samples* samples = nullptr;
  Element_bins positions, tangents;
  std::vector<Cell_statistics::Value> element_statistics; ///< of the element's cell
  std::vector<std::array<double, 2>> element_size; ///< flat hx, hy per element
  double fold_stiffness = 1;             ///< the thin-plate factor of an element holding a fold point
  std::vector<double> stiffness;         ///< per element: fold_stiffness or 1 (fold_corrections.h)
  Normal_equations system;
  Sparse_SPD_solver solver;

  /// The size of element e on the surface (sqrt of its area) in local vertex spacings.
  double resolution(std::size_t e) const
  {
    const Cell_statistics::Value& v = element_statistics[e];
    return std::sqrt(element_size[e][0] * element_size[e][1] * v.scale2 / v.spacing2);
  }

  /// Builds everything for the T-mesh of `surface`; `scales` learns the new cells.
  template <typename GeomTraits>
  void set_mesh(const T_spline_surface<GeomTraits>& surface, const Fitting_samples& s, Cell_statistics& statistics)
  {
    samples = &s;
    positions = bin_by_element(surface, s.positions);
    tangents = bin_by_element(surface, s.tangents);
    const T_mesh& mesh = surface.mesh();
    statistics.update(mesh, positions, tangents, s);
    const std::size_t ne = mesh.number_of_elements();
    element_statistics.resize(ne);
    element_size.resize(ne);
    for(std::size_t e = 0; e < ne; ++e)
    {
      const T_mesh::Element& el = mesh.elements()[e];
      element_statistics[e] = statistics.at(mesh, el.cell);
      element_size[e] = {{double(el.box.x1 - el.box.x0) * surface.unit(), double(el.box.y1 - el.box.y0) * surface.unit()}};
    }
    stiffness = element_stiffness(surface, s.folds, fold_stiffness);
    system.set_mesh(surface);
    solver.analyze(system.matrix());
  }
};

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_INTERNAL_FITTING_PROBLEM_H
