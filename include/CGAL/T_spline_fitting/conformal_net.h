// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Stage 4 of the pipeline: the conformal net. From the holomorphic form chosen by the
// conformal-structure stage (or the rectangle / cylinder map of a disk / annulus), the partition
// of the surface into flat rectangles, as a finalized Rectangle_complex in ticks, one chart point
// (patch, u, v) per vertex, a locator between mesh points and layout points, and the validation
// record of every layout (DESIGN.md section 5, notes/algorithms.md section 4).

#ifndef CGAL_T_SPLINE_FITTING_CONFORMAL_NET_H
#define CGAL_T_SPLINE_FITTING_CONFORMAL_NET_H

#include <CGAL/T_spline_fitting/Conformal_status.h>
#include <CGAL/T_spline_fitting/Layout_locator.h>
#include <CGAL/T_spline_fitting/Layout_validation.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/cylinder_map.h>
#include <CGAL/T_spline_fitting/disk_rectangle_map.h>
#include <CGAL/T_spline_fitting/mesh_checks.h>
#include <CGAL/T_spline_fitting/named_parameters.h>
#include <CGAL/T_spline_fitting/select_holomorphic_form.h>
#include <CGAL/T_spline_fitting/internal/assemble_layout.h>
#include <CGAL/T_spline_fitting/internal/boundary_layouts.h>
#include <CGAL/T_spline_fitting/internal/cylinder_widths.h>
#include <CGAL/T_spline_fitting/internal/develop_form.h>
#include <CGAL/T_spline_fitting/internal/folded_stars.h>
#include <CGAL/T_spline_fitting/internal/genus_one_layout.h>
#include <CGAL/T_spline_fitting/internal/level_set_layout.h>
#include <CGAL/T_spline_fitting/internal/motorcycle_graph.h>
#include <CGAL/T_spline_fitting/internal/trail_regions.h>
#include <CGAL/T_spline_fitting/internal/translation_surface.h>
#include <CGAL/T_spline_fitting/internal/zero_distance.h>

#include <CGAL/Real_timer.h>

#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

/// \ingroup PkgTSplineFittingClasses
/// How the rectangles of a closed surface of genus >= 2 are found.
enum class Layout_method
{
  AUTOMATIC,       ///< both; the valid one with the smaller cost proxy is the net, the other its alternative
  LEVEL_SETS,      ///< cylinders between the critical leaves, cut by vertical lines from the zeros
  MOTORCYCLE_GRAPH ///< horizontal and vertical prongs from every zero, each stopping at the first trail
};

/// \ingroup PkgTSplineFittingClasses
/// A conformal net: the layout, where every vertex lies in it, and how it was checked.
template <typename TriangleMesh>
struct Conformal_net
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;

  Conformal_status status;             ///< OK, or why there is no layout (then the rest is partial)
  std::string method;                  ///< "genus-1 lattice", "level sets", "motorcycle graph", "disk rectangle", "annulus cylinder"
  Rectangle_complex complex;           ///< finalized when validation.complex_finalized
  std::vector<Chart_point> chart;      ///< per vertex, in the order of vertices(tm)
  Layout_locator locator;              ///< Mesh_point::face indexes `faces`
  Layout_validation validation;
  Layout_figures figures;
  std::vector<std::size_t> zero_vertices;  ///< vertex indices (order of vertices(tm))
  std::vector<int> zero_multiplicities;
  double twist = 0;                    ///< genus 1: the shift of the top side against the bottom (flat length)
  double rotation = 0;                 ///< motorcycle graph: alpha of the form e^{i alpha} omega
  std::vector<face_descriptor> faces;  ///< face index -> descriptor
  std::size_t genus = 0;               ///< of the surface (set by every entry point that knows it)
  std::size_t boundary_loops = 0;
  double structure_seconds = 0;        ///< one-call `compute_conformal_net(tm, np)`: the conformal-structure stage
  /// Other layouts of the same form, for the fitting to keep the one that needs fewer control
  /// points: with `Layout_method::AUTOMATIC` on genus >= 2, the motorcycle graph when the level
  /// sets are the net and the level sets when the motorcycle graph is (each with its own status).
  std::vector<Conformal_net> alternatives;

  bool is_valid() const { return status.is_ok() && validation.valid; }
  /// Why the net is not valid: the status message and the failed checks.
  std::string failure_reason() const
  {
    return status.message + (validation.problems.empty() ? "" : " (" + validation.problems + ")");
  }
};

