// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A picture of a layout for people: the rectangles of a Rectangle_complex in their flat
// coordinates (one scale for all, packed in rows), each with the mesh edges whose two ends lie in
// it, one colour per rectangle; boundary segments black, glued segments grey, C0 creases red,
// extraordinary points as red dots.

#ifndef CGAL_T_SPLINE_FITTING_IO_WRITE_LAYOUT_SVG_H
#define CGAL_T_SPLINE_FITTING_IO_WRITE_LAYOUT_SVG_H

#include <CGAL/T_spline_fitting/Chart_point.h>
#include <CGAL/T_spline_fitting/Rectangle_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

namespace IO {
namespace internal {

struct Rectangle_placement
{
  double x = 0, y = 0; // top-left corner of the rectangle's box in the picture, in flat units
};

// Rows of rectangles sorted by height, each row at most `row_width` wide.
inline std::vector<Rectangle_placement> pack_rectangles(const std::vector<double>& w, const std::vector<double>& h,
                                                        double gap, double& total_width, double& total_height)
{
  std::vector<std::size_t> order(w.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return h[a] > h[b]; });
  double area = 0, widest = 0;
  for(std::size_t i = 0; i < w.size(); ++i)
  {
    area += (w[i] + gap) * (h[i] + gap);
    widest = (std::max)(widest, w[i]);
  }
  const double row_width = (std::max)(widest, std::sqrt(area) * 1.5);
  std::vector<Rectangle_placement> place(w.size());
  double x = 0, y = 0, row_height = 0;
  total_width = 0;
  for(std::size_t r : order)
  {
    if(x > 0 && x + w[r] > row_width)
    {
      y += row_height + gap;
      x = 0;
      row_height = 0;
    }
    place[r] = {x, y};
    x += w[r] + gap;
    row_height = (std::max)(row_height, h[r]);
    total_width = (std::max)(total_width, x);
  }
  total_height = y + row_height;
  return place;
}

inline std::string rectangle_colour(std::size_t r)
{
  // Hues spread by the golden angle, so neighbours in index order differ clearly.
  const double hue = std::fmod(double(r) * 137.508, 360.0);
  char buf[32];
  std::snprintf(buf, sizeof buf, "hsl(%.0f,70%%,45%%)", hue);
  return buf;
}

} // namespace internal

