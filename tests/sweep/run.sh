#!/usr/bin/env bash
# `seastrip sweep` end to end on a small Wigley III case (ctest label "sweep"):
#  - one thread, two threads and (when built with MPI and mpirun is there) `mpirun -np 2` give
#    the same cases, long-term and operability tables byte for byte;
#  - a sweep killed (SIGKILL) after its first unit and restarted reuses the finished units and
#    gives the same tables;
#  - a time-domain sweep (two seeds) runs, reports Weibull and empirical long-term levels of the
#    positive and negative peaks, and reruns to the same table (the seeds follow from the keys).
# Usage: tests/sweep/run.sh SEASTRIP_BINARY
set -euo pipefail
seastrip=$1
here=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
cat > scatter.csv <<'CSV'
# a 3 x 3 scatter diagram (counts), Hs x Tz
hs,tz,count
0.02,0.9,10
0.02,1.2,20
0.04,1.2,40
0.04,1.5,15
0.06,1.5,10
0.06,1.8,5
CSV
cp "$here/wigley3_base.toml" base.toml
{ cat base.toml; cat <<'TOML'
[sweep]
scatter_file = "scatter.csv"
headings_deg = [180.0, 135.0, 90.0]
froude_numbers = [0.1, 0.2]
[[sweep.criteria]]
response = "roll"
statistic = "rms"
limit = 0.02
[[sweep.criteria]]
response = "bow_relative_motion"
statistic = "exceedance_probability"
threshold = 0.06
limit = 0.03
TOML
} > fd.toml
same() {  # same DIR_A DIR_B: the tables identical
  for f in cases.csv long_term.csv operability.csv mean_loads.csv expected_mean_loads.csv; do
    cmp "$1/$f" "$2/$f" || { echo "FAIL: $1/$f and $2/$f differ"; diff "$1/$f" "$2/$f" | head; exit 1; }
  done
}
"$seastrip" sweep fd.toml --out serial --threads 1 --quiet
"$seastrip" sweep fd.toml --out threads --threads 2 --quiet
same serial threads
echo "threads: same tables as serial"
if command -v mpirun >/dev/null && "$seastrip" --version | grep -q "MPI"; then
  mpirun --allow-run-as-root --oversubscribe -np 2 "$seastrip" sweep fd.toml --out mpi --quiet
  same serial mpi
  echo "mpirun -np 2: same tables as serial"
else
  echo "mpirun -np 2: skipped (no MPI build or no mpirun)"
fi
# Killed after its first finished unit, then restarted.
"$seastrip" sweep fd.toml --out restart --threads 1 --quiet &
pid=$!
for _ in $(seq 1 600); do
  [ -n "$(ls restart/cases 2>/dev/null)" ] && break
  sleep 0.05
done
kill -9 "$pid" 2>/dev/null || true
wait "$pid" 2>/dev/null || true
before=$(ls restart/cases | wc -l)
[ "$before" -ge 1 ] || { echo "FAIL: no unit finished before the kill"; exit 1; }
[ ! -e restart/cases.csv ] || { echo "FAIL: the killed run wrote its table"; exit 1; }
"$seastrip" sweep fd.toml --out restart --threads 1 > restart.log
grep -q "from restart" restart.log
reused=$(sed -n 's/.*computed, \([0-9]*\) from restart.*/\1/p' restart.log)
[ "$reused" -ge 1 ] || { echo "FAIL: the restart reused no unit"; cat restart.log; exit 1; }
same serial restart
echo "killed after $before unit(s), restarted reusing $reused: same tables as serial"
# A directory of another sweep is refused.
sed 's/limit = 0.02/limit = 0.03/' fd.toml > other.toml
if "$seastrip" sweep other.toml --out serial --quiet 2> other.err; then echo "FAIL: another sweep's directory was reused"; exit 1; fi
grep -q "belongs to another sweep" other.err
echo "another sweep's directory: refused"
# Time domain: linear, 2 seeds of 120 s, one cell, head seas.
cat > one.csv <<'CSV'
hs,tz,probability
0.04,1.2,1
CSV
{ cat base.toml; cat <<'TOML'
[sweep]
mode = "time-domain"
force_model = "linear"
scatter_file = "one.csv"
headings_deg = [180.0]
froude_numbers = [0.2]
seeds = 2
duration = 120.0
long_term = ["heave", "pitch"]
exceedance_probabilities = [1e-3]
return_periods_years = []
TOML
} > td.toml
"$seastrip" sweep td.toml --out td1 --quiet
"$seastrip" sweep td.toml --out td2 --threads 1 --quiet
cmp td1/cases.csv td2/cases.csv
cmp td1/long_term.csv td2/long_term.csv
for expected in "heave,m,positive,weibull" "heave,m,negative,empirical" "pitch,rad,positive,empirical"; do
  grep -q "^$expected" td1/long_term.csv || { echo "FAIL: no $expected row"; cat td1/long_term.csv; exit 1; }
done
[ "$(grep -c '^[0-9]' td1/cases.csv)" -ge 12 ] || { echo "FAIL: the time-domain table is short"; exit 1; }
echo "time domain: 2 seeds, Weibull and empirical levels, reproducible"
echo "sweep tests passed"
