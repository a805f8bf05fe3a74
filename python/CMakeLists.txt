# The Python module point_set_skeletonization (pybind11), built when Python 3 with its
# development files and pybind11 are found.
find_package(Python3 3.7 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "Point_set_skeletonization: Python 3 development files or pybind11 not found, no Python module")
  return()
endif()
message(STATUS "Point_set_skeletonization: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")

# NO_EXTRAS: no link-time optimisation, which gains nothing on one translation unit and makes
# the link take minutes.
pybind11_add_module(point_set_skeletonization NO_EXTRAS point_set_skeletonization.cpp)
target_link_libraries(point_set_skeletonization PRIVATE Point_set_skeletonization)

# Installed into the interpreter's site directory under the install prefix when it has one
# (/usr/local/lib/python3.X/dist-packages on Debian), else into lib/python3.X/site-packages.
execute_process(
  COMMAND ${Python3_EXECUTABLE} -c
"import os, site, sys, sysconfig
prefix = os.path.abspath(sys.argv[1])
inside = [d for d in site.getsitepackages() if os.path.commonpath([os.path.abspath(d), prefix]) == prefix]
scheme = 'nt' if os.name == 'nt' else 'posix_prefix'
print(os.path.relpath(inside[0] if inside else sysconfig.get_path('platlib', scheme, {'base': prefix, 'platbase': prefix}), prefix))"
          ${CMAKE_INSTALL_PREFIX}
  OUTPUT_VARIABLE pss_python_site OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE pss_python_site_result)
if(NOT pss_python_site_result EQUAL 0 OR pss_python_site STREQUAL "")
  set(pss_python_site "lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/site-packages")
endif()
set(PSS_PYTHON_INSTALL_DIR "${pss_python_site}" CACHE STRING
    "Where the Python module is installed, relative to CMAKE_INSTALL_PREFIX")
if(PSS_INSTALL)
  install(TARGETS point_set_skeletonization LIBRARY DESTINATION "${PSS_PYTHON_INSTALL_DIR}" COMPONENT Python)
endif()

# The pytest suite, run on the built module (and on the program, to compare the two).
if(BUILD_TESTING)
  execute_process(COMMAND ${Python3_EXECUTABLE} -c "import numpy, pytest"
                  RESULT_VARIABLE pss_python_test_modules OUTPUT_QUIET ERROR_QUIET)
  if(NOT pss_python_test_modules EQUAL 0)
    message(WARNING "Point_set_skeletonization: ${Python3_EXECUTABLE} cannot import numpy and pytest: the Python "
                    "tests are not registered (install python3-numpy and python3-pytest, or choose the "
                    "interpreter with -DPython3_EXECUTABLE=...)")
    return()
  endif()
  set(pss_python_environment "PYTHONPATH=$<TARGET_FILE_DIR:point_set_skeletonization>" "PYTHONDONTWRITEBYTECODE=1")
  if(TARGET skeletonize_point_set)
    list(APPEND pss_python_environment "PSS_PROGRAM=$<TARGET_FILE:skeletonize_point_set>")
  endif()
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_module PROPERTIES ENVIRONMENT "${pss_python_environment}")
endif()
