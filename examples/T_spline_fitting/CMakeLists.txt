# tspline_fit (the command-line program) and the short examples.
function(tsf_add_example name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::T_spline_fitting)
  target_compile_options(${name} PRIVATE -Wall -Wextra)
  target_compile_definitions(${name} PRIVATE TSF_EXAMPLE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endfunction()

tsf_add_example(tspline_fit)
tsf_add_example(check_mesh)
