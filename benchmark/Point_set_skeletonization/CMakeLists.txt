# Benchmarks: plain executables, not ctest tests. See README.md in this folder.
add_executable(bench_performance bench_performance.cpp)
target_link_libraries(bench_performance PRIVATE Point_set_skeletonization)
# the default data folder is <repo>/test/Point_set_skeletonization/data
target_compile_definitions(bench_performance PRIVATE PSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the mesh sampler is test code
target_include_directories(bench_performance PRIVATE ${PROJECT_SOURCE_DIR}/test/Point_set_skeletonization/include)
# quality suite: ground-truth shapes, real models, comparison with Mean_curvature_flow_skeletonization
add_executable(bench_quality bench_quality.cpp)
target_link_libraries(bench_quality PRIVATE Point_set_skeletonization)
target_compile_definitions(bench_quality PRIVATE PSS_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# the ground-truth shapes, their measures and the mesh sampler are test code
target_include_directories(bench_quality PRIVATE ${PROJECT_SOURCE_DIR}/test/Point_set_skeletonization/include)
