#!/bin/sh
# Makes the figures of the user manual with the package's own program.
#
# Usage: doc/Point_set_skeletonization/make_figures.sh [MODELS]
#
# Runs `skeletonize_point_set --svg` on the bundled examples/Point_set_skeletonization/data/*.xyz
# and on a few models of the folder MODELS (default: the models bundled with the tests,
# test/Point_set_skeletonization/data; meshes are read as their vertices; the scans of trees
# and plants are looked for in its subfolder raw/), then converts each SVG to a PNG in
# doc/Point_set_skeletonization/fig/ with rsvg-convert (Debian package librsvg2-bin).
# The program is $SKELETONIZE_POINT_SET if set, otherwise the first one found in build/,
# build-*/ or the current directory's build tree. Models missing from MODELS are skipped.
# For every run it prints the number of points, the total time and the size of the skeleton.
set -eu

here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
models=${1:-$root/test/Point_set_skeletonization/data}
if [ -d "$models" ]; then models=$(cd "$models" && pwd); else echo "warning: no model folder $models"; fi
fig="$here/fig"
data="$root/examples/Point_set_skeletonization/data"

program=${SKELETONIZE_POINT_SET:-}
if [ -z "$program" ]; then
  for candidate in "$root"/build/examples/Point_set_skeletonization/skeletonize_point_set \
                   "$root"/build*/examples/Point_set_skeletonization/skeletonize_point_set \
                   "$PWD"/examples/Point_set_skeletonization/skeletonize_point_set; do
    if [ -x "$candidate" ]; then program=$candidate; break; fi
  done
fi
if [ -z "$program" ] || [ ! -x "$program" ]; then
  echo "error: skeletonize_point_set not found; build it (cmake --build build --target skeletonize_point_set)" >&2
  echo "       or set SKELETONIZE_POINT_SET to its path" >&2
  exit 1
fi
command -v rsvg-convert >/dev/null 2>&1 || { echo "error: rsvg-convert not found (apt-get install librsvg2-bin)" >&2; exit 1; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
mkdir -p "$fig"
echo "program: $program"

# figure NAME INPUT [OPTIONS...]: skeletonizes INPUT and writes fig/NAME.png
figure() {
  name=$1; input=$2; shift 2
  if [ ! -f "$input" ]; then echo "skipping $name: $input not found"; return 0; fi
  echo "== $name: $input $*"
  if "$program" "$input" "$@" -o "$work/$name.ply" --svg "$work/$name.svg" > "$work/$name.log" 2>&1; then
    grep -E "^read |^  total |^skeleton: |^warning" "$work/$name.log" | sed 's/^ */   /'
    rsvg-convert --format=png --output="$fig/$name.png" "$work/$name.svg"
    # keep each picture under about 300 KB: dense clouds give many dots
    if [ "$(wc -c < "$fig/$name.png")" -gt 300000 ]; then
      rsvg-convert --format=png --zoom=0.8 --output="$fig/$name.png" "$work/$name.svg"
    fi
    echo "   fig/$name.png ($(wc -c < "$fig/$name.png") bytes)"
  else
    sed 's/^/   /' "$work/$name.log"
    echo "   failed: no figure"
  fi
}

# The bundled point clouds.
figure hand   "$data/hand.xyz"
figure tripod "$data/tripod.xyz"
figure torus  "$data/torus.xyz"
# The same tripod with every literal rule of the paper (Parameters::paper_mode()).
figure tripod_paper_mode "$data/tripod.xyz" --paper-mode

# Models of CGAL's data set: mesh vertices, a scan with normals, missing data.
figure elephant            "$models/elephant.off"
figure elephant_with_holes "$models/elephant-with-holes.off"
figure man                 "$models/man.off"
figure eight               "$models/eight.off"
figure kitten              "$models/kitten.xyz"
# Raw scans with thin parts, skeletonized from level sets.
figure tree_lille_2        "$models/raw/tree_lille_2.xyz"
figure corn_plant          "$models/raw/corn_plant.xyz"

# The picture of the package overview: the front view of the tripod (the first panel of
# the SVG, at x = y = 10 px, 320 x 344 px).
if [ -f "$work/tripod.svg" ]; then
  sed '2s/width="[^"]*" height="[^"]*" viewBox="[^"]*"/width="200" height="215" viewBox="10 10 320 344"/' \
    "$work/tripod.svg" > "$work/tripod_small.svg"
  rsvg-convert --format=png --output="$fig/tripod_small.png" "$work/tripod_small.svg"
  echo "== fig/tripod_small.png ($(wc -c < "$fig/tripod_small.png") bytes)"
fi
