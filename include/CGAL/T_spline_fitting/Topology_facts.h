// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the input checks found: the defects of the file as given, the repairs applied, and the
// topology of every connected component of the repaired mesh.

#ifndef CGAL_T_SPLINE_FITTING_TOPOLOGY_FACTS_H
#define CGAL_T_SPLINE_FITTING_TOPOLOGY_FACTS_H

#include <CGAL/T_spline_fitting/internal/Json.h>

#include <cstddef>
#include <iomanip>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {

enum class Orientation_class
{
  OUTWARD,      ///< closed, positive enclosed volume
  INWARD,       ///< closed, negative enclosed volume
  OPEN,         ///< consistent, with boundary (no inside or outside)
  INCONSISTENT, ///< neighbouring faces disagree (input only)
  UNDETERMINED  ///< closed but the enclosed volume is zero to round-off
};

inline const char* to_string(Orientation_class o)
{
  switch(o)
  {
    case Orientation_class::OUTWARD: return "outward";
    case Orientation_class::INWARD: return "inward";
    case Orientation_class::OPEN: return "consistent (open)";
    case Orientation_class::INCONSISTENT: return "inconsistent";
    default: return "undetermined";
  }
}

/// One edge-connected component of the repaired mesh.
struct Component_facts
{
  std::size_t vertices = 0, edges = 0, faces = 0;
  long euler_characteristic = 0; ///< V - E + F
  long genus = 0;                ///< (2 - chi - boundary_loops) / 2
  std::size_t boundary_loops = 0;
  Orientation_class orientation = Orientation_class::UNDETERMINED; ///< after repair
  double bbox_diagonal = 0;

  bool is_closed() const { return boundary_loops == 0; }
};

/// Defects of the input as given (before any repair).
struct Input_defects
{
  std::size_t duplicate_vertices = 0;  ///< vertices with bit-identical coordinates to an earlier one
  std::size_t isolated_vertices = 0;   ///< vertices no face uses
  std::size_t degenerate_faces = 0;    ///< fewer than 3 distinct vertices, or zero area (exact test)
  std::size_t duplicate_faces = 0;     ///< same vertex set as an earlier face
  std::size_t polygons = 0;            ///< faces with more than 3 vertices
  std::size_t non_manifold_edges = 0;  ///< edges with more than 2 faces
  std::size_t non_manifold_vertices = 0; ///< vertices whose faces form more than one fan
  std::size_t inconsistent_orientation_edges = 0;
};

/// Repairs applied, each counted.
struct Repair_counts
{
  std::size_t merged_duplicate_vertices = 0;
  std::size_t removed_isolated_vertices = 0;
  std::size_t removed_degenerate_faces = 0;
  std::size_t removed_duplicate_faces = 0;
  std::size_t triangulated_polygons = 0;
  std::size_t split_non_manifold_vertices = 0;
  std::size_t reoriented_faces = 0;           ///< flipped to agree with their neighbours
  std::size_t flipped_inward_components = 0;  ///< closed components turned outward
  std::size_t split_boundary_edges = 0;       ///< of a disk with fewer than 4 boundary vertices, at their midpoints
  std::size_t flattened_spikes = 0;           ///< only when asked (flatten_spikes.h)
  double largest_spike_move = 0;              ///< of a flattened spike, relative to the bounding-box diagonal

  std::size_t total() const
  {
    return merged_duplicate_vertices + removed_isolated_vertices + removed_degenerate_faces + removed_duplicate_faces +
           triangulated_polygons + split_non_manifold_vertices + reoriented_faces + flipped_inward_components +
           split_boundary_edges + flattened_spikes;
  }
};

struct Topology_facts
{
  std::string file_name, format;
  std::size_t input_vertices = 0, input_faces = 0; ///< as stored in the file
  Input_defects defects;
  bool input_manifold = true;   ///< no non-manifold edge or vertex, no repeated vertex in a face
  Orientation_class input_orientation = Orientation_class::UNDETERMINED;
  Repair_counts repairs;

  // The repaired mesh.
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::vector<Component_facts> components; ///< ordered by their first face
  double bbox_diagonal = 0;

  long euler_characteristic() const
  {
    return long(vertices) - long(edges) + long(faces);
  }
  std::vector<long> genera() const
  {
    std::vector<long> g;
    for(const Component_facts& c : components) g.push_back(c.genus);
    return g;
  }
  std::vector<std::size_t> boundary_loops() const
  {
    std::vector<std::size_t> b;
    for(const Component_facts& c : components) b.push_back(c.boundary_loops);
    return b;
  }
};

