#!/usr/bin/env bash
# How well the books tell their story on sessions of several maps: for each, a simulated
# session, its books at every level with --report --truth, and per book the figures the
# storytelling targets speak of (the README's "The report").
#   bench/bench_story.sh build/gamecomic [WORK_DIR]
set -euo pipefail
program=$(realpath "$1")
work=${2:-$(mktemp -d)}
mkdir -p "$work"
sessions=(
  "map01-coop:--map MAP01 --seconds 160 --seed 1"
  "map03-coop:--map MAP03 --seconds 160 --seed 2"
  "map11-dm:--map MAP11 --mode deathmatch --players green,blue,brown,red --no-monsters --seconds 120 --seed 1"
  "e1m1-coop:--wad /usr/share/games/doom/freedoom1.wad --map E1M1 --seconds 160 --seed 3"
)
printf '%-12s %-12s %6s %5s %6s %6s %6s %6s %6s %6s %6s %5s\n' session book frames pages \
  beats kills lines fpkill span next spk empty
for entry in "${sessions[@]}"; do
  name=${entry%%:*}
  read -r -a options <<< "${entry#*:}"
  dir=$work/$name
  mkdir -p "$dir"
  "$program" simulate "${options[@]}" --truth "$dir/truth.xml" -o "$dir/session.xml" > /dev/null
  players=$(grep -o '<entity id="[^"]*" class="player"' "$dir/session.xml" | cut -d'"' -f2 |
            head -2 | paste -sd,)
  wad=()
  [[ $name == e1m1* ]] && wad=(--wad /usr/share/games/doom/freedoom1.wad)
  "$program" book "$dir/session.xml" "${wad[@]}" --pov "$players" --formats pdf --report \
    --truth "$dir/truth.xml" -o "$dir/books" > /dev/null
  for report in "$dir"/books/*/report.json; do
    book=$(basename "$(dirname "$report")")
    figure() { grep -o "\"$1\": [^,}]*" "$report" | head -1 | sed 's/.*: //'; }
    kind() { grep -o "\"$1\": {\"beats\": [0-9]*, \"shown\": [0-9]*" "$report" |
             sed -E 's/.*beats": ([0-9]+), "shown": ([0-9]+)/\2\/\1/'; }
    printf '%-12s %-12s %6s %5s %6s %6s %6s %6s %6s %6s %6s %5s\n' "$name" "$book" \
      "$(figure frames)" "$(figure pages)" "$(figure shown)/$(figure beats)" "$(kind kill)" \
      "$(kind conversation)" "$(figure frames_per_shown_kill)" "$(figure span_covered_share)" \
      "$(figure shown_at_next_level_share || true)" "$(figure speaker_in_picture_share)" \
      "$(figure panels_with_no_entity)"
  done
done
