# A project that uses the installed package as a user would (see install_and_consume.cmake).
cmake_minimum_required(VERSION 3.16...3.25)
project(Point_set_skeletonization_consumer CXX)

find_package(Point_set_skeletonization CONFIG REQUIRED)

# the headers must come from the install, not from the source tree
get_target_property(includes Point_set_skeletonization::Point_set_skeletonization INTERFACE_INCLUDE_DIRECTORIES)
if(NOT includes MATCHES "^${EXPECTED_PREFIX}/include")
  message(FATAL_ERROR "the package's headers are not those of ${EXPECTED_PREFIX}: ${includes}")
endif()

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Point_set_skeletonization::Point_set_skeletonization)
target_compile_definitions(consumer PRIVATE
  CMAKE_PACKAGE_VERSION="${Point_set_skeletonization_VERSION}" CGAL_POINT_SET_SKELETONIZATION_VERBOSE)
