#!/bin/sh
# Copies the build tree's fresh generation of the bundled models (models/*.yaml and the test trees
# of tests/data/models/generated/) over the committed copies: generator/update_generated.sh BUILD.
# Other generated code in the build tree (the benchmarks' chains) is not golden and is left out.
set -eu
build=${1:?usage: generator/update_generated.sh BUILD_DIR}
root=$(cd "$(dirname "$0")/.." && pwd)
for model in "$root"/models/*.yaml "$root"/tests/data/models/generated/*.yaml; do
  name=$(basename "$model" .yaml)
  d="$build/generated/$name"
  [ -d "$d" ] || { echo "update_generated: $d missing (build the tree first)" >&2; exit 1; }
  mkdir -p "$root/generated/$name"
  cp "$d"/*.hpp "$d"/*.cpp "$root/generated/$name/"
  echo "updated generated/$name"
done
