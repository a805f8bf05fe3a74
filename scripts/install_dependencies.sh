#!/usr/bin/env bash
# Installs the Debian 12 packages the project needs (as root, or through sudo).
set -euo pipefail
packages=(cmake g++ make libcgal-dev libeigen3-dev libspectra-dev catch2 libboost-graph-dev
          libboost-program-options-dev libtbb-dev libgmp-dev libmpfr-dev librsvg2-bin doxygen
          clang libclang-rt-14-dev pybind11-dev python3-dev python3-numpy python3-pytest)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "installing: ${missing[*]}"
if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
