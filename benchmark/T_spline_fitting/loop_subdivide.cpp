// Copyright (c) 2026 CGAL T_spline_fitting contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// loop_subdivide MESH STEPS OUTPUT.off: STEPS Loop subdivisions of a triangle mesh (each one
// multiplies the vertices by about 4), for the scaling rows of end_to_end_table.py: the same
// shape at 1x, 4x, 16x the size, so that time and memory can be compared against size alone.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/subdivision_method_3.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Surface_mesh<Kernel::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc != 4)
  {
    std::cerr << "Usage: loop_subdivide MESH STEPS OUTPUT.off\n";
    return 1;
  }
  const int steps = std::atoi(argv[2]);
  if(steps < 0 || steps > 4)
  {
    std::cerr << "loop_subdivide: STEPS must be between 0 and 4 (each step multiplies the size by 4)\n";
    return 1;
  }
  if(std::ifstream(argv[3]).good())
  {
    std::cerr << "loop_subdivide: " << argv[3] << " exists; remove it first\n";
    return 1;
  }
  Mesh mesh;
  if(!CGAL::Polygon_mesh_processing::IO::read_polygon_mesh(argv[1], mesh) || mesh.is_empty() ||
     !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "loop_subdivide: " << argv[1] << " is not a readable triangle mesh\n";
    return 2;
  }
  if(steps > 0)
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(steps));
  if(!CGAL::IO::write_polygon_mesh(argv[3], mesh, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "loop_subdivide: cannot write " << argv[3] << "\n";
    return 2;
  }
  std::cout << mesh.number_of_vertices() << "\n";
  return 0;
}
