// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The text of a STEP AP214 file (ISO 10303-21) for a valid Bezier_patch_complex: the entity chain
// that OpenCASCADE and FreeCAD read as sewn shells (notes: interop.md section 1b). Each face is an
// ADVANCED_FACE on a bicubic B_SPLINE_SURFACE_WITH_KNOTS; faces share EDGE_CURVEs (cubic
// B_SPLINE_CURVE_WITH_KNOTS, 3D only: readers compute the pcurves) and VERTEX_POINTs; one
// OPEN_SHELL or CLOSED_SHELL per connected component, all in one SHELL_BASED_SURFACE_MODEL,
// under the product and the millimetre context that readers need to find a shape at all.

#ifndef CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_STEP_DATA_H
#define CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_STEP_DATA_H

#include <CGAL/T_spline_fitting/IO/Bezier_patch_complex.h>
#include <CGAL/T_spline_fitting/IO/internal/CAD_text.h>
#include <CGAL/T_spline_fitting/IO/internal/Patch_complex_facts.h>

#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

/// Numbers the entities of the DATA section as they are written.
class STEP_entity_writer
{
public:
  explicit STEP_entity_writer(std::ostream& os) : os_(os) {}

  std::size_t add(const std::string& entity)
  {
    os_ << '#' << next_ << '=' << entity << ";\n";
    return next_++;
  }

private:
  std::ostream& os_;
  std::size_t next_ = 1;
};

/// A STEP string literal: printable ASCII, apostrophes doubled.
inline std::string STEP_string(const std::string& text)
{
  std::string s = "'";
  for(char c : ascii_text(text))
    s += c == '\'' ? std::string("''") : std::string(1, c);
  return s + "'";
}

inline std::string STEP_reference(std::size_t id) { return "#" + std::to_string(id); }

inline std::string STEP_list(const std::vector<std::size_t>& ids)
{
  std::string s = "(";
  for(std::size_t i = 0; i < ids.size(); ++i)
    s += (i ? "," : "") + STEP_reference(ids[i]);
  return s + ")";
}

inline std::size_t add_STEP_point(STEP_entity_writer& w, const Bezier_patch_complex::Point& p)
{
  return w.add("CARTESIAN_POINT('',(" + format_real(p[0]) + "," + format_real(p[1]) + "," + format_real(p[2]) + "))");
}

/// The geometric context: 3D, millimetre / radian / steradian, and the length uncertainty.
inline std::size_t add_STEP_context(STEP_entity_writer& w, double uncertainty)
{
  const std::size_t mm = w.add("(LENGTH_UNIT()NAMED_UNIT(*)SI_UNIT(.MILLI.,.METRE.))");
  const std::size_t radian = w.add("(NAMED_UNIT(*)PLANE_ANGLE_UNIT()SI_UNIT($,.RADIAN.))");
  const std::size_t steradian = w.add("(NAMED_UNIT(*)SI_UNIT($,.STERADIAN.)SOLID_ANGLE_UNIT())");
  const std::size_t accuracy = w.add("UNCERTAINTY_MEASURE_WITH_UNIT(LENGTH_MEASURE(" + format_real(uncertainty) + ")," +
                                     STEP_reference(mm) + ",'distance_accuracy_value','confusion accuracy')");
  return w.add("(GEOMETRIC_REPRESENTATION_CONTEXT(3)GLOBAL_UNCERTAINTY_ASSIGNED_CONTEXT((" + STEP_reference(accuracy) +
               "))GLOBAL_UNIT_ASSIGNED_CONTEXT(" + STEP_list({mm, radian, steradian}) +
               ")REPRESENTATION_CONTEXT('3D','3D context with units and uncertainty'))");
}

/// The product chain that makes `representation` the shape of a part named `name`.
inline void add_STEP_product(STEP_entity_writer& w, const std::string& name, std::size_t representation)
{
  const std::size_t application = w.add("APPLICATION_CONTEXT('core data for automotive mechanical design processes')");
  w.add("APPLICATION_PROTOCOL_DEFINITION('international standard','automotive_design',2000," +
        STEP_reference(application) + ")");
  const std::size_t product_context = w.add("PRODUCT_CONTEXT(''," + STEP_reference(application) + ",'mechanical')");
  const std::size_t product = w.add("PRODUCT(" + STEP_string(name) + "," + STEP_string(name) + ",'',(" +
                                    STEP_reference(product_context) + "))");
  w.add("PRODUCT_RELATED_PRODUCT_CATEGORY('part',$,(" + STEP_reference(product) + "))");
  const std::size_t formation = w.add("PRODUCT_DEFINITION_FORMATION('',''," + STEP_reference(product) + ")");
  const std::size_t definition_context =
      w.add("PRODUCT_DEFINITION_CONTEXT('part definition'," + STEP_reference(application) + ",'design')");
  const std::size_t definition = w.add("PRODUCT_DEFINITION('design',''," + STEP_reference(formation) + "," +
                                       STEP_reference(definition_context) + ")");
  const std::size_t shape = w.add("PRODUCT_DEFINITION_SHAPE('',''," + STEP_reference(definition) + ")");
  w.add("SHAPE_DEFINITION_REPRESENTATION(" + STEP_reference(shape) + "," + STEP_reference(representation) + ")");
}