namespace internal {

template <typename TriangleMesh, typename Indexing>
void finish_net(Layout_draft& d, const std::vector<std::array<std::size_t, 3> >& face_vertex, std::size_t nv,
                const Indexing& indexing, Conformal_net<TriangleMesh>& net)
{
  assemble_layout(d, face_vertex, nv, net);
  net.faces = indexing.faces;
  net.zero_vertices = d.zero_vertices;
  net.zero_multiplicities = d.zero_multiplicities;
  if(!net.validation.valid)
    net.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "the " + net.method + " layout fails its checks: " +
                                                                               net.validation.problems);
}

/// The vertex positions (order of `ix.vertices`) and their bounding-box diagonal.
template <typename TriangleMesh, typename NamedParameters, typename Indexing>
std::vector<Point3> vertex_points(const TriangleMesh& tm, const NamedParameters& np, const Indexing& ix, double& diagonal)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  std::vector<Point3> points;
  Point3 lo{{std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()}};
  Point3 hi{{-lo[0], -lo[1], -lo[2]}};
  for(const auto& v : ix.vertices)
  {
    const auto& p = get(vpm, v);
    points.push_back({{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}});
    for(std::size_t i = 0; i < 3; ++i)
    {
      lo[i] = std::min(lo[i], points.back()[i]);
      hi[i] = std::max(hi[i], points.back()[i]);
    }
  }
  diagonal = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  return points;
}

/// The level-set layout of the selected (integral) form; cylinders narrower on the surface than
/// `tolerance` (a length) collapse.
template <typename TriangleMesh>
void level_set_net(const Holomorphic_basis<TriangleMesh>& b, const Holomorphic_form& h, const std::vector<Point3>& points,
                   double tolerance, Conformal_net<TriangleMesh>& net)
{
  const Indexed_triangle_mesh& m = b.mesh;
  net.method = "level sets";
  std::vector<long> lift(3 * m.nf);
  for(std::size_t f = 0; f < m.nf; ++f)
    for(int c = 0; c < 3; ++c)
      lift[3 * f + std::size_t(c)] = h.chart.y_lift[f][std::size_t(c)];
  Corner_function y;
  y.phi = &h.y_potential;
  y.lift = &lift;
  std::vector<bool> collapsed;
  if(h.cylinders.ok)
    for(double w : cylinder_widths(m, points, y, h.cylinders, 4 * tolerance))
      collapsed.push_back(w < tolerance);
  Layout_draft d;
  const std::string problem = build_level_set_draft(m, y, h.chart, h.cylinders, h.zeros, collapsed, d);
  if(!problem.empty())
  {
    net.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "level sets: " + problem);
    return;
  }
  d.smallest_zero_distance = smallest_zero_distance(m, h.chart.z, h.zeros.vertices);
  finish_net(d, m.face_vertex, m.nv, b.indexing, net);
}

/// The motorcycle graph of the form whose chart (already turned by `alpha`) is `chart`.
template <typename TriangleMesh>
void motorcycle_net(const Holomorphic_basis<TriangleMesh>& b, const Flat_chart& chart, double alpha,
                    Conformal_net<TriangleMesh>& net)
{
  const Indexed_triangle_mesh& m = b.mesh;
  net.method = "motorcycle graph";
  net.rotation = alpha;
  const Folded_stars stars = find_folded_stars(m, chart);
  std::string problem = stars.problem;
  Layout_draft d;
  if(problem.empty())
  {
    const Translation_surface surface = build_translation_surface(m, chart, stars);
    std::vector<int> windings;
    for(const Folded_star& st : stars.stars)
      windings.push_back(st.winding);
    const Motorcycle_graph g = run_motorcycle_graph(surface, windings, surface.faces());
    problem = g.problem;
    if(problem.empty())
      problem = build_motorcycle_draft(m, chart, stars, surface, g, d);
  }
  if(!problem.empty())
  {
    net.status = Conformal_status::failure(Conformal_status::INCONSISTENT, "motorcycle graph: " + problem);
    return;
  }
  d.smallest_zero_distance = smallest_zero_distance(m, chart.z, d.zero_vertices);
  finish_net(d, m.face_vertex, m.nv, b.indexing, net);
}

