#!/usr/bin/env bash
# Builds the Doom engine that `gamecomic import` plays demos in: Debian's chocolate-doom source
# package with our trace patch (gamecomic-trace.patch), headless, installed as
# BUILD/libexec/gamecomic-doom. The source comes from Debian's archive through a source list of
# our own under BUILD/engine (the machine's apt sources are not used or changed). A second run
# with the same patch neither fetches nor builds again.
#   engine/build.sh BUILD
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$1"
out=$(cd "$1" && pwd)
work=$out/engine
binary=$out/libexec/gamecomic-doom
package=chocolate-doom
version=3.0.1+really3.0.0+git1471-1  # Debian 12's; the patch is made against it

wanted=$(cat "$here/gamecomic-trace.patch" "$here/build.sh" | sha1sum | cut -c1-40)
if [ -x "$binary" ] && [ "$(cat "$work/built" 2>/dev/null)" = "$wanted" ]; then
  echo "engine: $binary is up to date"
  exit 0
fi

if ! ls "$work"/source/${package}_*.dsc > /dev/null 2>&1; then
  echo "engine: fetching Debian's $package $version source package"
  mkdir -p "$work/apt/lists/partial" "$work/apt/cache/archives/partial" "$work/source"
  echo "deb-src [signed-by=/usr/share/keyrings/debian-archive-keyring.gpg] http://deb.debian.org/debian bookworm main" \
    > "$work/apt/sources.list"
  apt_options=(-o "Dir::Etc::sourcelist=$work/apt/sources.list" -o "Dir::Etc::sourceparts=-"
               -o "Dir::State::Lists=$work/apt/lists" -o "Dir::Cache=$work/apt/cache"
               -o "APT::Sandbox::User=$(id -un)")
  apt-get -qq "${apt_options[@]}" update
  rm -rf "$work/source.partial" && mkdir -p "$work/source.partial"
  (cd "$work/source.partial" && apt-get -qq "${apt_options[@]}" source --download-only "$package=$version") || {
    echo "engine: cannot fetch $package $version from Debian's archive; if Debian has moved on to" \
      "another version, set it at the top of engine/build.sh and check that the patch applies" >&2
    exit 1
  }
  rm -rf "$work/source" && mv "$work/source.partial" "$work/source"
fi

echo "engine: patching and building $package (headless)"
rm -rf "$work/src" "$work/cmake"
dpkg-source --no-check --no-copy -x "$work"/source/${package}_*.dsc "$work/src" > /dev/null
patch -s -d "$work/src" -p1 < "$here/gamecomic-trace.patch"
cmake -S "$work/src" -B "$work/cmake" -DCMAKE_BUILD_TYPE=Release -DENABLE_SDL2_NET=OFF > "$work/cmake.log"
cmake --build "$work/cmake" --target chocolate-doom --parallel "$(nproc)" > "$work/build.log" 2>&1 ||
  { tail -30 "$work/build.log" >&2; exit 1; }
mkdir -p "$out/libexec"
install -m 755 "$work/cmake/src/chocolate-doom" "$binary.tmp"
mv "$binary.tmp" "$binary"
echo "$wanted" > "$work/built"
echo "engine: built $binary"