/// The facts as JSON; the keys are those of `tspline_fit --info --json` and of the report's `input`.
inline internal::Json to_json(const Topology_facts& f)
{
  using internal::Json;
  Json j = Json::object();
  j["file"] = f.file_name;
  j["format"] = f.format;
  j["vertices"] = f.vertices;
  j["edges"] = f.edges;
  j["faces"] = f.faces;
  j["components"] = f.components.size();
  j["genus"] = Json::array_of(f.genera());
  j["boundary_loops"] = Json::array_of(f.boundary_loops());
  Json chi = Json::array();
  for(const Component_facts& c : f.components) chi.push_back(Json(c.euler_characteristic));
  j["euler_characteristic"] = chi;
  j["manifold"] = f.input_manifold;
  j["orientation"] = to_string(f.input_orientation);
  j["bbox_diagonal"] = f.bbox_diagonal;

  Json input = Json::object();
  input["vertices"] = f.input_vertices;
  input["faces"] = f.input_faces;
  input["duplicate_vertices"] = f.defects.duplicate_vertices;
  input["isolated_vertices"] = f.defects.isolated_vertices;
  input["degenerate_faces"] = f.defects.degenerate_faces;
  input["duplicate_faces"] = f.defects.duplicate_faces;
  input["polygons"] = f.defects.polygons;
  input["non_manifold_edges"] = f.defects.non_manifold_edges;
  input["non_manifold_vertices"] = f.defects.non_manifold_vertices;
  input["inconsistent_orientation_edges"] = f.defects.inconsistent_orientation_edges;
  j["input"] = input;

  Json r = Json::object();
  r["merged_duplicate_vertices"] = f.repairs.merged_duplicate_vertices;
  r["removed_isolated_vertices"] = f.repairs.removed_isolated_vertices;
  r["removed_degenerate_faces"] = f.repairs.removed_degenerate_faces;
  r["removed_duplicate_faces"] = f.repairs.removed_duplicate_faces;
  r["triangulated_polygons"] = f.repairs.triangulated_polygons;
  r["split_non_manifold_vertices"] = f.repairs.split_non_manifold_vertices;
  r["reoriented_faces"] = f.repairs.reoriented_faces;
  r["flipped_inward_components"] = f.repairs.flipped_inward_components;
  r["split_boundary_edges"] = f.repairs.split_boundary_edges;
  r["flattened_spikes"] = f.repairs.flattened_spikes;
  if(f.repairs.flattened_spikes > 0)
    r["largest_spike_move"] = f.repairs.largest_spike_move;
  j["repairs"] = r;

  Json comps = Json::array();
  for(const Component_facts& c : f.components)
  {
    Json cj = Json::object();
    cj["vertices"] = c.vertices;
    cj["edges"] = c.edges;
    cj["faces"] = c.faces;
    cj["euler_characteristic"] = c.euler_characteristic;
    cj["genus"] = c.genus;
    cj["boundary_loops"] = c.boundary_loops;
    cj["orientation"] = to_string(c.orientation);
    cj["bbox_diagonal"] = c.bbox_diagonal;
    comps.push_back(cj);
  }
  j["per_component"] = comps;
  return j;
}

/// The facts as a table for people (what `tspline_fit --info` prints).
inline std::string to_table(const Topology_facts& f)
{
  std::ostringstream out;
  auto yes_no = [](bool b) { return b ? "yes" : "no"; };
  out << "Input             " << f.file_name << "  [" << f.format << "]\n"
      << "As stored         " << f.input_vertices << " vertices, " << f.input_faces << " faces\n"
      << "Checked mesh      " << f.vertices << " vertices, " << f.edges << " edges, " << f.faces << " triangles, "
      << f.components.size() << (f.components.size() == 1 ? " component\n" : " components\n")
      << "Bounding box      diagonal " << f.bbox_diagonal << "\n"
      << "Manifold (input)  " << yes_no(f.input_manifold) << "\n"
      << "Orientation       " << to_string(f.input_orientation) << " (input)\n\n";

  out << std::left << std::setw(11) << "component" << std::right << std::setw(9) << "V" << std::setw(9) << "E"
      << std::setw(9) << "F" << std::setw(7) << "chi" << std::setw(7) << "genus" << std::setw(10) << "boundary"
      << "  " << std::left << std::setw(19) << "orientation" << "bbox diagonal\n";
  for(std::size_t i = 0; i < f.components.size(); ++i)
  {
    const Component_facts& c = f.components[i];
    out << std::left << std::setw(11) << (i + 1) << std::right << std::setw(9) << c.vertices << std::setw(9) << c.edges
        << std::setw(9) << c.faces << std::setw(7) << c.euler_characteristic << std::setw(7) << c.genus << std::setw(10)
        << c.boundary_loops << "  " << std::left << std::setw(19) << to_string(c.orientation) << c.bbox_diagonal << "\n";
  }

  auto list = [&](const char* title, const std::vector<std::pair<const char*, std::size_t> >& items) {
    out << "\n" << title << ":";
    bool any = false;
    for(const auto& it : items)
      if(it.second > 0)
      {
        out << "\n  " << std::left << std::setw(32) << it.first << std::right << it.second;
        any = true;
      }
    out << (any ? "\n" : " none\n");
  };
  const Input_defects& d = f.defects;
  list("Defects of the input", {{"duplicate vertices", d.duplicate_vertices}, {"isolated vertices", d.isolated_vertices},
                                {"degenerate faces", d.degenerate_faces}, {"duplicate faces", d.duplicate_faces},
                                {"polygons (more than 3 sides)", d.polygons}, {"non-manifold edges", d.non_manifold_edges},
                                {"non-manifold vertices", d.non_manifold_vertices},
                                {"inconsistently oriented edges", d.inconsistent_orientation_edges}});
  const Repair_counts& r = f.repairs;
  list("Repairs applied", {{"merged duplicate vertices", r.merged_duplicate_vertices},
                           {"removed isolated vertices", r.removed_isolated_vertices},
                           {"removed degenerate faces", r.removed_degenerate_faces},
                           {"removed duplicate faces", r.removed_duplicate_faces},
                           {"triangulated polygons", r.triangulated_polygons},
                           {"split non-manifold vertices", r.split_non_manifold_vertices},
                           {"re-oriented faces", r.reoriented_faces},
                           {"flipped inward components", r.flipped_inward_components},
                           {"split boundary edges (corners)", r.split_boundary_edges},
                           {"flattened spikes (asked for)", r.flattened_spikes}});
  return out.str();
}

} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_TOPOLOGY_FACTS_H
