// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Zeros of a holomorphic 1-form omega with Im omega in an integral class: the discrete saddles of
// y = Im z (exact sign changes with symbolic tie-breaking), their multiplicities, the sum rule
// sum m = 2g - 2, Banchoff's identity, and the cross-check by the index of the face gradient field.

#ifndef CGAL_T_SPLINE_FITTING_ZERO_POINTS_H
#define CGAL_T_SPLINE_FITTING_ZERO_POINTS_H

#include <CGAL/T_spline_fitting/internal/Indexed_triangle_mesh.h>
#include <CGAL/T_spline_fitting/internal/discrete_saddles.h>
#include <CGAL/T_spline_fitting/internal/face_field_index.h>

#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
/// The zeros of a form, by vertex index, and the identities that certify them.
struct Zero_points
{
  std::vector<std::size_t> vertices;      ///< saddles of y (zeros of omega)
  std::vector<int> multiplicities;        ///< order m of each zero (s_v = 2(m+1) sign changes)
  std::vector<std::size_t> extrema;       ///< vertices with no sign change (spurious: caps)
  long multiplicity_sum = 0;              ///< sum of m
  long expected_multiplicity_sum = 0;     ///< 2g - 2
  long banchoff_sum = 0;                  ///< sum over vertices of 1 - s_v/2
  long euler_characteristic = 0;          ///< V - E + F
  std::vector<std::size_t> index_disagreements; ///< vertices where the face-field index is not 1 - s_v/2
  std::size_t index_undefined_vertices = 0;     ///< next to faces where the gradient vanishes

  bool satisfies_banchoff() const { return banchoff_sum == euler_characteristic; }
  bool satisfies_sum_rule() const { return extrema.empty() && multiplicity_sum == expected_multiplicity_sum; }
  bool is_consistent() const { return satisfies_banchoff() && satisfies_sum_rule() && index_disagreements.empty(); }

  /// One line on whatever does not hold ("" when everything holds).
  std::string disagreements() const
  {
    std::ostringstream out;
    if(!satisfies_banchoff())
      out << "Banchoff sum " << banchoff_sum << " != chi " << euler_characteristic << "; ";
    if(!extrema.empty())
      out << extrema.size() << " extrema of Im z (spurious, from negative cotangent weights or collapse); ";
    if(multiplicity_sum != expected_multiplicity_sum)
      out << "zero multiplicities sum to " << multiplicity_sum << " instead of 2g-2 = " << expected_multiplicity_sum << "; ";
    if(!index_disagreements.empty())
      out << index_disagreements.size() << " vertices where the face-field index disagrees; ";
    return out.str();
  }
};

namespace internal {

/// y = phi_v + (integer lift): `jump[e]` is the integer part of y(target) - y(source) on edge e.
/// `genus` gives the expected sum 2g - 2 (closed surfaces).
inline Zero_points find_zero_points(const Indexed_triangle_mesh& m, const std::vector<double>& phi,
                                    const std::vector<long>& jump, std::size_t genus)
{
  Zero_points z;
  z.euler_characteristic = long(m.nv) - long(m.ne) + long(m.nf);
  z.expected_multiplicity_sum = 2 * long(genus) - 2;
  const std::vector<int> s = count_sign_changes(m, phi, jump);
  for(std::size_t v = 0; v < m.nv; ++v)
  {
    z.banchoff_sum += 1 - s[v] / 2;
    if(s[v] == 0)
      z.extrema.push_back(v);
    else if(s[v] > 2)
    {
      z.vertices.push_back(v);
      z.multiplicities.push_back(s[v] / 2 - 1);
      z.multiplicity_sum += s[v] / 2 - 1;
    }
  }
  std::vector<double> difference(m.ne);
  for(std::size_t e = 0; e < m.ne; ++e)
    difference[e] = double(jump[e]) + (phi[m.edge_vertex[e][1]] - phi[m.edge_vertex[e][0]]);
  const Face_field_index ffi = compute_face_field_index(m, difference);
  for(std::size_t v = 0; v < m.nv; ++v)
  {
    if(!ffi.defined[v])
    {
      ++z.index_undefined_vertices;
      continue;
    }
    if(ffi.index[v] != 1 - s[v] / 2)
      z.index_disagreements.push_back(v);
  }
  return z;
}

} // namespace internal
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_ZERO_POINTS_H