/// The motorcycle graph at the given angle, or the cheapest valid one (fewest control points by
/// the proxy sum of ceil(aspect / 4), then fewest rectangles) over `rotations` angles
/// (k - 1/2) pi / (2 rotations), k = 1 .. rotations, when `alpha` is not given.
template <typename TriangleMesh>
Conformal_net<TriangleMesh> best_motorcycle_net(const Holomorphic_basis<TriangleMesh>& b, const Flat_chart& chart,
                                                std::optional<double> alpha, std::size_t rotations)
{
  std::vector<double> angles;
  if(alpha)
    angles.push_back(*alpha);
  else
    for(std::size_t k = 1; k <= std::max<std::size_t>(rotations, 1); ++k)
      angles.push_back((double(k) - 0.5) * M_PI / (2.0 * double(std::max<std::size_t>(rotations, 1))));
  Conformal_net<TriangleMesh> best;
  bool have = false;
  for(double a : angles)
  {
    Conformal_net<TriangleMesh> net;
    motorcycle_net(b, a == 0 ? chart : rotate_chart(chart, a), a, net);
    const bool better = !have || (net.is_valid() && (!best.is_valid() || net.figures.cost < best.figures.cost ||
                                                       (net.figures.cost == best.figures.cost && net.figures.rectangles < best.figures.rectangles)));
    if(better)
    {
      best = std::move(net);
      have = true;
    }
  }
  return best;
}

template <typename TriangleMesh, typename NamedParameters>
Indexed_triangle_mesh input_indexed_mesh(const TriangleMesh& tm, const NamedParameters& np, Mesh_indexing<TriangleMesh>& ix,
                                         std::string& problem)
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef typename GetGeomTraits<TriangleMesh, NamedParameters>::type GT;
  typedef typename GetVertexPointMap<TriangleMesh, NamedParameters>::const_type VPM;
  GT gt = choose_parameter<GT>(get_parameter(np, CGAL::internal_np::geom_traits));
  VPM vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(vertex_point, tm));
  Indexed_triangle_mesh m;
  problem = build_indexed_triangle_mesh(tm, vpm, gt, m, ix);
  return m;
}

} // namespace internal

