# Google Benchmark programs; each compares against a baseline measured in the same run.
function(tsf_add_benchmark name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::T_spline_fitting benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    TSF_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/T_spline_fitting/data"
    TSF_SHARED_MESH_DIR="${TSF_SHARED_MESH_DIR}")
endfunction()

tsf_add_benchmark(bench_mesh_checks)
tsf_add_benchmark(bench_fitting_error)
tsf_add_benchmark(bench_conformal)
tsf_add_benchmark(bench_t_spline)
tsf_add_benchmark(bench_fit)

# The uniform tensor-product baseline of end_to_end_table.py (a program, not a Google Benchmark).
add_executable(uniform_fit uniform_fit.cpp)
target_link_libraries(uniform_fit PRIVATE CGAL::T_spline_fitting)
# The subdivided copies of the scaling rows of end_to_end_table.py (--loop-steps).
add_executable(loop_subdivide loop_subdivide.cpp)
target_link_libraries(loop_subdivide PRIVATE CGAL::T_spline_fitting)
tsf_add_benchmark(bench_conformal_net)
