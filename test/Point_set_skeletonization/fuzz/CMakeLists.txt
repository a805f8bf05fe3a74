# libFuzzer target (issue #8), built when PSS_BUILD_FUZZER is ON, with Clang only:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DPSS_BUILD_FUZZER=ON ...
# scripts/run_fuzzer.sh builds it (-O1 -g, without NDEBUG: CGAL preconditions and Eigen
# assertions on) and runs it on the seed corpus in corpus/.
set(PSS_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_executable(fuzz_skeletonize fuzz_skeletonize.cpp)
target_link_libraries(fuzz_skeletonize PRIVATE Point_set_skeletonization ${PSS_FUZZ_FLAGS})
target_compile_options(fuzz_skeletonize PRIVATE ${PSS_FUZZ_FLAGS} -g)
# Workarounds for known library bug 1 (see fuzz_skeletonize.cpp), to remove once it is fixed:
# -fno-sanitize=null for its null references (&v[0] and *begin() of an empty vector; a read
# through a null pointer is still caught by AddressSanitizer), and CGAL_NO_ASSERTIONS for its
# CGAL_assertion(!pts.empty()) in Kd_tree::build (CGAL's preconditions stay on).
option(PSS_FUZZ_KNOWN_BUG_WORKAROUNDS "Keep the fuzzer from stopping on the known library bugs" ON)
if(PSS_FUZZ_KNOWN_BUG_WORKAROUNDS)
  target_compile_options(fuzz_skeletonize PRIVATE -fno-sanitize=null)
  target_compile_definitions(fuzz_skeletonize PRIVATE CGAL_NO_ASSERTIONS)
else()
  target_compile_definitions(fuzz_skeletonize PRIVATE PSS_FUZZ_NO_KNOWN_BUG_WORKAROUNDS)
endif()
