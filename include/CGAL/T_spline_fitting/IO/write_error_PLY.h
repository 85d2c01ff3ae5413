// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the input mesh coloured by its distance to the fitted surface, or by its normal error
// (binary PLYs that MeshLab, CloudCompare or ParaView show as they are): the pictures of where
// the fit is good and where it breaks a tolerance.

#ifndef CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H
#define CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/IO/internal/error_colour.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace T_spline_fitting {
namespace IO {
namespace internal {

// Appends the little-endian bytes of a value (PLY binary_little_endian, whatever the host is).
template <typename T>
void append_little_endian(std::string& out, T value)
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char first;
  std::memcpy(&first, &one, 1);
  for(std::size_t i = 0; i < sizeof(T); ++i)
    out.push_back(static_cast<char>(bytes[first == 1 ? i : sizeof(T) - 1 - i]));
}

// Writes `mesh` as a binary little-endian PLY whose vertex i carries the colour of values[i]
// against `scale` (error_colour(); grey where values[i] is negative: no value) and the value as
// a float `quality`.
template <typename TriangleMesh, typename VertexPointMap, typename VertexIndexMap>
bool write_vertex_value_PLY(const std::string& path, const TriangleMesh& mesh, VertexPointMap vpm, VertexIndexMap vim,
                            const std::vector<double>& values, double scale, const std::string& comments,
                            bool overwrite, std::string& message)
{
  const std::size_t nv = num_vertices(mesh), nf = num_faces(mesh);
  if(nv > std::size_t((std::numeric_limits<std::int32_t>::max)()))
  {
    message = "the mesh has too many vertices for 32-bit PLY indices";
    return false;
  }
  std::ostringstream header;
  header << "ply\nformat binary_little_endian 1.0\n" << comments
         << "element vertex " << nv << "\nproperty double x\nproperty double y\nproperty double z\n"
         << "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty float quality\n"
         << "element face " << nf << "\nproperty list uchar int vertex_indices\nend_header\n";

  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> by_index(nv);
  for(auto v : vertices(mesh))
    by_index[get(vim, v)] = v;
  std::string body;
  body.reserve(nv * 31 + nf * 13);
  for(std::size_t i = 0; i < nv; ++i)
  {
    const auto& p = get(vpm, by_index[i]);
    append_little_endian(body, CGAL::to_double(p.x()));
    append_little_endian(body, CGAL::to_double(p.y()));
    append_little_endian(body, CGAL::to_double(p.z()));
    const std::array<unsigned char, 3> rgb =
        values[i] < 0. ? std::array<unsigned char, 3>{{128, 128, 128}} : error_colour(values[i], scale);
    for(unsigned char c : rgb)
      body.push_back(static_cast<char>(c));
    append_little_endian(body, static_cast<float>(values[i]));
  }
  for(auto f : faces(mesh))
  {
    std::vector<std::int32_t> corners;
    for(auto v : vertices_around_face(halfedge(f, mesh), mesh))
      corners.push_back(static_cast<std::int32_t>(get(vim, v)));
    if(corners.size() > 255)
    {
      message = "a face has more than 255 vertices";
      return false;
    }
    body.push_back(static_cast<char>(corners.size()));
    for(std::int32_t c : corners)
      append_little_endian(body, c);
  }
  return write_file_atomically(path, overwrite, [&](std::ostream& os) { os << header.str() << body; }, message);
}

inline bool has_one_value_per_vertex(std::size_t values, std::size_t vertices, const char* what, std::string& message)
{
  if(values == vertices)
    return true;
  message = "the error has " + std::to_string(values) + " " + what + " but the mesh has " + std::to_string(vertices) +
            " vertices; measure this mesh first";
  return false;
}

} // namespace internal

