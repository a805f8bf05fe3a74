# A parent project that adds the package with add_subdirectory() (test package_as_subproject):
# the package must give its library target and nothing else, and need neither Catch2 nor
# Doxygen (the test disables both).
cmake_minimum_required(VERSION 3.16...3.25)
project(Point_set_skeletonization_parent CXX)
set(CMAKE_BUILD_TYPE RelWithDebInfo)
include(CTest)
add_subdirectory("${PSS_SOURCE_DIR}" point_set_skeletonization)

if(NOT TARGET Point_set_skeletonization::Point_set_skeletonization)
  message(FATAL_ERROR "no target Point_set_skeletonization::Point_set_skeletonization")
endif()
foreach(target skeletonize_point_set simple_point_set_skeleton_example test_front_stages test_pipeline
               pss_tests bench_quality bench_performance doc)
  if(TARGET ${target})
    message(FATAL_ERROR "the subproject defines the target ${target}")
  endif()
endforeach()
if(NOT CMAKE_BUILD_TYPE STREQUAL "RelWithDebInfo")
  message(FATAL_ERROR "the subproject changed the build type to ${CMAKE_BUILD_TYPE}")
endif()
message(STATUS "the package as a subproject: its library target only")
