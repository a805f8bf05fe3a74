# Catch2 tests, grouped into a few executables (CGAL headers are heavy to compile).
find_package(Catch2 2 REQUIRED)
include(Catch)

set(PSS_TESTS test_front_stages test_clustering test_skeleton_graph test_io test_pipeline test_quality test_robustness)

# One precompiled header for all of them: parsing the CGAL, Eigen and Catch2 headers takes
# about 17 s of each translation unit (g++ -O3).
option(PSS_PRECOMPILED_HEADERS "Build the tests with one shared precompiled header" ON)
foreach(name ${PSS_TESTS})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE Point_set_skeletonization Catch2::Catch2WithMain)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  target_compile_definitions(${name} PRIVATE PSS_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
    PSS_EXAMPLE_DATA_DIR="${PROJECT_SOURCE_DIR}/examples/Point_set_skeletonization/data")
  if(PSS_PRECOMPILED_HEADERS)
    list(GET PSS_TESTS 0 first)
    if(name STREQUAL first)
      target_precompile_headers(${name} PRIVATE
        <CGAL/Exact_predicates_inexact_constructions_kernel.h> <CGAL/Point_set_3.h> <CGAL/Point_set_3/IO.h>
        <CGAL/Hybrid_feature_point_skeletonization.h> <CGAL/Point_set_skeletonization/IO/write_skeleton.h>
        <catch2/catch.hpp>)
    else()
      target_precompile_headers(${name} REUSE_FROM ${first})
    endif()
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}: ")
endforeach()
# every test executable and the program, without the examples (scripts/run_sanitizer_tests.sh)
add_custom_target(pss_tests)
add_dependencies(pss_tests ${PSS_TESTS})
if(TARGET skeletonize_point_set)
  add_dependencies(pss_tests skeletonize_point_set)
endif()

# The program: bad inputs give a message and a non-zero exit, never a crash or an output file.
if(TARGET skeletonize_point_set)
  add_test(NAME program_bad_inputs
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:skeletonize_point_set>
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/program_errors
                   -DSAMPLE=${PROJECT_SOURCE_DIR}/examples/Point_set_skeletonization/data/tripod.xyz
                   -DNONFINITE_BINARY=${CMAKE_CURRENT_SOURCE_DIR}/data/nonfinite_binary.ply
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/program_errors.cmake)
endif()

# The installed package works for a user: install into a temporary prefix, then build and run
# a project that finds it with find_package(Point_set_skeletonization CONFIG REQUIRED).
if(PSS_INSTALL)
  add_test(NAME package_install_and_consume
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
                   -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DVERSION=${PROJECT_VERSION} -DCXX=${CMAKE_CXX_COMPILER}
                   -DCGAL_DIR=${CGAL_DIR}
                   -DSAMPLE=${PROJECT_SOURCE_DIR}/examples/Point_set_skeletonization/data/tripod.xyz
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_consume.cmake)
endif()

# As a subproject (add_subdirectory), the package gives its library target only.
add_test(NAME package_as_subproject
         COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/subproject -B ${CMAKE_CURRENT_BINARY_DIR}/subproject
                 -DPSS_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCGAL_DIR=${CGAL_DIR} -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -DCMAKE_DISABLE_FIND_PACKAGE_Catch2=ON -DCMAKE_DISABLE_FIND_PACKAGE_Doxygen=ON)
