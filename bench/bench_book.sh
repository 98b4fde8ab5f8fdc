#!/bin/bash
# The whole book: the demo's wall time and peak memory on one and two cores, each stage of one
# book on its own, how the cost grows with the session's length, and a one-hour session.
# Usage: bench/bench_book.sh [PROGRAM]   (default: build/gamecomic). Prints figures only.
set -euo pipefail
program=${1:-build/gamecomic}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export XDG_CACHE_HOME=$work/cache  # no interaction script from an earlier run

# measure LABEL COMMAND...: wall seconds and peak resident memory of one command.
measure() {
  local label=$1
  shift
  /usr/bin/time -f "%e %M" -o "$work/time" "$@" > /dev/null 2> "$work/stderr" || {
    cat "$work/stderr" >&2
    return 1
  }
  local wall kilobytes
  read -r wall kilobytes < "$work/time"
  printf '%-44s %8.2f s %8d MB\n' "$label" "$wall" $((kilobytes / 1024))
}

echo "== the demo (2 players, MAP01, 160 s, 8 books in every format)"
measure "demo, --jobs 2" "$program" demo --jobs 2 -o "$work/demo2"
measure "demo, --jobs 1 (taskset to one core)" taskset -c 0 "$program" demo --jobs 1 -o "$work/demo1"
if diff -rq "$work/demo1" "$work/demo2" > "$work/jobs.diff"; then
  echo "the same bytes with 1 and 2 jobs (every file of the demo)"
else
  echo "1 and 2 jobs give different files:" >&2
  cat "$work/jobs.diff" >&2
  exit 1
fi

echo "== each stage of one book (green, level 2) of the demo's session"
log=$work/demo2/session.xml
measure "scene" "$program" scene "$log" --pov green --no-cache -o "$work/scened.xml"
measure "direct (cameras solved)" "$program" direct "$work/scened.xml" --lod 2 -o "$work/directing.xml"
measure "render (render, stylize, letter)" "$program" render "$work/directing.xml" -o "$work/panels"
measure "layout" "$program" layout "$work/panels/panels.xml" -o "$work/book.xml"
measure "publish (pdf, svg, png, html, cbz)" "$program" publish "$work/book.xml" -o "$work/published"

# A deathmatch keeps happening for as long as it lasts (MAP01's monsters are mostly dead after a
# minute), so twice the session is about twice the story.
echo "== length: a four-player deathmatch of 160 s and of 320 s, green's books at all four levels"
for seconds in 160 320; do
  "$program" simulate --map MAP01 --mode deathmatch --no-monsters --players green,blue,brown,red \
    --seconds "$seconds" --seed 2026 -o "$work/s$seconds.xml"
  printf '%-44s %8d KB\n' "log of $seconds s" $(($(stat -c %s "$work/s$seconds.xml") / 1024))
  measure "book green, $seconds s" "$program" book "$work/s$seconds.xml" --pov green -o "$work/b$seconds"
  frames=$(cat "$work"/b"$seconds"/stages/green-lod*/directing.xml | grep -c "<frame ")
  printf '%-44s %8d\n' "frames, all four levels" "$frames"
done

echo "== one hour (126,000 ticks), four players, every monster of MAP01"
measure "simulate 3600 s" "$program" simulate --map MAP01 --players green,blue,brown,red --seconds 3600 \
  --seed 9 -o "$work/hour.xml"
printf '%-44s %8d KB\n' "log of one hour" $(($(stat -c %s "$work/hour.xml") / 1024))
measure "validate" "$program" validate "$work/hour.xml"
measure "book green, level 1" "$program" book "$work/hour.xml" --pov green --lod 1 -o "$work/hour-book"
