// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Writes the input mesh coloured by its distance to the fitted surface (a binary PLY that
// MeshLab, CloudCompare or ParaView show as it is): the picture of where the fit is good and
// where it breaks the tolerance.

#ifndef CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H
#define CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H

#include <CGAL/T_spline_fitting/Fitting_error.h>
#include <CGAL/T_spline_fitting/IO/internal/error_colour.h>
#include <CGAL/T_spline_fitting/IO/internal/write_file_atomically.h>
#include <CGAL/T_spline_fitting/named_parameters.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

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
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, mesh));
  const auto vim = CGAL::get_initialized_vertex_index_map(mesh, np);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::position_tolerance),
                                            parameters::default_position_tolerance);
  const bool overwrite = choose_parameter(get_parameter(np, internal_np::overwrite), false);
  const std::size_t nv = num_vertices(mesh), nf = num_faces(mesh);
  if(error.vertex_distances.size() != nv)
  {
    message = "the error has " + std::to_string(error.vertex_distances.size()) + " vertex distances but the mesh has " +
              std::to_string(nv) + " vertices; measure this mesh first";
    return false;
  }
  if(nv > std::size_t((std::numeric_limits<std::int32_t>::max)()))
  {
    message = "the mesh has too many vertices for 32-bit PLY indices";
    return false;
  }

  std::ostringstream header;
  header.precision(17);
  header << "ply\nformat binary_little_endian 1.0\n"
         << "comment T_spline_fitting error map: quality = distance to the surface / bounding-box diagonal ("
         << error.bbox_diagonal << ")\n"
         << "comment colour: blue 0, green " << 0.5 * tolerance << ", red " << tolerance << " (the tolerance), magenta above\n"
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
    internal::append_little_endian(body, CGAL::to_double(p.x()));
    internal::append_little_endian(body, CGAL::to_double(p.y()));
    internal::append_little_endian(body, CGAL::to_double(p.z()));
    const double relative = error.vertex_distances[i] == 0. ? 0. : error.vertex_distances[i] / error.bbox_diagonal;
    for(unsigned char c : internal::error_colour(relative, tolerance))
      body.push_back(static_cast<char>(c));
    internal::append_little_endian(body, static_cast<float>(relative));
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
      internal::append_little_endian(body, c);
  }
  return internal::write_file_atomically(
      path, overwrite, [&](std::ostream& os) { os << header.str() << body; }, message);
}

/// The version without the message.
template <typename TriangleMesh, typename NamedParameters = parameters::Default_named_parameters>
bool write_error_PLY(const std::string& path, const TriangleMesh& mesh, const Fitting_error& error,
                     const NamedParameters& np = parameters::default_values())
{
  std::string message;
  return write_error_PLY(path, mesh, error, message, np);
}

} // namespace IO
} // namespace T_spline_fitting
} // namespace CGAL

#endif // CGAL_T_SPLINE_FITTING_IO_WRITE_ERROR_PLY_H
