#!/usr/bin/env bash
# The stages depend forward only: each folder of src/ includes only its own headers and those
# of the libraries it may use. The director and the panels stage reach the renderer only
# through artifacts/view_renderer.h, so render is not theirs to include.
#   check_layering.sh SOURCE_DIR
set -euo pipefail
cd "$1/src"
declare -A allowed=(
  [core]="core"
  [artifacts]="core artifacts"
  [log]="core log"
  [world]="core artifacts log world"
  [render]="core artifacts log world render"
  [sim]="core artifacts log world sim"
  [importer]="core artifacts log world sim importer"
  [scener]="core log scener"
  [director]="core artifacts log world scener director"
  [stylize]="core artifacts stylize"
  [lettering]="core artifacts lettering"
  [panels]="core artifacts log director stylize lettering panels"
  [layout]="core artifacts layout"
  [publish]="core artifacts layout publish"
  [pipeline]="core artifacts log world render sim scener director stylize lettering panels layout publish pipeline"
  [batch]="core artifacts render publish pipeline batch"
  [cli]="core artifacts log world render sim importer scener director stylize lettering panels layout publish pipeline batch cli"
)
status=0
for dir in */; do
  module=${dir%/}
  if [ -z "${allowed[$module]+set}" ]; then
    echo "src/$module: a folder the layering does not know; add it to $0" >&2
    status=1
    continue
  fi
  while IFS=: read -r file line include; do
    [[ $include =~ ^#include\ \"([a-z_]+)/ ]] || continue
    used=${BASH_REMATCH[1]}
    if [[ " ${allowed[$module]} " != *" $used "* ]]; then
      echo "src/$file:$line: $module includes $used (${include#\#include }), a stage it may not use" >&2
      status=1
    fi
  done < <(grep -n '^#include "[a-z_]*/' "$module"/*.h "$module"/*.cpp)
done
[ $status -eq 0 ] && echo "every stage includes only the stages before it"
exit $status
