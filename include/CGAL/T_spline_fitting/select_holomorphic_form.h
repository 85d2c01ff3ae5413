// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 3b on closed surfaces of genus g >= 1: the holomorphic 1-form the layout is built on.
// Im omega is taken in an integral cohomology class k, so that the horizontal trajectories are level
// sets of a circle-valued harmonic function and close into cylinders. Among the lowest-energy
// primitive classes (energy <= 2 E_min) the one with the largest smallest-cylinder modulus is
// chosen, provided it has no caps and no folded chart triangle away from the zeros
// (notes/conformal_findings.md items 2, 3 and 7).

#ifndef CGAL_T_SPLINE_FITTING_SELECT_HOLOMORPHIC_FORM_H
#define CGAL_T_SPLINE_FITTING_SELECT_HOLOMORPHIC_FORM_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/Flat_chart.h>
#include <CGAL/T_spline_fitting/holomorphic_one_forms.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/zero_points.h>
#include <CGAL/T_spline_fitting/internal/cut_disk.h>
#include <CGAL/T_spline_fitting/internal/integral_class_enumeration.h>
#include <CGAL/T_spline_fitting/internal/lattice_reduction.h>
#include <CGAL/T_spline_fitting/internal/level_set_cylinders.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// Inputs on which the conformal factor spans more than this (natural log of the area ratio, 1st
/// to 99th percentile) are refused: their knot intervals would span more than e^20.
constexpr double maximum_log_area_ratio_spread = 20.0;

/// \ingroup PkgTSplineFittingClasses
/// A holomorphic form omega = -*eta + i eta with eta the harmonic representative of the integral
/// class k, and everything measured on it.
struct Holomorphic_form
{
  std::vector<long> cohomology_class;   ///< k: the periods of Im omega along the tree-cotree loops
  double energy = 0;                    ///< k^T G k, the flat area
  std::vector<std::complex<double> > omega; ///< per edge index, on halfedge(e)
  std::vector<double> y_potential;      ///< Im z = y_potential[v] + an exact integer lift
  std::vector<long> y_jump;             ///< integer part of Im omega on every edge
  Flat_chart chart;
  Zero_points zeros;
  internal::Level_set_cylinders cylinders;
  std::size_t flipped_outside_zero_stars = 0;
  double log_area_ratio_spread = 0;     ///< ln(flat area / surface area), 99th minus 1st percentile
  bool collapsed = false;               ///< the conformal factor is beyond double precision
  std::string rejection;                ///< why it is not admissible ("" if it is)

  bool is_admissible() const { return rejection.empty(); }
  double smallest_modulus() const { return cylinders.ok ? cylinders.smallest_modulus() : 0.0; }
};

/// \ingroup PkgTSplineFittingClasses
/// One evaluated candidate class (without its charts).
struct Form_candidate
{
  std::vector<long> cohomology_class;
  double energy = 0;
  std::size_t zeros = 0, extrema = 0, cylinders = 0, caps = 0;
  std::size_t flipped_faces = 0, flipped_outside_zero_stars = 0;
  double smallest_modulus = 0;
  double log_area_ratio_spread = 0;
  std::string rejection;
};

/// \ingroup PkgTSplineFittingClasses
/// Genus 1: the reduced lattice of periods of the chosen form (shortest period w1 horizontal).
struct Genus_one_lattice
{
  std::complex<double> w1, w2, tau; ///< tau = w2 / w1 in the modular fundamental domain
  double circumference = 0;         ///< |w1|
  double height = 0;                ///< Im(conj(w1) w2) / |w1|
  double twist = 0;                 ///< Re(w2 conj(w1)) / |w1|, |twist| <= |w1| / 2
};

/// \ingroup PkgTSplineFittingClasses
struct Holomorphic_form_selection
{
  Conformal_status status;
  std::vector<Form_candidate> candidates; ///< lowest energy first
  std::size_t chosen = 0;                 ///< index into candidates
  Holomorphic_form form;                  ///< the chosen form, with its chart
  Genus_one_lattice lattice;              ///< genus 1 only
  std::string warnings;                   ///< what the chosen form does not certify (e.g. face-field index disagreements)
  double enumeration_seconds = 0, evaluation_seconds = 0, zeros_seconds = 0;
};

