cmake_minimum_required(VERSION 3.16...3.25)

# The version lives in one place, the header that C++ users see.
file(STRINGS "${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL/Point_set_skeletonization/version.h" PSS_VERSION_LINES
     REGEX "^#define POINT_SET_SKELETONIZATION_VERSION_(MAJOR|MINOR|PATCH) [0-9]+$")
foreach(part MAJOR MINOR PATCH)
  string(REGEX REPLACE ".*#define POINT_SET_SKELETONIZATION_VERSION_${part} ([0-9]+).*" "\\1" PSS_VERSION_${part} "${PSS_VERSION_LINES}")
endforeach()
project(Point_set_skeletonization
        VERSION ${PSS_VERSION_MAJOR}.${PSS_VERSION_MINOR}.${PSS_VERSION_PATCH}
        LANGUAGES CXX)

# Used through add_subdirectory(), the package gives its library target only: no tests,
# examples, benchmarks or documentation, and no change to the parent's build type.
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PSS_TOP_LEVEL ON)
else()
  set(PSS_TOP_LEVEL OFF)
endif()

if(PSS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
if(PSS_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  # CGAL's CMake declares BUILD_TESTING OFF when it is not yet defined: define it first.
  option(BUILD_TESTING "Build the tests" ON)
endif()

option(PSS_WITH_TBB "Use TBB for the parallel paths when it is found" ON)
option(PSS_BUILD_TESTS "Build the tests (with BUILD_TESTING)" ${PSS_TOP_LEVEL})
option(PSS_BUILD_EXAMPLES "Build the program and the examples" ${PSS_TOP_LEVEL})
option(PSS_BUILD_BENCHMARKS "Build the benchmarks" ${PSS_TOP_LEVEL})
option(PSS_BUILD_PYTHON "Build the Python module when Python 3 and pybind11 are found (not with PSS_SANITIZE)" ${PSS_TOP_LEVEL})
option(PSS_BUILD_DOC "Build the documentation (target doc) when Doxygen is found" ${PSS_TOP_LEVEL})
option(PSS_INSTALL "Install the headers, the program and the CMake package configuration" ${PSS_TOP_LEVEL})
option(PSS_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer (tests, examples)" OFF)
option(PSS_BUILD_FUZZER "Build the libFuzzer target fuzz_skeletonize (Clang only)" OFF)

# -fsanitize=... on every compile and link of this project (the library is header-only, so
# this covers it through the tests and examples). Use with RelWithDebInfo (or -O1) for
# readable stack traces; see scripts/run_sanitizer_tests.sh.
if(PSS_SANITIZE)
  set(PSS_SANITIZER_FLAGS "-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined")
  string(APPEND CMAKE_CXX_FLAGS " ${PSS_SANITIZER_FLAGS}")
  string(APPEND CMAKE_EXE_LINKER_FLAGS " ${PSS_SANITIZER_FLAGS}")
  string(APPEND CMAKE_SHARED_LINKER_FLAGS " ${PSS_SANITIZER_FLAGS}")
  message(STATUS "Point_set_skeletonization: sanitizers on (${PSS_SANITIZER_FLAGS})")
endif()

# What the headers need; cmake/Point_set_skeletonizationConfig.cmake.in finds the same.
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(Spectra 1.0 REQUIRED)
find_package(Boost 1.74 REQUIRED)
if(PSS_WITH_TBB)
  find_package(TBB QUIET)
  include(CGAL_TBB_support)
endif()

add_library(Point_set_skeletonization INTERFACE)
add_library(Point_set_skeletonization::Point_set_skeletonization ALIAS Point_set_skeletonization)
target_include_directories(Point_set_skeletonization INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Point_set_skeletonization INTERFACE cxx_std_17)
target_link_libraries(Point_set_skeletonization INTERFACE
  CGAL::CGAL CGAL::Eigen3_support Spectra::Spectra Boost::boost)
if(TARGET CGAL::TBB_support)
  # not exported: the package configuration links TBB when the user's machine has it
  target_link_libraries(Point_set_skeletonization INTERFACE $<BUILD_INTERFACE:CGAL::TBB_support>)
  message(STATUS "Point_set_skeletonization: TBB found, parallel paths enabled")
else()
  message(STATUS "Point_set_skeletonization: TBB not found, sequential only")
endif()

if(PSS_INSTALL)
  include(GNUInstallDirs)
  include(CMakePackageConfigHelpers)
  set(PSS_CMAKE_INSTALL_DIR "${CMAKE_INSTALL_DATADIR}/cmake/Point_set_skeletonization")
  install(DIRECTORY include/CGAL DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}" COMPONENT Development)
  install(TARGETS Point_set_skeletonization EXPORT Point_set_skeletonizationTargets)
  install(EXPORT Point_set_skeletonizationTargets NAMESPACE Point_set_skeletonization::
          DESTINATION "${PSS_CMAKE_INSTALL_DIR}" COMPONENT Development)
  configure_package_config_file(cmake/Point_set_skeletonizationConfig.cmake.in
    "${PROJECT_BINARY_DIR}/Point_set_skeletonizationConfig.cmake"
    INSTALL_DESTINATION "${PSS_CMAKE_INSTALL_DIR}")
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/Point_set_skeletonizationConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES "${PROJECT_BINARY_DIR}/Point_set_skeletonizationConfig.cmake"
                "${PROJECT_BINARY_DIR}/Point_set_skeletonizationConfigVersion.cmake"
          DESTINATION "${PSS_CMAKE_INSTALL_DIR}" COMPONENT Development)
endif()

if(PSS_TOP_LEVEL)
  include(CTest)
endif()

if(PSS_BUILD_EXAMPLES)
  add_subdirectory(examples/Point_set_skeletonization)
endif()
if(PSS_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test/Point_set_skeletonization)
endif()
# An instrumented module would need the sanitizer runtimes preloaded into the interpreter.
if(PSS_BUILD_PYTHON AND NOT PSS_SANITIZE)
  add_subdirectory(python)
endif()
if(PSS_BUILD_FUZZER)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PSS_BUILD_FUZZER needs Clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_subdirectory(test/Point_set_skeletonization/fuzz)
endif()
if(PSS_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmark/Point_set_skeletonization/CMakeLists.txt)
  add_subdirectory(benchmark/Point_set_skeletonization)
endif()
if(PSS_BUILD_DOC)
  find_package(Doxygen OPTIONAL_COMPONENTS dot)
  if(DOXYGEN_FOUND)
    add_subdirectory(doc/Point_set_skeletonization)
  else()
    message(STATUS "Point_set_skeletonization: Doxygen not found, no doc target")
  endif()
endif()