/// \ingroup PkgTSplineFittingFunctions
/// The conformal net of a closed surface of genus g >= 1 on the form chosen by
/// `select_holomorphic_form()` from the basis `b` of `compute_holomorphic_basis(tm)` (computed on
/// the input mesh, not on its intrinsic Delaunay triangulation). Genus 1: one rectangle with a
/// twist ("genus-1 lattice").
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{layout_method}
///     \cgalParamDescription{genus >= 2: `Layout_method::LEVEL_SETS`, `MOTORCYCLE_GRAPH` or `AUTOMATIC`
///       (both: the valid one with the smaller cost proxy `figures.cost` is returned, the other one is
///       `alternatives[0]`, so that the fitting can keep the layout that needs fewer control points)}
///     \cgalParamDefault{`Layout_method::AUTOMATIC`}
///   \cgalParamNEnd
///   \cgalParamNBegin{layout_rotation}
///     \cgalParamDescription{motorcycle graph: the angle alpha of the rotated form e^{i alpha} omega}
///     \cgalParamDefault{the cheapest of `number_of_layout_rotations` angles}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_layout_rotations}
///     \cgalParamDescription{motorcycle graph: how many angles (k - 1/2) pi / (2 n) are tried}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
///   \cgalParamNBegin{position_tolerance}
///     \cgalParamDescription{level sets: cylinders narrower on the surface than this fraction of the
///       bounding-box diagonal are collapsed onto one critical graph}
///     \cgalParamDefault{`parameters::default_position_tolerance` (0.002)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Conformal_net<TriangleMesh> compute_conformal_net(const TriangleMesh& tm, const Holomorphic_basis<TriangleMesh>& b,
                                                  const Holomorphic_form_selection& s,
                                                  const NamedParameters& np = parameters::default_values())
{
  CGAL::Real_timer timer;
  timer.start();
  Conformal_net<TriangleMesh> net;
  if(!b.status.is_ok() || !s.status.is_ok())
  {
    net.status = !b.status.is_ok() ? b.status : s.status;
    return net;
  }
  if(b.intrinsic)
  {
    net.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      "the basis lives on the intrinsic Delaunay triangulation; the conformal net traces on the input mesh: "
      "compute the basis without intrinsic_delaunay");
    return net;
  }
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  const Layout_method method = choose_parameter(get_parameter(np, internal_np::layout_method), Layout_method::AUTOMATIC);
  std::optional<double> alpha;
  if(!is_default_parameter<NamedParameters, internal_np::layout_rotation_t>::value)
    alpha = choose_parameter(get_parameter(np, internal_np::layout_rotation), 0.0);
  const std::size_t rotations = choose_parameter(get_parameter(np, internal_np::number_of_layout_rotations), std::size_t(8));
  const double tolerance =
    choose_parameter(get_parameter(np, internal_np::position_tolerance), parameters::default_position_tolerance);
  const internal::Indexed_triangle_mesh& m = b.mesh;
  internal::Layout_draft d;
  net.genus = b.genus;
  if(b.genus == 1)
  {
    net.method = "genus-1 lattice";
    internal::Genus_one_frame g;
    const std::string problem = internal::build_genus_one_draft(m, s.form.chart, d, g);
    if(!problem.empty())
    {
      net.status = Conformal_status::failure(Conformal_status::INCONSISTENT, problem);
      return net;
    }
    net.twist = g.twist;
    internal::finish_net(d, m.face_vertex, m.nv, b.indexing, net);
  }
  else
  {
    if(method != Layout_method::MOTORCYCLE_GRAPH)
    {
      double diagonal = 0;
      const std::vector<internal::Point3> points = internal::vertex_points(tm, np, b.indexing, diagonal);
      internal::level_set_net(b, s.form, points, tolerance * diagonal, net);
      net.figures.seconds = timer.time();
    }
    if(method != Layout_method::LEVEL_SETS)
    {
      timer.reset();
      Conformal_net<TriangleMesh> mc = internal::best_motorcycle_net(b, s.form.chart, alpha, rotations);
      mc.figures.seconds = timer.time();
      mc.genus = b.genus;
      if(method == Layout_method::MOTORCYCLE_GRAPH)
        net = std::move(mc);
      else
      {
        // AUTOMATIC: the valid layout with the smaller cost proxy (then fewer rectangles; level sets on ties)
        const bool prefer_mc = mc.is_valid() && (!net.is_valid() || mc.figures.cost < net.figures.cost ||
                                                 (mc.figures.cost == net.figures.cost && mc.figures.rectangles < net.figures.rectangles));
        if(prefer_mc)
          std::swap(net, mc);
        net.alternatives.push_back(std::move(mc));
      }
    }
    net.genus = b.genus;
    return net;
  }
  net.genus = b.genus;
  net.figures.seconds = timer.time();
  return net;
}

/// \ingroup PkgTSplineFittingFunctions
/// The flat chart of the holomorphic form omega = sum_j c_j omega_j of the basis `b` (omega_j =
/// h_j + i *h_j), for any complex coefficients: the input of `motorcycle_conformal_net()` for
/// forms that are not in an integral class.
template <typename TriangleMesh>
Flat_chart holomorphic_form_chart(const Holomorphic_basis<TriangleMesh>& b, const std::vector<std::complex<double> >& c)
{
  const std::size_t n = 2 * b.genus;
  std::vector<std::complex<double> > a(n, std::complex<double>(0, 0)); // omega = sum_l a_l h_l
  for(std::size_t l = 0; l < n; ++l)
    for(std::size_t j = 0; j < n && j < c.size(); ++j)
      a[l] += c[j] * std::complex<double>(l == j ? 1.0 : 0.0, b.conjugate(l, j));
  return internal::develop_form(b.mesh, internal::make_cut_disk(b), b.potentials, a);
}

