#!/bin/bash
# Every map of both Freedoom WADs made into a book: a 60 s cooperative session of Green and Blue
# (seed 1) simulated on each map, then `book --lod 2`. Prints, for each map, whether its book was
# made and how long it took, then the maps that failed with their message. Not part of the test
# suite (it takes about an hour on two cores); exits 1 when any map fails.
# Usage: bench/bench_every_map.sh [PROGRAM [MAP...]]   (default: build/gamecomic, all 68 maps;
#        MAP as freedoom2:MAP13). BOOK_FORMATS=pdf limits the formats published.
set -uo pipefail
program=${1:-build/gamecomic}
shift || true
wads=${FREEDOOM_DIR:-/usr/share/games/doom}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME=$work/cache  # no interaction script from an earlier run

# Every map as WAD:MAP, Phase 1's episodes then Phase 2's levels.
every_map() {
  local episode level
  for episode in 1 2 3 4; do
    for level in 1 2 3 4 5 6 7 8 9; do echo "freedoom1:E${episode}M${level}"; done
  done
  for level in $(seq -w 1 32); do echo "freedoom2:MAP${level}"; done
}

maps=("$@")
[ ${#maps[@]} -eq 0 ] && mapfile -t maps < <(every_map)
formats=()
[ -n "${BOOK_FORMATS:-}" ] && formats=(--formats "$BOOK_FORMATS")

made=0
failed=()
start=$SECONDS
for entry in "${maps[@]}"; do
  wad=${entry%%:*}
  map=${entry#*:}
  dir=$work/$wad-$map
  mkdir -p "$dir"
  began=$SECONDS
  if "$program" simulate --wad "$wads/$wad.wad" --map "$map" --seconds 60 --seed 1 \
    -o "$dir/s.xml" > /dev/null 2> "$dir/stderr" &&
    "$program" book "$dir/s.xml" --wad "$wads/$wad.wad" --lod 2 "${formats[@]}" -o "$dir/out" \
      > /dev/null 2> "$dir/stderr"; then
    status=made
    made=$((made + 1))
  else
    status="failed (exit $?)"
    failed+=("$entry: $(grep -v '^\s*$' "$dir/stderr" | tail -1)")
  fi
  printf '%-18s %-16s %6d s\n' "$entry" "$status" $((SECONDS - began))
  rm -rf "$dir/out"
done
printf '%d of %d maps made their book in %d s\n' "$made" "${#maps[@]}" $((SECONDS - start))
for failure in "${failed[@]}"; do echo "  $failure"; done
[ ${#failed[@]} -eq 0 ]
