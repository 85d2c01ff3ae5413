# Every test_*.cpp here is one GoogleTest program; ctest runs each test case on its own.
include(GoogleTest)

set(TSF_TEST_DEFINITIONS
  TSF_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  TSF_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/T_spline_fitting/data"
  TSF_SHARED_MESH_DIR="${TSF_SHARED_MESH_DIR}"
  TSF_CGAL_DATA_ARCHIVE="${TSF_CGAL_DATA_ARCHIVE}"
  TSF_BIN_DIR="${CMAKE_RUNTIME_OUTPUT_DIRECTORY}")

function(tsf_add_gtest name)
  cmake_parse_arguments(T "" "PREFIX" "SOURCES;LIBRARIES;LABELS;OPTIONS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE CGAL::T_spline_fitting GTest::gtest GTest::gtest_main ${T_LIBRARIES})
  target_compile_definitions(${name} PRIVATE ${TSF_TEST_DEFINITIONS})
  target_compile_options(${name} PRIVATE -Wall -Wextra ${T_OPTIONS})
  target_link_options(${name} PRIVATE ${T_OPTIONS})
  gtest_discover_tests(${name} TEST_PREFIX "${T_PREFIX}" DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${T_LABELS}" TIMEOUT 600)
endfunction()

file(GLOB TSF_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(src IN LISTS TSF_TEST_SOURCES)
  get_filename_component(name ${src} NAME_WE)
  if(name MATCHES "^test_occt_")
    # Read-back tests through OpenCASCADE: built only when it is installed.
    if(OpenCASCADE_FOUND)
      tsf_add_gtest(${name} SOURCES ${src} LABELS "occt"
        LIBRARIES TKSTEP TKIGES TKXSBase TKBRep TKTopAlgo TKGeomAlgo TKG3d TKG2d TKMath TKernel TKShHealing)
      target_include_directories(${name} SYSTEM PRIVATE ${OpenCASCADE_INCLUDE_DIR})
    endif()
  else()
    tsf_add_gtest(${name} SOURCES ${src} LABELS "unit")
  endif()
endforeach()

# The bad-input tests once more under AddressSanitizer and UndefinedBehaviorSanitizer.
if(TSF_WITH_SANITIZED_TESTS)
  tsf_add_gtest(test_bad_inputs_sanitized SOURCES test_bad_inputs.cpp LABELS "sanitize" PREFIX "sanitized."
    OPTIONS -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_compile_definitions(test_bad_inputs_sanitized PRIVATE TSF_SANITIZED_BUILD)
endif()

# The command-line tests run the freshly built programs.
foreach(t test_tspline_fit_cli test_bad_inputs test_occt_tspline_fit_cli test_cgal_datasets)
  if(TARGET ${t})
    add_dependencies(${t} tspline_fit)
  endif()
endforeach()
if(TARGET test_occt_tspline_fit_cli)
  add_dependencies(test_occt_tspline_fit_cli cad_check)
endif()
