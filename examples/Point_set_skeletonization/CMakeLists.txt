# The command-line program and the examples.
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
add_executable(skeletonize_point_set skeletonize_point_set.cpp)
target_link_libraries(skeletonize_point_set PRIVATE Point_set_skeletonization Boost::program_options)
target_compile_definitions(skeletonize_point_set PRIVATE
  PSS_SAMPLE_FILE="${CMAKE_CURRENT_SOURCE_DIR}/data/ring_with_arms.xyz")
if(PSS_INSTALL)
  install(TARGETS skeletonize_point_set COMPONENT Program)
endif()

# The examples of the user manual; each is a ctest test (compilation_of__x, execution___of__x)
# run in the __exec_test_dir folder of this build directory with the arguments of x.cmd.
foreach(example simple_point_set_skeleton_example
                point_set_skeletonization_example
                skeleton_correspondence_example
                point_vector_skeleton_example)
  create_single_source_cgal_program("${example}.cpp")
  target_link_libraries(${example} PRIVATE Point_set_skeletonization)
endforeach()
