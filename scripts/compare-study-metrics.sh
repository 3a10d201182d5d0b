#!/usr/bin/env bash
# Shows whether a change leaves the studies' figures as they were: every study's metrics.json
# of one build against another's, figure by figure (numbers to 1e-12 relative, timings left
# out), by build/tests/study_metrics/avcosim-compare-metrics.
#
#   scripts/compare-study-metrics.sh BEFORE AFTER [STUDY...]
#
# BEFORE and AFTER are each a results folder (DIR/<study>/metrics.json) or an avcosim executable,
# which then runs the studies into $RUNS/before or $RUNS/after ($RUNS: ./study-metrics-runs) with
# the units and designs of its own build. STUDY...: default every study `avcosim study --list`
# names (or every study folder of BEFORE). Exits non-zero when a figure differs.
set -euo pipefail
if [ $# -lt 2 ]; then
  sed -n '2,11p' "$0" | sed 's/^# \{0,1\}//'
  exit 2
fi
root=$(cd "$(dirname "$0")/.." && pwd)
compare=${COMPARE_METRICS:-$root/build/tests/study_metrics/avcosim-compare-metrics}
[ -x "$compare" ] || { echo "build the avcosim-compare-metrics target first ($compare)" >&2; exit 2; }
runs=${RUNS:-study-metrics-runs}
before=$1 after=$2
shift 2
studies=("$@")

# A results folder as given, or the folder an executable's runs go to.
results_of() {
  local source=$1 label=$2
  if [ -d "$source" ]; then echo "$source"; else echo "$runs/$label"; fi
}

run_studies() {
  local source=$1 folder=$2
  [ -d "$source" ] && return 0
  [ -x "$source" ] || { echo "$source is neither a results folder nor an executable" >&2; exit 2; }
  local names=("${studies[@]}")
  [ ${#names[@]} -gt 0 ] || mapfile -t names < <(env -u AVCOSIM_FMU_DIR -u AVCOSIM_ROBUST_DESIGN_DIR "$source" study --list)
  for study in "${names[@]}"; do
    echo "== $source study $study --output $folder"
    env -u AVCOSIM_FMU_DIR -u AVCOSIM_ROBUST_DESIGN_DIR "$source" study "$study" --output "$folder"
  done
}

before_results=$(results_of "$before" before)
after_results=$(results_of "$after" after)
run_studies "$before" "$before_results"
run_studies "$after" "$after_results"
"$compare" "$before_results" "$after_results" "${studies[@]}"