/// Writes `mesh` to the file `path` as a binary little-endian PLY whose vertices carry the
/// colour of their distance to the surface in `error` (see measure_fitting_error()): blue at 0,
/// green at half the tolerance, red at the tolerance, magenta above it; and a `quality` property
/// (float) holding the distance relative to the bounding-box diagonal. Positions are doubles.
/// Returns false with the reason in `message`, leaving no file behind, when `error` was not
/// measured on a mesh of this size, when `path` exists and overwrite is not set, or when the
/// file cannot be written. The file is written under a temporary name, then renamed.
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the vertex numbering, the same as for measure_fitting_error()}
///     \cgalParamDefault{the internal index map of `mesh`, or an initialized dynamic one}
///   \cgalParamNEnd
///   \cgalParamNBegin{position_tolerance}
///     \cgalParamDescription{the relative distance shown in red; above it, magenta}
///     \cgalParamType{double}
///     \cgalParamDefault{`parameters::default_position_tolerance` (0.002)}
///   \cgalParamNEnd
///   \cgalParamNBegin{overwrite}
///     \cgalParamDescription{whether an existing file at `path` is replaced}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_error_PLY(const std::string& path, const TriangleMesh& mesh, const Fitting_error& error,
                     std::string& message, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  message.clear();
  const double tolerance = choose_parameter(get_parameter(np, internal_np::position_tolerance),
                                            parameters::default_position_tolerance);
  if(!internal::has_one_value_per_vertex(error.vertex_distances.size(), num_vertices(mesh), "vertex distances", message))
    return false;
  std::vector<double> relative(error.vertex_distances.size());
  for(std::size_t i = 0; i < relative.size(); ++i)
    relative[i] = error.vertex_distances[i] == 0. ? 0. : error.vertex_distances[i] / error.bbox_diagonal;
  std::ostringstream comments;
  comments.precision(17);
  comments << "comment T_spline_fitting error map: quality = distance to the surface / bounding-box diagonal ("
           << error.bbox_diagonal << ")\n"
           << "comment colour: blue 0, green " << 0.5 * tolerance << ", red " << tolerance
           << " (the tolerance), magenta above\n";
  return internal::write_vertex_value_PLY(
      path, mesh, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, mesh)),
      CGAL::get_initialized_vertex_index_map(mesh, np), relative, tolerance, comments.str(),
      choose_parameter(get_parameter(np, internal_np::overwrite), false), message);
}

/// Writes `mesh` as write_error_PLY() does, coloured by the normal error of every vertex,
/// |n_mesh - n_S| at its foot point (Fitting_error::vertex_normal_errors), against the normal
/// tolerance: blue at 0, green at half of it, red at it, magenta above; grey where the vertex has
/// no normal. The `quality` property holds the normal error (-1: none). The tolerance bounds the
/// mean per cell, so a red or magenta vertex is not a failure by itself; a cluster of them is
/// where the cells fail (`max_cell_normal_error`).
///
/// \tparam TriangleMesh a model of `FaceListGraph`
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `mesh`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, mesh)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_index_map}
///     \cgalParamDescription{the vertex numbering, the same as for measure_fitting_error()}
///     \cgalParamDefault{the internal index map of `mesh`, or an initialized dynamic one}
///   \cgalParamNEnd
///   \cgalParamNBegin{normal_tolerance}
///     \cgalParamDescription{the normal error shown in red; above it, magenta}
///     \cgalParamType{double}
///     \cgalParamDefault{`parameters::default_normal_tolerance` (0.1)}
///   \cgalParamNEnd
///   \cgalParamNBegin{overwrite}
///     \cgalParamDescription{whether an existing file at `path` is replaced}
///     \cgalParamType{bool}
///     \cgalParamDefault{false}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_normal_error_PLY(const std::string& path, const TriangleMesh& mesh, const Fitting_error& error,
                            std::string& message, const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  message.clear();
  const double tolerance =
      choose_parameter(get_parameter(np, internal_np::normal_tolerance), parameters::default_normal_tolerance);
  if(!internal::has_one_value_per_vertex(error.vertex_normal_errors.size(), num_vertices(mesh), "vertex normal errors",
                                         message))
    return false;
  std::ostringstream comments;
  comments << "comment T_spline_fitting normal error map: quality = |n_mesh - n_surface| at the vertex (-1: none)\n"
           << "comment colour: blue 0, green " << 0.5 * tolerance << ", red " << tolerance
           << " (the tolerance on the mean per cell), magenta above, grey none\n";
  return internal::write_vertex_value_PLY(
      path, mesh, choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point), get_const_property_map(CGAL::vertex_point, mesh)),
      CGAL::get_initialized_vertex_index_map(mesh, np), error.vertex_normal_errors, tolerance, comments.str(),
      choose_parameter(get_parameter(np, internal_np::overwrite), false), message);
}

/// The version without the message.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_error_PLY(const std::string& path, const TriangleMesh& mesh, const Fitting_error& error,
                     const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_error_PLY(path, mesh, error, message, np);
}

/// The version without the message.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_normal_error_PLY(const std::string& path, const TriangleMesh& mesh, const Fitting_error& error,
                            const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_normal_error_PLY(path, mesh, error, message, np);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H
