# libFuzzer target, built when PSS_BUILD_FUZZER is ON, with Clang only:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DPSS_BUILD_FUZZER=ON ...
# scripts/run_fuzzer.sh builds it (-O1 -g, without NDEBUG: CGAL's assertions and preconditions
# and Eigen's assertions on) and runs it on the seed corpus in corpus/.
set(PSS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_executable(fuzz_skeletonize fuzz_skeletonize.cpp)
target_link_libraries(fuzz_skeletonize PRIVATE Point_set_skeletonization ${PSS_FUZZ_FLAGS})
target_compile_options(fuzz_skeletonize PRIVATE ${PSS_FUZZ_FLAGS} -g)