namespace internal {

template <typename TriangleMesh>
Cut_disk make_cut_disk(const Holomorphic_basis<TriangleMesh>& b)
{
  return develop_on_cut_disk(b.mesh, closed_surface_cut_graph(b.mesh, b.tree_cotree), b.cocycles, b.tree_cotree.root_face);
}

inline double percentile(std::vector<double> v, double q)
{
  if(v.empty())
    return 0.0;
  const std::size_t i = std::min(v.size() - 1, std::size_t(q * double(v.size() - 1) + 0.5));
  std::nth_element(v.begin(), v.begin() + i, v.end());
  return v[i];
}

} // namespace internal

/// \ingroup PkgTSplineFittingFunctions
/// Builds and measures the form omega = -*eta + i eta, eta = sum_j k_j h_j: its flat chart on the
/// cut disk, its zeros, its cylinder decomposition and the layout checks. `disk` is
/// `internal::make_cut_disk(b)`; `zeros_seconds` receives the time spent on the zeros.
template <typename TriangleMesh>
Holomorphic_form evaluate_holomorphic_form(const Holomorphic_basis<TriangleMesh>& b, const std::vector<long>& k,
                                           const internal::Cut_disk& disk, double* zeros_seconds = nullptr)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel EPICK;
  const internal::Indexed_triangle_mesh& m = b.mesh;
  const std::size_t n = 2 * b.genus;
  Holomorphic_form h;
  h.cohomology_class = k;
  Eigen::VectorXd kv(n);
  for(std::size_t l = 0; l < n; ++l) kv(l) = double(k[l]);
  h.energy = kv.dot(b.inner_product * kv);
  const Eigen::VectorXd ck = b.conjugate * kv;
  std::vector<std::complex<double> > a(n); // omega = sum_l a_l h_l
  for(std::size_t l = 0; l < n; ++l) a[l] = std::complex<double>(-ck(l), double(k[l]));

  h.omega.assign(m.ne, std::complex<double>(0, 0));
  h.y_jump.assign(m.ne, 0);
  for(std::size_t e = 0; e < m.ne; ++e)
    for(std::size_t l = 0; l < n; ++l)
    {
      h.omega[e] += a[l] * b.harmonic[l][e];
      h.y_jump[e] += k[l] * long(b.cocycles[l][e]);
    }
  h.y_potential.assign(m.nv, 0.0);
  std::vector<double> x_potential(m.nv, 0.0);
  for(std::size_t v = 0; v < m.nv; ++v)
    for(std::size_t l = 0; l < n; ++l)
    {
      h.y_potential[v] += double(k[l]) * b.potentials[l][v];
      x_potential[v] -= ck(l) * b.potentials[l][v];
    }

  // chart on the cut disk: z(f, c) = sum_l a_l (phi_l(v) + N_l(f, c))
  Flat_chart& chart = h.chart;
  chart.z.resize(m.nf);
  chart.y_lift.resize(m.nf);
  chart.flipped.assign(m.nf, false);
  std::vector<long> lift(3 * m.nf, 0);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    for(int c = 0; c < 3; ++c)
    {
      const std::size_t v = m.face_vertex[f][c];
      long yl = 0;
      double xo = 0;
      for(std::size_t l = 0; l < n; ++l)
      {
        const int o = disk.corner_offset(f, c, l);
        yl += k[l] * long(o);
        xo -= ck(l) * double(o);
      }
      lift[3 * f + c] = yl;
      chart.y_lift[f][c] = yl;
      chart.z[f][c] = std::complex<double>(x_potential[v] + xo, h.y_potential[v] + double(yl));
    }
    const EPICK::Point_2 p0(chart.z[f][0].real(), chart.z[f][0].imag()), p1(chart.z[f][1].real(), chart.z[f][1].imag()),
      p2(chart.z[f][2].real(), chart.z[f][2].imag());
    if(CGAL::orientation(p0, p1, p2) != CGAL::LEFT_TURN)
    {
      chart.flipped[f] = true;
      ++chart.flipped_faces;
    }
  }
  for(std::size_t e = 0; e < m.ne; ++e)
    if(disk.is_cut[e])
    {
      const std::vector<int> t = disk.translation(m, e);
      std::complex<double> tz(0, 0);
      for(std::size_t l = 0; l < n; ++l) tz += a[l] * double(t[l]);
      chart.cut_edges.push_back(e);
      chart.cut_translations.push_back(tz);
    }

  CGAL::Real_timer timer;
  timer.start();
  h.zeros = internal::find_zero_points(m, h.y_potential, h.y_jump, b.genus);
  if(zeros_seconds != nullptr)
    *zeros_seconds += timer.time();

  std::vector<bool> in_zero_star(m.nf, false);
  for(std::size_t z : h.zeros.vertices)
    for(std::size_t j = 0; j < m.ring_size(z); ++j)
      in_zero_star[m.ring_corner(z, j).first] = true;
  for(std::size_t f = 0; f < m.nf; ++f)
    if(chart.flipped[f] && !in_zero_star[f])
      ++h.flipped_outside_zero_stars;

  // conformal factor: ln(flat area / surface area) per face; |omega|/length per edge
  std::vector<double> log_ratio(m.nf);
  for(std::size_t f = 0; f < m.nf; ++f)
  {
    const std::array<double, 3> l = internal::face_lengths(m, f);
    log_ratio[f] = std::log(std::abs(chart.area(f)) / internal::triangle_area_from_lengths(l[0], l[1], l[2]));
  }
  h.log_area_ratio_spread = internal::percentile(log_ratio, 0.99) - internal::percentile(log_ratio, 0.01);
  double largest = 0, smallest = std::numeric_limits<double>::infinity();
  for(std::size_t e = 0; e < m.ne; ++e)
  {
    const double s = std::abs(h.omega[e]) / m.length[e];
    largest = std::max(largest, s);
    smallest = std::min(smallest, s);
  }
  h.collapsed = !(h.log_area_ratio_spread <= maximum_log_area_ratio_spread) || !(smallest >= 1e-12 * largest);

  internal::Corner_function yf;
  yf.phi = &h.y_potential;
  yf.lift = &lift;
  h.cylinders = internal::compute_level_set_cylinders(m, yf, chart.z, h.zeros.vertices, !h.zeros.extrema.empty());

  std::ostringstream why;
  if(h.collapsed)
    why << "conformal factor collapses (ln area ratio spread " << h.log_area_ratio_spread << "); ";
  if(!h.zeros.satisfies_banchoff())
    why << "Banchoff identity fails; ";
  if(!h.zeros.extrema.empty())
    why << h.zeros.extrema.size() << " extrema (caps); ";
  if(!h.cylinders.ok)
    why << "cylinder decomposition failed: " << h.cylinders.problem << "; ";
  else if(h.cylinders.caps > 0)
    why << h.cylinders.caps << " caps; ";
  if(h.flipped_outside_zero_stars > 0)
    why << h.flipped_outside_zero_stars << " folded chart triangles away from the zeros; ";
  h.rejection = why.str();
  if(h.rejection.size() >= 2)
    h.rejection.resize(h.rejection.size() - 2); // the last "; "
  return h;
}