/// The DATA section entities of a valid complex.
inline void write_STEP_entities(std::ostream& os, const Bezier_patch_complex& c,
                                const std::vector<Patch_complex_shell>& shells, double uncertainty,
                                const std::string& name)
{
  STEP_entity_writer w(os);
  const std::size_t context = add_STEP_context(w, uncertainty);

  std::vector<std::size_t> point_of_vertex(c.vertices.size()), vertex_point(c.vertices.size());
  for(std::size_t v = 0; v < c.vertices.size(); ++v)
  {
    point_of_vertex[v] = add_STEP_point(w, c.vertices[v]);
    vertex_point[v] = w.add("VERTEX_POINT(''," + STEP_reference(point_of_vertex[v]) + ")");
  }

  // The end points of an edge curve are the points of its vertices (they are equal, see validation).
  std::vector<std::size_t> edge_curve(c.edges.size());
  for(std::size_t e = 0; e < c.edges.size(); ++e)
  {
    const Bezier_patch_complex::Edge& edge = c.edges[e];
    const std::vector<std::size_t> poles = {point_of_vertex[edge.source], add_STEP_point(w, edge.curve[1]),
                                            add_STEP_point(w, edge.curve[2]), point_of_vertex[edge.target]};
    const std::size_t curve = w.add("B_SPLINE_CURVE_WITH_KNOTS('',3," + STEP_list(poles) +
                                    ",.UNSPECIFIED.,.F.,.F.,(4,4),(0.,1.),.PIECEWISE_BEZIER_KNOTS.)");
    edge_curve[e] = w.add("EDGE_CURVE(''," + STEP_reference(vertex_point[edge.source]) + "," +
                          STEP_reference(vertex_point[edge.target]) + "," + STEP_reference(curve) + ",.T.)");
  }

  std::vector<std::size_t> advanced_face(c.faces.size());
  for(std::size_t f = 0; f < c.faces.size(); ++f)
  {
    const Bezier_patch_complex::Face& face = c.faces[f];
    // control_points_list is a list over u of lists over v.
    std::string poles = "(";
    for(int i = 0; i < 4; ++i)
    {
      std::vector<std::size_t> row;
      for(int j = 0; j < 4; ++j)
        row.push_back(add_STEP_point(w, face.control_points[i + 4 * j]));
      poles += (i ? "," : "") + STEP_list(row);
    }
    poles += ")";
    const std::size_t surface = w.add("B_SPLINE_SURFACE_WITH_KNOTS('',3,3," + poles +
                                      ",.UNSPECIFIED.,.F.,.F.,.F.,(4,4),(4,4),(0.,1.),(0.,1.),.PIECEWISE_BEZIER_KNOTS.)");
    std::vector<std::size_t> oriented_edges;
    for(const Bezier_patch_complex::Oriented_edge& oe : face.loop)
      oriented_edges.push_back(w.add("ORIENTED_EDGE('',*,*," + STEP_reference(edge_curve[oe.edge]) + "," +
                                     (oe.forward ? ".T." : ".F.") + ")"));
    const std::size_t loop = w.add("EDGE_LOOP(''," + STEP_list(oriented_edges) + ")");
    const std::size_t bound = w.add("FACE_OUTER_BOUND(''," + STEP_reference(loop) + ",.T.)");
    advanced_face[f] = w.add("ADVANCED_FACE('',(" + STEP_reference(bound) + ")," + STEP_reference(surface) + ",.T.)");
  }

  std::vector<std::size_t> shell_ids;
  for(const Patch_complex_shell& shell : shells)
  {
    std::vector<std::size_t> faces;
    for(std::size_t f : shell.faces)
      faces.push_back(advanced_face[f]);
    shell_ids.push_back(w.add(std::string(shell.closed ? "CLOSED_SHELL" : "OPEN_SHELL") + "(''," + STEP_list(faces) + ")"));
  }
  const std::size_t model = w.add("SHELL_BASED_SURFACE_MODEL(''," + STEP_list(shell_ids) + ")");
  const std::size_t representation =
      w.add("MANIFOLD_SURFACE_SHAPE_REPRESENTATION(" + STEP_string(name) + ",(" + STEP_reference(model) + ")," +
            STEP_reference(context) + ")");
  add_STEP_product(w, name, representation);
}

/// A whole STEP file: header, then the entities.
inline void write_STEP_file(std::ostream& os, const Bezier_patch_complex& c, const std::vector<Patch_complex_shell>& shells,
                            double uncertainty, const std::string& name)
{
  os << "ISO-10303-21;\nHEADER;\n"
     << "FILE_DESCRIPTION(('T-spline surface as bicubic Bezier faces'),'2;1');\n"
     << "FILE_NAME(" << STEP_string(name) << ",'" << utc_time("%Y-%m-%dT%H:%M:%S")
     << "',(''),(''),'CGAL T_spline_fitting','CGAL T_spline_fitting','');\n"
     << "FILE_SCHEMA(('AUTOMOTIVE_DESIGN { 1 0 10303 214 1 1 1 1 }'));\nENDSEC;\nDATA;\n";
  write_STEP_entities(os, c, shells, uncertainty, name);
  os << "ENDSEC;\nEND-ISO-10303-21;\n";
}

} // namespace internal
} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_INTERNAL_WRITE_STEP_DATA_H
