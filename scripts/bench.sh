#!/usr/bin/env bash
# Builds the release preset and runs the Google Benchmark programs. Times are machine-dependent;
# compare runs by the ratios printed at the end, each against a baseline of the same program run:
# bench_bem2d against BM_ScaledE1 (one e^z E1(z)), bench_motions2d against
# BM_SectionFrequencyBaseline (one BEM frequency of the same section), bench_timedomain against
# BM_WettedSectionForces (one clipping + pressure integration of the section), bench_strip
# against BM_MidshipSectionFrequency (one 2D frequency of the S-175 midship section); the
# bench_strip end-to-end runs use all OpenMP threads (the issue-4 target is < 2 s on 2 cores);
# bench_ship_timedomain against BM_WettedHullForces/21 (non-linear forces of a 21-station Wigley),
# bench_memory against BM_KernelsSegmentBySegment (one section's K(t) by the per-segment formula;
# BM_KramersKronigPerFrequency is the baseline of BM_KramersKronigBatched).
# Usage: scripts/bench.sh [extra google-benchmark flags, e.g. --benchmark_filter=Section]
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset release >/dev/null
cmake --build --preset release --target bench_bem2d bench_motions2d bench_timedomain bench_strip bench_ship_timedomain bench_memory >/dev/null
for program in bench_bem2d:BM_ScaledE1 bench_motions2d:BM_SectionFrequencyBaseline \
               bench_timedomain:BM_WettedSectionForces bench_strip:BM_MidshipSectionFrequency \
               bench_ship_timedomain:BM_WettedHullForces/21 bench_memory:BM_KernelsSegmentBySegment; do
  name=${program%%:*}
  baseline=${program##*:}
  out=$(mktemp)
  # One thread (figures per core) except bench_strip, whose target is stated for 2 cores.
  threads=1
  if [ "$name" = bench_strip ]; then threads=${OMP_NUM_THREADS:-2}; fi
  OMP_NUM_THREADS=$threads "./build/release/bench/$name" --benchmark_format=json --benchmark_out="$out" \
    --benchmark_out_format=json --benchmark_repetitions=3 --benchmark_report_aggregates_only=true "$@" >/dev/null
  python3 - "$out" "$name" "$baseline" <<'PY'
import json, sys
data = json.load(open(sys.argv[1]))
name, baseline = sys.argv[2], sys.argv[3]
rows = {b["run_name"]: b for b in data["benchmarks"] if b.get("aggregate_name") == "median"}
unit = {"ns": 1e-9, "us": 1e-6, "ms": 1e-3, "s": 1.0}
def seconds(b): return b["real_time"] * unit[b["time_unit"]]
base = rows.get(baseline)
print(f"\n{name}: median times and ratios against {baseline} of this run:")
for run, b in rows.items():
    extra = "".join(f"  {k}={v:.4g}" for k, v in b.items() if k in ("hull_panels", "lid_panels", "solutions", "steps", "simulated_s_per_s"))
    ratio = f"{seconds(b) / seconds(base):12.4g} x baseline" if base else ""
    if "steps" in b:
        extra += f"  per step {seconds(b) / b['steps'] * 1e6:.3g} us"
    print(f"  {run:32s} {seconds(b) * 1e3:10.4f} ms {ratio}{extra}")
PY
  rm -f "$out"
done