/// \ingroup PkgTSplineFittingFunctions
/// Chooses the holomorphic form of the layout from a basis computed by `compute_holomorphic_basis()`:
/// Im omega in one of the lowest-energy primitive integral classes (at most
/// `number_of_candidate_forms`, energy at most twice the minimum; the box |k_j| <= 2 for g <= 4,
/// Fincke-Pohst on an LLL-reduced Gram matrix beyond), the admissible one with the largest
/// smallest-cylinder modulus. Genus 1 reports the reduced period lattice (shortest period
/// horizontal, twist). Refuses (status COLLAPSED) inputs whose conformal factor collapses.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{number_of_candidate_forms}
///     \cgalParamDescription{how many of the lowest-energy classes are evaluated}
///     \cgalParamDefault{24}
///   \cgalParamNEnd
///   \cgalParamNBegin{verbose}
///     \cgalParamDescription{print every candidate and the timings to `std::cerr`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Holomorphic_form_selection select_holomorphic_form(const Holomorphic_basis<TriangleMesh>& b,
                                                   const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  const bool verbose = choose_parameter(get_parameter(np, CGAL::internal_np::verbose), false);
  const std::size_t count = choose_parameter(get_parameter(np, internal_np::number_of_candidate_forms), std::size_t(24));

  Holomorphic_form_selection s;
  if(!b.status.is_ok())
  {
    s.status = b.status;
    return s;
  }
  CGAL::Real_timer timer;
  timer.start();
  const std::vector<internal::Integral_class> classes = internal::lowest_energy_classes(b.inner_product, count, 2.0);
  s.enumeration_seconds = timer.time();
  timer.reset();

  const internal::Cut_disk disk = internal::make_cut_disk(b);
  if(!disk.consistent)
  {
    s.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "the cut graph does not cut the surface into a disk");
    return s;
  }
  bool have_choice = false, chosen_admissible = false;
  std::size_t collapsed = 0;
  for(std::size_t i = 0; i < classes.size(); ++i)
  {
    Holomorphic_form h = evaluate_holomorphic_form(b, classes[i].k, disk, &s.zeros_seconds);
    Form_candidate c;
    c.cohomology_class = h.cohomology_class;
    c.energy = h.energy;
    c.zeros = h.zeros.vertices.size();
    c.extrema = h.zeros.extrema.size();
    c.cylinders = h.cylinders.cylinders.size();
    c.caps = h.cylinders.caps;
    c.flipped_faces = h.chart.flipped_faces;
    c.flipped_outside_zero_stars = h.flipped_outside_zero_stars;
    c.smallest_modulus = h.smallest_modulus();
    c.log_area_ratio_spread = h.log_area_ratio_spread;
    c.rejection = h.rejection;
    collapsed += h.collapsed;
    if(verbose)
    {
      std::cerr << "  class (";
      for(std::size_t l = 0; l < c.cohomology_class.size(); ++l) std::cerr << (l ? "," : "") << c.cohomology_class[l];
      std::cerr << ") E=" << c.energy << " zeros=" << c.zeros << " extrema=" << c.extrema << " cylinders=" << c.cylinders
                << " min modulus=" << c.smallest_modulus << " flips=" << c.flipped_faces << " (outside "
                << c.flipped_outside_zero_stars << ")" << (c.rejection.empty() ? "" : " rejected: ") << c.rejection << std::endl;
    }
    // the admissible candidate with the largest smallest modulus; before any is admissible, the lowest energy
    const bool better = !have_choice ||
                        (h.is_admissible() && (!chosen_admissible || c.smallest_modulus > s.candidates[s.chosen].smallest_modulus));
    s.candidates.push_back(c);
    if(better)
    {
      s.chosen = i;
      s.form = std::move(h);
      have_choice = true;
      chosen_admissible = s.form.is_admissible();
    }
  }
  s.evaluation_seconds = timer.time() - s.zeros_seconds;

  if(b.genus == 1 && have_choice)
  {
    // periods of omega along the loops are the coefficients a_l (h_l has periods delta_jl)
    const Eigen::VectorXd kv = Eigen::Map<const Eigen::Matrix<long, Eigen::Dynamic, 1> >(s.form.cohomology_class.data(), 2).cast<double>();
    const Eigen::VectorXd ck = b.conjugate * kv;
    const internal::Reduced_lattice r =
      internal::reduce_lattice(std::complex<double>(-ck(0), kv(0)), std::complex<double>(-ck(1), kv(1)));
    s.lattice.w1 = r.w1;
    s.lattice.w2 = r.w2;
    s.lattice.tau = r.tau();
    s.lattice.circumference = std::abs(r.w1);
    s.lattice.height = (std::conj(r.w1) * r.w2).imag() / std::abs(r.w1);
    s.lattice.twist = (r.w2 * std::conj(r.w1)).real() / std::abs(r.w1);
  }

  bool banchoff = true;
  for(const Form_candidate& c : s.candidates)
    banchoff = banchoff && c.rejection.find("Banchoff") == std::string::npos;
  if(have_choice)
    s.warnings = s.form.zeros.disagreements();
  if(!have_choice)
    s.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "no integral class to evaluate");
  else if(!banchoff)
    s.status = Conformal_status::failure(Conformal_status::INCONSISTENT,
      "Banchoff's identity sum(1 - s_v/2) = chi failed for a candidate form: the sign tests are inconsistent");
  else if(collapsed == s.candidates.size())
    s.status = Conformal_status::failure(Conformal_status::COLLAPSED,
      "the conformal factor of every candidate form spans more than double precision can carry "
      "(ln area ratio spread " + std::to_string(s.form.log_area_ratio_spread) + " > " +
      std::to_string(maximum_log_area_ratio_spread) + "): the surface has long protrusions a single "
      "holomorphic form cannot parameterize; split it or add cone singularities");
  else if(!chosen_admissible)
    s.status = Conformal_status::failure(Conformal_status::NO_ADMISSIBLE_FORM,
      "none of the " + std::to_string(s.candidates.size()) + " lowest-energy forms is admissible; the lowest-energy one: " +
      s.candidates[s.chosen].rejection);
  if(verbose)
    std::cerr << "selection: " << s.candidates.size() << " candidates, chosen " << s.chosen << " (min modulus "
              << s.form.smallest_modulus() << (s.warnings.empty() ? "" : "; warnings: " + s.warnings) << "); enumeration " << s.enumeration_seconds << " s, evaluation "
              << s.evaluation_seconds << " s, zeros " << s.zeros_seconds << " s" << std::endl;
  return s;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_SELECT_HOLOMORPHIC_FORM_H
