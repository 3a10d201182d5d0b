#!/usr/bin/env bash
# Fuzzes every target of tests/fuzz (or the ones named) for a bounded time each, in the sanitizer
# build (scripts/sanitize-build.sh), and prints per target the executions and the coverage
# reached. A target stops at its first finding: a crash, an exception its parser does not
# document, an input running over 10 s, a leak or more than 2 GiB of memory. The input goes to
# build-sanitize/fuzz/findings/<target>/; once the fault is fixed, add it to
# tests/fuzz/regressions/<target>/, which ctest replays. Each target's corpus grows across runs
# in build-sanitize/fuzz/corpus/<target>/, starting from the seeds in tests/fuzz/corpus/.
#   scripts/fuzz.sh [--seconds N] [target...]    (default 60 s per target; CI runs 5 s)
# Exit code 1 when any target found something.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
sanitize=${AVCOSIM_SANITIZE_BUILD_DIR:-$root/build-sanitize}
seconds=60
if [ "${1:-}" = "--seconds" ]; then
  seconds=$2
  shift 2
fi
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  "$root/scripts/sanitize-build.sh" avcosim_fuzz_support > /dev/null  # configures; lists the targets
  read -r -a targets <<< "$(sed -n 's/^AVCOSIM_FUZZ_TARGETS:INTERNAL=//p' "$sanitize/CMakeCache.txt" | tr ';' ' ')"
fi
"$root/scripts/sanitize-build.sh" "${targets[@]/#/fuzz_}"

found=0
summary=()
for t in "${targets[@]}"; do
  corpus=$sanitize/fuzz/corpus/$t
  findings=$sanitize/fuzz/findings/$t
  log=$sanitize/fuzz/$t.log
  mkdir -p "$corpus" "$findings"
  inputs=("$corpus" "$root/tests/fuzz/corpus/$t")
  [ -d "$root/tests/fuzz/regressions/$t" ] && inputs+=("$root/tests/fuzz/regressions/$t")
  status=ok
  "$sanitize/tests/fuzz/fuzz_$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$findings/" -print_final_stats=1 "${inputs[@]}" > "$log" 2>&1 || status=FOUND
  executions=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log")
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log")
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | cut -d' ' -f2)
  pcs=$(sed -n 's/^INFO: Loaded [0-9]* PC tables* (\([0-9]*\) PCs).*/\1/p' "$log" | head -1)
  units=$(find "$corpus" -type f | wc -l)
  summary+=("$(printf '%-34s %12s %8s %8s %10s %7s  %s' "$t" "${executions:-?}" "${rate:-?}" "${coverage:-?}" \
    "${pcs:-?}" "$units" "$status")")
  if [ "$status" != ok ]; then
    found=1
    echo "fuzz: $t found a fault; input in $findings/, log $log:" >&2
    grep -E 'ERROR|SUMMARY|terminate|what\(\)' "$log" | head -5 >&2 || true
  fi
done
printf '%-34s %12s %8s %8s %10s %7s  %s\n' target executions exec/s "cov" "PCs" corpus result
printf '%s\n' "${summary[@]}"
exit $found
