#!/bin/sh
# Copies the build tree's fresh generation of the bundled models (models/*.yaml and the test trees
# of tests/data/models/generated/, and their variants) over the committed copies: generator/update_generated.sh BUILD.
# Other generated code in the build tree (the benchmarks' chains) is not golden and is left out.
set -eu
build=${1:?usage: generator/update_generated.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/.." && pwd)
# <model>_walk_loop: a test tree under another name, its column walk as a loop (the list is
# generator/generated.cmake's; the build tree has what it made).
names=$(for model in "$root"/models/*.yaml "$root"/tests/data/models/generated/*.yaml; do basename "$model" .yaml; done)
variants=$(cd "$build/generated" && ls -d *_walk_loop)
for name in $names $variants; do
  d="$build/generated/$name"
  [ -d "$d" ] || { echo "update_generated: $d missing (build the tree first)" >&2; exit 1; }
  mkdir -p "$root/generated/$name"
  cp "$d"/*.hpp "$d"/*.cpp "$root/generated/$name/"
  echo "updated generated/$name"
done
