#!/usr/bin/env bash
# The runtime image (deploy/Containerfile) installs `./run.sh runtime-packages`: that list must
# hold the Debian package of every shared library the program links directly (libstdc++ and
# libc come with any Debian image).
#   runtime_packages_test.sh PROGRAM SOURCE_DIR
set -euo pipefail
program=$1
source_dir=$2
listed=" $("$source_dir/run.sh" runtime-packages) "
known=$(ldconfig -p)
status=0
for library in $(readelf -d "$program" | awk '/NEEDED/ {gsub(/[][]/, "", $5); print $5}'); do
  path=$(awk -v name="$library" '$1 == name {print $NF}' <<< "$known" | sed -n 1p)
  [ -n "$path" ] || continue
  package=$(dpkg -S "$(readlink -f "$path")" 2>/dev/null | sed -n 1p | cut -d: -f1 || true)
  case "$package" in "" | libc6 | libstdc++6 | libgcc-s1) continue ;; esac
  if [[ $listed != *" $package "* ]]; then
    echo "$library comes from $package, which run.sh's RUNTIME_PACKAGES does not list" >&2
    status=1
  fi
done
[ $status -eq 0 ] && echo "every library the program links is in the runtime package list"
exit $status
