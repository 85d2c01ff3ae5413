// Checks and repairs a mesh and prints its facts: the first stage of the pipeline as a library
// call. Without an argument it opens CGAL's elephant (set CGAL_DATA_DIR to the `data` folder of
// CGAL's datasets, e.g. from Debian's libcgal-demo) or, if that is not set, a mesh shipped here.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/T_spline_fitting.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace TSF = CGAL::T_spline_fitting;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1]
                           : std::getenv("CGAL_DATA_DIR") ? CGAL::data_file_path("meshes/elephant.off")
                                                          : std::string(TSF_EXAMPLE_DATA_DIR) + "/kitten.off";
  CGAL::Surface_mesh<K::Point_3> mesh;
  const TSF::Mesh_check_result result = TSF::read_and_check_mesh(file, mesh);
  if(!result.is_valid())
  {
    std::cerr << result.problem.message() << "\n";
    return EXIT_FAILURE;
  }
  std::cout << TSF::to_table(result.facts);
  return EXIT_SUCCESS;
}