/// \ingroup PkgTSplineFittingFunctions
/// The motorcycle graph layout of any holomorphic form of a closed surface of genus >= 2, given by
/// its flat chart on the mesh of the basis `b` (e.g. `holomorphic_form_chart(b, c)`, or
/// `selection.form.chart`): prongs from the apex of every folded star, each stopping at the first
/// trail it meets ("motorcycle graph").
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{layout_rotation}
///     \cgalParamDescription{the angle alpha: the layout of e^{i alpha} omega}
///     \cgalParamDefault{the cheapest of `number_of_layout_rotations` angles}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_layout_rotations}
///     \cgalParamDescription{n: the angles (k - 1/2) pi / (2 n), k = 1 .. n, are tried; the valid layout with
///       the smallest sum over rectangles of ceil(aspect / 4) is kept}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Conformal_net<TriangleMesh> motorcycle_conformal_net(const TriangleMesh& tm, const Holomorphic_basis<TriangleMesh>& b,
                                                     const Flat_chart& chart,
                                                     const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  CGAL_USE(tm);
  CGAL::Real_timer timer;
  timer.start();
  if(!b.status.is_ok() || b.intrinsic || b.genus < 2 || chart.z.size() != b.mesh.nf)
  {
    Conformal_net<TriangleMesh> net;
    net.method = "motorcycle graph";
    net.status = !b.status.is_ok() ? b.status
                 : Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
                     "the motorcycle graph needs a basis of genus >= 2 on the input mesh and a chart on that mesh");
    return net;
  }
  std::optional<double> alpha;
  if(!is_default_parameter<NamedParameters, internal_np::layout_rotation_t>::value)
    alpha = choose_parameter(get_parameter(np, internal_np::layout_rotation), 0.0);
  const std::size_t rotations = choose_parameter(get_parameter(np, internal_np::number_of_layout_rotations), std::size_t(8));
  Conformal_net<TriangleMesh> net = internal::best_motorcycle_net(b, chart, alpha, rotations);
  net.figures.seconds = timer.time();
  return net;
}

namespace internal {

/// The net of a disk or an annulus: the map's status, the input indexed as the map saw it (its
/// ear triangles split), then `build(m, split, draft)` gives the draft or the reason it cannot.
template <typename TriangleMesh, typename NamedParameters, typename DraftBuilder>
Conformal_net<TriangleMesh> boundary_net(const TriangleMesh& tm, const Conformal_status& map_status, const char* method,
                                         std::size_t boundary_loops, const NamedParameters& np, const DraftBuilder& build)
{
  CGAL::Real_timer timer;
  timer.start();
  Conformal_net<TriangleMesh> net;
  net.method = method;
  net.boundary_loops = boundary_loops;
  if(!map_status.is_ok())
  {
    net.status = map_status;
    return net;
  }
  Mesh_indexing<TriangleMesh> ix;
  std::string problem;
  const Indexed_triangle_mesh m = input_indexed_mesh(tm, np, ix, problem);
  if(problem.empty())
  {
    std::vector<std::array<double, 3> > points(m.nv, {{0, 0, 0}}); // the split replay only needs the combinatorics
    const Ear_split split = split_ear_triangles(m, points);
    Layout_draft d;
    problem = build(m, split, d);
    if(problem.empty())
      finish_net(d, m.face_vertex, m.nv, ix, net);
  }
  if(!problem.empty())
    net.status = Conformal_status::failure(Conformal_status::INCONSISTENT, problem);
  net.figures.seconds = timer.time();
  return net;
}

} // namespace internal

/// \ingroup PkgTSplineFittingFunctions
/// The conformal net of a disk: the rectangle of `disk_rectangle_map(tm)`, one patch with its four
/// sides on the boundary ("disk rectangle").
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Conformal_net<TriangleMesh> disk_conformal_net(const TriangleMesh& tm, const Disk_rectangle_map<TriangleMesh>& map,
                                               const NamedParameters& np = parameters::default_values())
{
  return internal::boundary_net(tm, map.status, "disk rectangle", 1, np,
                                [&](const internal::Indexed_triangle_mesh& m, const internal::Ear_split& split,
                                    internal::Layout_draft& d) {
                                  std::vector<std::complex<double> > uv = map.uv;
                                  uv.insert(uv.end(), map.midpoint_uv.begin(), map.midpoint_uv.end());
                                  return internal::build_disk_draft(m, split, uv, map.modulus, d);
                                });
}

