#!/usr/bin/env bash
# Install, move, run: installs the build into a prefix, moves the prefix somewhere else, and
# from an unrelated working folder runs the moved programs: synth (its scene recipe read from
# the prefix's assets), bake, and one headless frame of the viewer (lavapipe will do). The
# programs must find everything from their own location and depend on no path of the build
# or source tree: no RPATH into them, no compiled-in assets path.
# Usage: install_relocated_test.sh CMAKE BUILD_DIR SOURCE_DIR WORK_DIR
set -euo pipefail
cmake=$1
build=$(cd "$2" && pwd)
source=$(cd "$3" && pwd)
work=$4

step() {
  local name=$1
  shift
  local status=0
  "$@" || status=$?
  if [ "$status" -ne 0 ]; then
    echo "install_relocated: $name failed (exit $status): $*" >&2
    exit 1
  fi
}

rm -rf "$work"
mkdir -p "$work/elsewhere"
step "install" "$cmake" --install "$build" --prefix "$work/a" >/dev/null
step "move" mv "$work/a" "$work/b"
bin=$work/b/bin

for program in tessera-bake tessera-view tessera-edit; do
  if readelf -d "$bin/$program" | grep -E 'RPATH|RUNPATH'; then
    echo "install_relocated: $program carries an RPATH" >&2
    exit 1
  fi
  if ldd "$bin/$program" | grep -F -e "$build" -e "$source"; then
    echo "install_relocated: $program loads a library from the build or source tree" >&2
    exit 1
  fi
  if grep -q -a -F "$source/assets" "$bin/$program"; then
    echo "install_relocated: $program has the source tree's assets path compiled in" >&2
    exit 1
  fi
done
test -f "$work/b/share/tessera/assets/scenes/street.json"
test -f "$work/b/share/doc/tessera/README.md"

cd "$work/elsewhere"
step "synth" "$bin/tessera-bake" -q synth --out capture --views 3 --test-views 1 --size 160x112 \
  --samples 1
step "bake" "$bin/tessera-bake" -q bake capture --out scene.tpk
first_view=$(ls capture/images | head -n 1)
step "view" "$bin/tessera-view" -q scene.tpk --headless --out frames --camera-of "$first_view"
if [ ! -s frames/frame_0000.png ]; then
  echo "install_relocated: the viewer wrote no frames/frame_0000.png" >&2
  ls -la frames >&2 || true
  exit 1
fi
# Where the build has the web player, the moved export-web finds it in the prefix.
if [ -f "$build/share/tessera/web/player/player.js" ]; then
  step "export-web" "$bin/tessera-bake" -q export-web scene.tpk --out site
  for file in index.html player/player.js player/shaders.js scene/head.bin scene/index.bin; do
    if [ ! -s "site/$file" ]; then
      echo "install_relocated: export-web wrote no site/$file" >&2
      exit 1
    fi
  done
fi
# Without its assets the program fails naming the path it looked at.
rm -rf "$work/b/share/tessera/assets"
if "$bin/tessera-bake" -q synth --out missing --views 2 --test-views 0 --size 64x48 2>error.txt; then
  echo "install_relocated: synth ran without its assets" >&2
  exit 1
fi
if ! grep -q -F "$work/b/share/tessera/assets/scenes/street.json" error.txt; then
  echo "install_relocated: the missing assets' error does not name where it looked:" >&2
  cat error.txt >&2
  exit 1
fi
echo "install_relocated: installed, moved to $work/b, and synth, bake and a frame ran from $PWD"