/// Writes the picture of `complex` with the edges of `mesh`, whose vertex `v` (by index in
/// `vertices(mesh)` order) lies at `chart[v]`. Returns false with the reason in `message`.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{overwrite}
///     \cgalParamDescription{whether an existing file at `path` is replaced}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_layout_SVG(const std::string& path, const Rectangle_complex& complex, const TriangleMesh& mesh,
                      const std::vector<Chart_point>& chart, std::string& message,
                      const NamedParameters& np = parameters::default_values())
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  if(chart.size() != num_vertices(mesh))
  {
    message = "the chart has " + std::to_string(chart.size()) + " points for " + std::to_string(num_vertices(mesh)) + " vertices";
    return false;
  }
  const std::size_t n = complex.number_of_rectangles();
  std::vector<double> w(n), h(n);
  double largest = 0;
  for(std::size_t r = 0; r < n; ++r)
  {
    w[r] = double(complex.width(r)) * complex.unit();
    h[r] = double(complex.height(r)) * complex.unit();
    largest = (std::max)(largest, (std::max)(w[r], h[r]));
  }
  const double gap = 0.04 * largest;
  double total_w = 0, total_h = 0;
  const std::vector<internal::Rectangle_placement> place = internal::pack_rectangles(w, h, gap, total_w, total_h);
  const double scale = 1600.0 / (std::max)(total_w, 1e-300); // picture width in pixels
  const double stroke = 0.6;

  auto write = [&](std::ostream& out) {
    auto X = [&](std::size_t r, double u) { return (place[r].x + u) * scale + 10; };
    auto Y = [&](std::size_t r, double v) { return (place[r].y + h[r] - v) * scale + 10; }; // v up
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.0f\" height=\"%.0f\" viewBox=\"0 0 %.0f %.0f\">\n",
                  total_w * scale + 20, total_h * scale + 40, total_w * scale + 20, total_h * scale + 40);
    out << buf << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";

    // Mesh edges inside their rectangle.
    std::vector<std::string> paths(n);
    auto index = get(CGAL::vertex_index, mesh);
    for(edge_descriptor e : edges(mesh))
    {
      const vertex_descriptor a = source(e, mesh), b = target(e, mesh);
      const Chart_point& p = chart[get(index, a)];
      const Chart_point& q = chart[get(index, b)];
      if(p.patch != q.patch || p.patch >= n)
        continue;
      // An edge across a side that its rectangle is glued to (a torus, an annulus) would be drawn
      // across the whole rectangle.
      if(std::abs(p.u - q.u) > 0.5 * w[p.patch] || std::abs(p.v - q.v) > 0.5 * h[p.patch])
        continue;
      std::snprintf(buf, sizeof buf, "M%.1f %.1fL%.1f %.1f", X(p.patch, p.u), Y(p.patch, p.v), X(q.patch, q.u), Y(q.patch, q.v));
      paths[p.patch] += buf;
    }
    for(std::size_t r = 0; r < n; ++r)
    {
      const std::string c = internal::rectangle_colour(r);
      std::snprintf(buf, sizeof buf, "<rect x=\"%.1f\" y=\"%.1f\" width=\"%.1f\" height=\"%.1f\" fill=\"", X(r, 0), Y(r, h[r]),
                    w[r] * scale, h[r] * scale);
      out << buf << c << "\" fill-opacity=\"0.08\"/>\n";
      if(!paths[r].empty())
        out << "<path d=\"" << paths[r] << "\" stroke=\"" << c << "\" stroke-width=\"" << stroke * 0.5 << "\" fill=\"none\"/>\n";
      std::snprintf(buf, sizeof buf, "<text x=\"%.1f\" y=\"%.1f\" font-size=\"12\" font-family=\"sans-serif\">%zu (%.3g x %.3g)</text>\n",
                    X(r, 0) + 3, Y(r, h[r]) + 13, r, w[r], h[r]);
      out << buf;
    }
    // Segments: boundary black, glued grey, creases red.
    for(const Rectangle_complex::Segment& s : complex.segments())
    {
      const Lattice_point a = complex.point_on_side(s.rectangle, s.side, s.lo);
      const Lattice_point b = complex.point_on_side(s.rectangle, s.side, s.hi);
      const double u = complex.unit();
      const char* colour = !s.glued ? "black" : s.crease ? "red" : "grey";
      std::snprintf(buf, sizeof buf, "<line x1=\"%.1f\" y1=\"%.1f\" x2=\"%.1f\" y2=\"%.1f\" stroke=\"%s\" stroke-width=\"%.1f\"/>\n",
                    X(s.rectangle, double(a[0]) * u), Y(s.rectangle, double(a[1]) * u), X(s.rectangle, double(b[0]) * u),
                    Y(s.rectangle, double(b[1]) * u), colour, s.glued ? 1.0 : 2.0);
      out << buf;
    }
    for(std::size_t e : complex.extraordinary_points())
      for(const Rectangle_complex::Incidence& inc : complex.layout_vertices()[e].incidences)
      {
        std::snprintf(buf, sizeof buf, "<circle cx=\"%.1f\" cy=\"%.1f\" r=\"4\" fill=\"red\"/>\n",
                      X(inc.rectangle, double(inc.point[0]) * complex.unit()), Y(inc.rectangle, double(inc.point[1]) * complex.unit()));
        out << buf;
      }
    std::snprintf(buf, sizeof buf,
                  "<text x=\"10\" y=\"%.0f\" font-size=\"14\" font-family=\"sans-serif\">%zu rectangles, %zu extraordinary points; "
                  "black: boundary, grey: glued, red: C0 crease</text>\n</svg>\n",
                  total_h * scale + 32, n, complex.extraordinary_points().size());
    out << buf;
  };
  const bool overwrite = parameters::choose_parameter(parameters::get_parameter(np, internal_np::overwrite), false);
  return internal::write_file_atomically(path, overwrite, write, message);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_WRITE_LAYOUT_SVG_H
