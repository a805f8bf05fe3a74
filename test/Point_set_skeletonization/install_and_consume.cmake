# Installs the package's development files into a fresh prefix, then configures, builds and
# runs the consumer project against it with find_package(Point_set_skeletonization CONFIG).
# Also checks that package_info gives the same version as the CMake project (version.h), and
# that the traces of CGAL_POINT_SET_SKELETONIZATION_VERBOSE compile and write.
# Usage: cmake -DBUILD_DIR=... -DWORK_DIR=... -DSOURCE_DIR=... -DVERSION=... -DSAMPLE=...
#              -DCXX=... -DCGAL_DIR=... -P install_and_consume.cmake
file(READ "${SOURCE_DIR}/package_info/Point_set_skeletonization/version" info_version)
string(STRIP "${info_version}" info_version)
if(NOT info_version STREQUAL VERSION)
  message(FATAL_ERROR "package_info says ${info_version}, version.h (the CMake project) ${VERSION}")
endif()

file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${what}:\n${out}${err}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
  set(run_error "${err}" PARENT_SCOPE)
endfunction()
run("install" "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}" --component Development)
foreach(file include/CGAL/extract_hybrid_feature_point_skeleton.h include/CGAL/Point_set_skeletonization/version.h
             share/cmake/Point_set_skeletonization/Point_set_skeletonizationConfig.cmake
             share/cmake/Point_set_skeletonization/Point_set_skeletonizationConfigVersion.cmake)
  if(NOT EXISTS "${prefix}/${file}")
    message(FATAL_ERROR "not installed: ${file}")
  endif()
endforeach()
run("configure" "${CMAKE_COMMAND}" -S "${SOURCE_DIR}/test/Point_set_skeletonization/consumer" -B "${WORK_DIR}/build"
    -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_PREFIX_PATH=${prefix}
    -DCGAL_DIR=${CGAL_DIR} -DEXPECTED_PREFIX=${prefix})
run("build" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("run" "${WORK_DIR}/build/consumer" "${SAMPLE}")
# the consumer is built with CGAL_POINT_SET_SKELETONIZATION_VERBOSE: the traces compile and
# report, among others, what loop forming made of its candidates
if(NOT run_error MATCHES "\\[pss\\] loop forming: ")
  message(FATAL_ERROR "no loop forming trace from the consumer built with CGAL_POINT_SET_SKELETONIZATION_VERBOSE")
endif()
