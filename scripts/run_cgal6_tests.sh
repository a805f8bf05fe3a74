#!/usr/bin/env bash
# Builds the program and runs a subset of the tests against CGAL 6 (Debian 13 "trixie"'s
# libcgal-dev, 6.0.1 when written), with Debian 12's compiler, Boost (1.74; CGAL 6 needs 1.72),
# Eigen (3.4) and TBB. The package is fetched with `apt-get download` through a trixie source
# list of its own (the machine's apt sources are not changed) and unpacked with `dpkg -x` into
# the build directory, where CGAL_DIR points.
# The tests run are all but the quality and robustness suites (the slowest to build and run;
# they run the same stages on more inputs), plus the program's error cases and the
# install-and-consume test, to keep CI's time down. BUILD_DIR sets the build directory.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install_dependencies.sh
build=${BUILD_DIR:-build-cgal6}
mkdir -p "$build"
build=$(cd "$build" && pwd)
cgal_root="$build/cgal6"
cgal_dir="$cgal_root/usr/lib/x86_64-linux-gnu/cmake/CGAL"
if [ ! -f "$cgal_dir/CGALConfig.cmake" ]; then
  apt_dir="$build/apt"
  mkdir -p "$apt_dir/lists/partial" "$apt_dir/cache/archives/partial" "$apt_dir/download"
  echo "deb [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian trixie main" \
    > "$apt_dir/sources.list"
  apt_options=(-o Dir::Etc::SourceList="$apt_dir/sources.list" -o Dir::Etc::SourceParts=/dev/null
               -o Dir::State::Lists="$apt_dir/lists" -o Dir::Cache="$apt_dir/cache"
               -o Dir::State::Status=/dev/null -o APT::Sandbox::User=root)
  apt-get "${apt_options[@]}" update -qq
  (cd "$apt_dir/download" && apt-get "${apt_options[@]}" download libcgal-dev)
  rm -rf "$cgal_root"
  dpkg -x "$apt_dir"/download/libcgal-dev_*.deb "$cgal_root"
fi
cmake -S . -B "$build" -DCMAKE_BUILD_TYPE=Release -DCGAL_DIR="$cgal_dir" \
      -DPSS_BUILD_BENCHMARKS=OFF -DPSS_BUILD_DOC=OFF
tests="test_front_stages test_clustering test_skeleton_graph test_io test_pipeline"
cmake --build "$build" --target skeletonize_point_set $tests -j"$(nproc)"
# the headers are CGAL 6's, not the machine's CGAL 5.5
version=$("$build"/examples/Point_set_skeletonization/skeletonize_point_set --version)
echo "$version"
case "$version" in
  *"built with CGAL 6."*) ;;
  *) echo "error: not built with CGAL 6" >&2; exit 1 ;;
esac
cd "$build"
ctest --output-on-failure -j"$(nproc)" -R "^(${tests// /|}):|^program_bad_inputs$|^package_install_and_consume$"
