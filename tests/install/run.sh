#!/usr/bin/env bash
# Installs a built seastrip into a temporary prefix and builds and runs tests/install/consumer.cpp
# against it twice: with CMake (find_package(seastrip) -> seastrip::seastrip) and with pkg-config.
# Usage: tests/install/run.sh [BUILD_DIR]   (default build/release; run from anywhere)
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
build=$(cd "${1:-$root/build/release}" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > "$work/install.log"
test -x "$work/prefix/bin/seastrip" || { echo "install: no program in $work/prefix/bin"; exit 1; }
"$work/prefix/bin/seastrip" --version
echo "== CMake consumer"
cmake -S "$here" -B "$work/consumer" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > "$work/configure.log"
cmake --build "$work/consumer" -j 2 > "$work/build.log" || { cat "$work/build.log"; exit 1; }
"$work/consumer/consumer"
echo "== pkg-config consumer"
pc=$(find "$work/prefix" -name seastrip.pc)
export PKG_CONFIG_PATH="$(dirname "$pc")${PKG_CONFIG_PATH:+:$PKG_CONFIG_PATH}"
# shellcheck disable=SC2046
g++ -O2 -o "$work/consumer_pc" "$here/consumer.cpp" $(pkg-config --cflags --libs seastrip)
"$work/consumer_pc"
if [ -n "${SEASTRIP_PYTHON:-}" ]; then
  echo "== Python package"
  module=$(find "$work/prefix" -name '_seastrip*.so' | head -1)
  [ -n "$module" ] || { echo "install: no Python module under $work/prefix"; exit 1; }
  (cd "$work" && PYTHONPATH="$(dirname "$(dirname "$module")")" "$SEASTRIP_PYTHON" -c "import seastrip; print('seastrip', seastrip.__version__, 'from', seastrip.__file__)")
fi
