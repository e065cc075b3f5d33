#!/usr/bin/env bash
# Parallel efficiency of `seastrip sweep` over MPI ranks: the Wigley III frequency-domain sweep of
# tests/sweep/run.sh widened to 7 headings x 3 speeds (12 work units, 126 cases), end to end
# (set-up included) with 1 rank and with N ranks (default 2), the tables compared byte for byte.
# Prints the cases per second and the efficiency t1 / (N tN). Needs an MPI build (seastrip
# --version says "with MPI") and mpirun.
# Usage: bench/sweep_scaling.sh [BUILD_DIR (default build/release)] [RANKS (default 2)]
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seastrip=$(cd "${1:-$root/build/release}" && pwd)/apps/seastrip
ranks=${2:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
printf 'hs,tz,count\n0.02,0.9,10\n0.02,1.2,20\n0.04,1.2,40\n0.04,1.5,15\n0.06,1.5,10\n0.06,1.8,5\n' > scatter.csv
{ cat "$root/tests/sweep/wigley3_base.toml"; cat <<'TOML'
[sweep]
scatter_file = "scatter.csv"
headings_deg = [180.0, 150.0, 120.0, 90.0, 60.0, 30.0, 0.0]
froude_numbers = [0.1, 0.2, 0.3]
TOML
} > fd.toml
run() {  # run RANKS DIR: seconds
  local start end
  start=$(date +%s.%N)
  mpirun --allow-run-as-root --oversubscribe -np "$1" "$seastrip" sweep fd.toml --out "$2" --quiet
  end=$(date +%s.%N)
  python3 -c "print($end - $start)"
}
t1=$(run 1 one)
tn=$(run "$ranks" many)
cmp one/cases.csv many/cases.csv
cases=$(grep -c '^[0-9]' one/cases.csv)
python3 - "$t1" "$tn" "$ranks" <<PY
import sys
t1, tn, n = float(sys.argv[1]), float(sys.argv[2]), int(sys.argv[3])
print(f"1 rank: {t1:.2f} s ({126 / t1:.2f} cases/s); {n} ranks: {tn:.2f} s ({126 / tn:.2f} cases/s); "
      f"speed-up {t1 / tn:.2f}, parallel efficiency {100 * t1 / (n * tn):.0f} %; tables identical")
PY