/// \ingroup PkgTSplineFittingFunctions
/// The conformal net of an annulus: the cylinder of `cylinder_map(tm)`, one patch glued to itself
/// left to right, bottom and top on the two boundary loops ("annulus cylinder").
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDefault{a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Conformal_net<TriangleMesh> annulus_conformal_net(const TriangleMesh& tm, const Cylinder_map<TriangleMesh>& map,
                                                  const NamedParameters& np = parameters::default_values())
{
  return internal::boundary_net(tm, map.status, "annulus cylinder", 2, np,
                                [&](const internal::Indexed_triangle_mesh& m, const internal::Ear_split& split,
                                    internal::Layout_draft& d) {
                                  if(split.faces != map.chart_faces)
                                    return std::string("the cylinder map was computed on another mesh");
                                  return internal::build_annulus_draft(m, split, map.chart, map.circumference, d);
                                });
}

/// \ingroup PkgTSplineFittingFunctions
/// The conformal net of a connected triangle mesh in one call, the conformal structure included:
/// - closed, genus g >= 1: `compute_holomorphic_basis()`, `select_holomorphic_form()` and
///   `compute_conformal_net(tm, basis, selection, np)` (genus 1: one twisted rectangle; genus >= 2:
///   with the default `Layout_method::AUTOMATIC`, the level-set and the motorcycle-graph layouts,
///   the better one by the cost proxy as the net and the other one in `alternatives`);
/// - disk (genus 0, one boundary loop): `disk_rectangle_map()` and `disk_conformal_net()`;
/// - annulus (genus 0, two boundary loops): `cylinder_map()` and `annulus_conformal_net()`.
///
/// Every other input gets status `Conformal_status::WRONG_TOPOLOGY` with a message that starts
/// with "not yet supported: " (closed genus 0, other boundary configurations, several connected
/// components, an empty mesh); errors of the stages (e.g. `COLLAPSED` conformal factor) are passed
/// on. `genus`, `boundary_loops` and `structure_seconds` (the time of the conformal-structure
/// stage; `figures.seconds` is the time of the net) are always set.
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{position_tolerance, layout_method, layout_rotation, number_of_layout_rotations}
///     \cgalParamDescription{as for `compute_conformal_net(tm, basis, selection, np)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_candidate_forms, intrinsic_delaunay, rectangle_corners, sparse_linear_solver, verbose}
///     \cgalParamDescription{passed on to the conformal-structure stage (`intrinsic_delaunay` is refused
///       by the net, which traces on the input mesh)}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map, geom_traits}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`, a \cgal Kernel deduced from the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
Conformal_net<TriangleMesh> compute_conformal_net(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  CGAL::Real_timer timer;
  timer.start();
  Topology_facts facts;
  compute_topology_facts(tm, facts, np);
  Conformal_net<TriangleMesh> net;
  if(facts.components.size() != 1)
  {
    net.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      facts.components.empty() ? std::string("not yet supported: an empty mesh has no conformal net")
                               : "not yet supported: " + std::to_string(facts.components.size()) +
                                   " connected components; compute the net of each component on its own");
    return net;
  }
  const Component_facts& c = facts.components.front();
  const std::size_t genus = std::size_t(std::max(0L, c.genus)), loops = c.boundary_loops;
  if(loops == 0 && genus >= 1)
  {
    const Holomorphic_basis<TriangleMesh> b = compute_holomorphic_basis(tm, np);
    const Holomorphic_form_selection s = select_holomorphic_form(b, np);
    const double structure = timer.time();
    net = compute_conformal_net(tm, b, s, np);
    net.structure_seconds = structure;
  }
  else if(loops == 1 && genus == 0)
  {
    const Disk_rectangle_map<TriangleMesh> map = disk_rectangle_map(tm, np);
    const double structure = timer.time();
    net = disk_conformal_net(tm, map, np);
    net.structure_seconds = structure;
  }
  else if(loops == 2 && genus == 0)
  {
    const Cylinder_map<TriangleMesh> map = cylinder_map(tm, np);
    const double structure = timer.time();
    net = annulus_conformal_net(tm, map, np);
    net.structure_seconds = structure;
  }
  else if(loops == 0)
    net.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      "not yet supported: a closed surface of genus 0 (the conformal sphere map and its band-and-caps layout "
      "are not implemented yet)");
  else
    net.status = Conformal_status::failure(Conformal_status::WRONG_TOPOLOGY,
      "not yet supported: a surface of genus " + std::to_string(genus) + " with " + std::to_string(loops) +
      " boundary loops (only disks and annuli have a net with boundary; the double-cover construction is not "
      "implemented yet)");
  net.genus = genus;
  net.boundary_loops = loops;
  for(Conformal_net<TriangleMesh>& a : net.alternatives)
  {
    a.genus = genus;
    a.boundary_loops = loops;
    a.structure_seconds = net.structure_seconds;
  }
  return net;
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_CONFORMAL_NET_H
