#!/usr/bin/env bash
# Builds the readers' fuzz targets (the `asan` configure preset and its `fuzz` build preset: clang-14,
# libFuzzer, AddressSanitizer and UBSan) and runs each for a bounded time on a copy of its seed corpus (tests/fuzz/corpus/<target>),
# so that the run never changes the repository. Prints one table row per target: executions, the
# outcome and the time. Any crash, leak, timeout, out-of-memory or UBSan report fails the script
# and leaves the reproducer in the work folder it names.
#
# Usage: scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      (default 30 s, every target)
#        SEASTRIP_FUZZ_RUNS=1000000 scripts/fuzz.sh 0 fuzz_wamit  (a fixed number of executions)
#        SEASTRIP_FUZZ_SEED=0 scripts/fuzz.sh 600                 (a random seed: a fresh campaign)
# The seed is fixed (1) unless SEASTRIP_FUZZ_SEED says otherwise: libFuzzer then mutates the same
# inputs in the same order for the same build and corpus, so that a longer run with the seed
# replays a shorter one (CI's 30 s) before going further, and CI's outcome does not change from
# one run of the same commit to the next.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
shift || true
cmake --preset asan >/dev/null
cmake --build --preset fuzz
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  targets=(fuzz_section_csv fuzz_hull_files fuzz_mass_and_ranges fuzz_section_cases fuzz_ship_case fuzz_wamit
           fuzz_netcdf_database)
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/seastrip-fuzz.XXXXXX")
limits=(-timeout=10 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 -seed="${SEASTRIP_FUZZ_SEED:-1}")
if [ -n "${SEASTRIP_FUZZ_RUNS:-}" ]; then limits+=(-runs="$SEASTRIP_FUZZ_RUNS"); else limits+=(-max_total_time="$seconds"); fi
export ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
failed=0
printf '%-22s %12s %8s %9s\n' target executions result seconds
for target in "${targets[@]}"; do
  mkdir -p "$work/$target/corpus" "$work/$target/artifacts"
  cp tests/fuzz/corpus/"$target"/* "$work/$target/corpus/"
  start=$(date +%s)
  if build/asan/tests/fuzz/"$target" "${limits[@]}" -artifact_prefix="$work/$target/artifacts/" \
       "$work/$target/corpus" >"$work/$target/log" 2>&1; then
    result=ok
  else
    result=FAILED
    failed=1
  fi
  runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$work/$target/log" | tail -1)
  printf '%-22s %12s %8s %9s\n' "$target" "${runs:-?}" "$result" "$(( $(date +%s) - start ))"
  if [ "$result" = FAILED ]; then tail -40 "$work/$target/log"; echo "fuzz: reproducer and log in $work/$target"; fi
done
if [ "$failed" -eq 0 ]; then rm -rf "$work"; fi
exit "$failed"
