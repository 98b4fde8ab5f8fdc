#!/usr/bin/env bash
# A package maintainer's first test: install into a prefix, move the prefix elsewhere, and make a
# book with the moved program from another directory, with no hint where its data is.
#   install_test.sh CMAKE BUILD_DIR SCRATCH_DIR LOG
set -euo pipefail
cmake=$1 build=$2 scratch=$3 log=$4
rm -rf "$scratch"
mkdir -p "$scratch/elsewhere"
"$cmake" --install "$build" --prefix "$scratch/prefix" > "$scratch/install.log"
mv "$scratch/prefix" "$scratch/moved"
program=$scratch/moved/bin/gamecomic
for file in "$program" "$scratch/moved/share/gamecomic/styles/classic.toml" \
    "$scratch/moved/share/gamecomic/templates/html/reader.mustache" \
    "$scratch/moved/share/gamecomic/samples/scenarios/demo.toml"; do
  [ -e "$file" ] || { echo "not installed: $file" >&2; exit 1; }
done
# The Doom engine that `gamecomic import` runs goes beside it, when the build made one.
if [ -x "$build/libexec/gamecomic-doom" ] && [ ! -x "$scratch/moved/libexec/gamecomic-doom" ]; then
  echo "not installed: $scratch/moved/libexec/gamecomic-doom" >&2
  exit 1
fi
cd "$scratch/elsewhere"
env -u GAMECOMIC_DATA_DIR "$program" book "$log" --pov green --lod 1 --formats pdf,html \
  --style-sheet manga -o books
for file in books/green-lod1/green-lod1.pdf books/index.html; do
  [ -s "$file" ] || { echo "not made: $file" >&2; exit 1; }
done
echo "a book made by the moved install in $scratch/elsewhere"
