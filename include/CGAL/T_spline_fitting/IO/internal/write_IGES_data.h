// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The entities of an IGES 5.3 file for a valid Bezier_patch_complex, as a B-rep that readers get
// sewn (notes: interop.md section 1a): 126 cubic edge curves, one 502 vertex list, one 504 edge
// list, and per face a 128 bicubic surface, a 508 loop (without pcurves, which OpenCASCADE reads
// reliably) and a 510 face; one 514 shell per connected component (form 1 closed, form 2 open).
// Exactly one entity is independent (FreeCAD crashes on several roots): the 514 itself, or,
// with several components, a 402 form 7 group (no back pointers) of the 514s.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_IGES_DATA_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_IGES_DATA_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/CAD_text.h>
#include <CGAL/T_spline_fitting/IO/internal/IGES_sections.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

inline void append_point(std::vector<std::string>& parameters, const Bezier_patch_complex::Point& p)
{
  for(int k = 0; k < 3; ++k)
    parameters.push_back(format_real(p[k]));
}

/// The knot vector of a clamped cubic Bezier over [0, 1], as IGES lists it.
inline void append_Bezier_knots(std::vector<std::string>& parameters)
{
  for(const char* knot : {"0.", "0.", "0.", "0.", "1.", "1.", "1.", "1."})
    parameters.push_back(knot);
}

/// Adds the entities of `c` and returns the DE pointer of the root.
inline int add_IGES_entities(IGES_sections& file, const Bezier_patch_complex& c,
                             const std::vector<Patch_complex_shell>& shells)
{
  // 126: K = 3 (4 poles), degree 3, non-planar, open, polynomial, non-periodic.
  std::vector<int> curve(c.edges.size());
  for(std::size_t e = 0; e < c.edges.size(); ++e)
  {
    std::vector<std::string> p = {"3", "3", "0", "0", "1", "0"};
    append_Bezier_knots(p);
    p.insert(p.end(), 4, "1."); // weights
    for(const Bezier_patch_complex::Point& q : c.edges[e].curve)
      append_point(p, q);
    for(const char* s : {"0.", "1.", "0.", "0.", "0."}) // parameter range, then the unused plane normal
      p.push_back(s);
    curve[e] = file.add_entity(126, 0, p, false);
  }

  std::vector<std::string> vertex_list = {std::to_string(c.vertices.size())};
  for(const Bezier_patch_complex::Point& q : c.vertices)
    append_point(vertex_list, q);
  const int vertices = file.add_entity(502, 1, vertex_list, false);

  // Vertex indices in a 502 list are 1-based.
  std::vector<std::string> edge_list = {std::to_string(c.edges.size())};
  for(std::size_t e = 0; e < c.edges.size(); ++e)
    for(const std::string& s : {std::to_string(curve[e]), std::to_string(vertices), std::to_string(c.edges[e].source + 1),
                                std::to_string(vertices), std::to_string(c.edges[e].target + 1)})
      edge_list.push_back(s);
  const int edges = file.add_entity(504, 1, edge_list, false);

  std::vector<int> face(c.faces.size());
  for(std::size_t f = 0; f < c.faces.size(); ++f)
  {
    // 128: K1 = K2 = 3, degrees 3, open, polynomial, non-periodic; u index fastest; full range.
    std::vector<std::string> s = {"3", "3", "3", "3", "0", "0", "1", "0", "0"};
    append_Bezier_knots(s);
    append_Bezier_knots(s);
    s.insert(s.end(), 16, "1."); // weights
    for(const Bezier_patch_complex::Point& q : c.faces[f].control_points)
      append_point(s, q);
    for(const char* r : {"0.", "1.", "0.", "1."})
      s.push_back(r);
    const int surface = file.add_entity(128, 0, s, false);

    // 508: per edge, type 0 (edge), the 504 and the 1-based index in it, orientation, no pcurve.
    std::vector<std::string> loop = {std::to_string(c.faces[f].loop.size())};
    for(const Bezier_patch_complex::Oriented_edge& oe : c.faces[f].loop)
      for(const std::string& t : {std::string("0"), std::to_string(edges), std::to_string(oe.edge + 1),
                                  std::string(oe.forward ? "1" : "0"), std::string("0")})
        loop.push_back(t);
    const int loop_entity = file.add_entity(508, 1, loop, false);

    // 510: the surface, one loop, which is the outer one.
    face[f] = file.add_entity(510, 1, {std::to_string(surface), "1", "1", std::to_string(loop_entity)}, false);
  }

  const bool one_shell = shells.size() == 1;
  std::vector<std::string> members = {std::to_string(shells.size())};
  int shell = 0;
  for(const Patch_complex_shell& sh : shells)
  {
    // 514: the faces, each oriented as its surface.
    std::vector<std::string> p = {std::to_string(sh.faces.size())};
    for(std::size_t f : sh.faces)
    {
      p.push_back(std::to_string(face[f]));
      p.push_back("1");
    }
    shell = file.add_entity(514, sh.closed ? 1 : 2, p, one_shell);
    members.push_back(std::to_string(shell));
  }
  return one_shell ? shell : file.add_entity(402, 7, members, true);
}

/// The 26 Global parameters: units millimetre, the resolution and size of the model, IGES 5.3.
inline std::vector<std::string> IGES_global_parameters(const std::string& name, const Patch_complex_scale& scale)
{
  const std::string system = IGES_string("CGAL T_spline_fitting");
  const std::string file = IGES_string(ascii_text(name).substr(0, 40));
  const std::string date = IGES_string(utc_time("%Y%m%d.%H%M%S"));
  return {IGES_string(","), IGES_string(";"), // 1, 2: delimiters
          system, file, system, system,       // 3 sender id, 4 file name, 5 system id, 6 preprocessor
          "32", "38", "6", "308", "15",       // 7 integer bits, 8-11 float and double range and digits
          file, "1.", "2", IGES_string("MM"), // 12 receiver id, 13 scale, 14 unit flag (mm), 15 unit name
          "1", "1.", date,                    // 16 line weight grades, 17 max line width, 18 date
          format_real(scale.resolution), format_real(scale.max_coordinate), // 19 resolution, 20 max coordinate
          "", "", "11", "0", date, ""};       // 21 author, 22 organization, 23 IGES 5.3, 24 drafting, 25 date, 26
}

/// A whole IGES file.
inline void write_IGES_file(std::ostream& os, const Bezier_patch_complex& c, const std::vector<Patch_complex_shell>& shells,
                            const Patch_complex_scale& scale, const std::string& name)
{
  IGES_sections file;
  add_IGES_entities(file, c, shells);
  file.write(os, "CGAL T_spline_fitting: bicubic Bezier faces, IGES 5.3 B-rep",
             IGES_global_parameters(name, scale));
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_IGES_DATA_H
