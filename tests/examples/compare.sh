#!/usr/bin/env bash
# The C++ examples of the scenario API (examples/library) against the command line on the same
# cases: every output file must be the same. CSV files are compared byte for byte; netCDF files
# by their full dump at 17 significant digits (ncdump -p 9,17, exact for doubles), leaving out
# only the attributes that name the input files (case, section, history), which differ by design
# (a case file path for the command, a description for the program).
# Usage: tests/examples/compare.sh BUILD_DIR [NAME ...]   (names: hydro2d motions2d simulate2d
# hydrostatics rao sea simulate; default all)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
shift
names=("$@")
[ ${#names[@]} -eq 0 ] && names=(hydro2d motions2d simulate2d hydrostatics rao sea simulate)
command -v ncdump > /dev/null || { echo "compare.sh needs ncdump (Debian package netcdf-bin)"; exit 1; }
seastrip="$build/apps/seastrip"
examples="$root/examples"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

command_line() {  # the command-line run of each example, into $1
  local out=$1
  case $2 in
    hydro2d) "$seastrip" hydro2d --case "$examples/hydro2d/midship.toml" --quiet --out "$out/midship.csv" --out "$out/midship.nc" ;;
    motions2d) "$seastrip" motions2d "$examples/triangle-cylinder/triangle.toml" --quiet --out "$out/triangle_rao.csv" --out "$out/triangle_rao.nc" ;;
    simulate2d) "$seastrip" simulate2d "$examples/triangle-cylinder/simulate.toml" --quiet --out "$out/triangle_ts.csv" --out "$out/triangle_ts.nc" ;;
    hydrostatics) "$seastrip" hydrostatics "$examples/wigley-iii/wigley3.toml" --heel 0:40:9 --quiet --out "$out/gz_wigley3.csv" ;;
    rao) "$seastrip" rao "$examples/s175/s175.toml" --quiet --out "$out/s175_rao.csv" --out "$out/s175_rao.nc" ;;
    sea) "$seastrip" sea "$examples/s175/s175.toml" --quiet --out "$out/sea_s175.csv" ;;
    simulate) "$seastrip" simulate --quiet --out "$out/ts_main.csv" --out "$out/ts_main.nc" ;;
  esac
}

library() {  # the C++ example of each, into $1
  local out=$1 program="$build/examples/library/example_$2"
  case $2 in
    motions2d|simulate2d|hydrostatics) "$program" "$out" ;;
    *) "$program" "$examples" "$out" ;;
  esac
}

dump() {  # the two dumps of a comparison run at once: one temporary file each
  local text
  text=$(mktemp -p "$work")
  ncdump -p 9,17 "$1" > "$text" || { echo "ncdump failed on $1" >&2; echo "unreadable"; return 1; }
  grep -v -E '^netcdf |:(case|section|history) = ' "$text"
}

failed=0
for name in "${names[@]}"; do
  mkdir -p "$work/$name/cli" "$work/$name/library"
  command_line "$work/$name/cli" "$name" > "$work/$name/cli.log" 2>&1 || { echo "$name: the command failed"; cat "$work/$name/cli.log"; exit 1; }
  library "$work/$name/library" "$name" > "$work/$name/library.log" 2>&1 || { echo "$name: the example failed"; cat "$work/$name/library.log"; exit 1; }
  count=0
  for file in "$work/$name/cli"/*; do
    base=$(basename "$file")
    other="$work/$name/library/$base"
    count=$((count + 1))
    if [ ! -f "$other" ]; then
      echo "$name: the example wrote no $base"; failed=1
    elif [[ $base == *.nc ]]; then
      diff <(dump "$file") <(dump "$other") > "$work/diff" || { echo "$name: $base differs:"; head -20 "$work/diff"; failed=1; }
    else
      cmp -s "$file" "$other" || { echo "$name: $base differs:"; diff "$file" "$other" | head -10; failed=1; }
    fi
  done
  echo "$name: $count files compared"
done
exit $failed
