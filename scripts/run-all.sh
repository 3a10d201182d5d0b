#!/usr/bin/env bash
# The main job: set up, build, then run every comparison of the study into results/<study>/.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${AVCOSIM_BUILD_DIR:-$root/build}
"$root/scripts/build.sh"
avcosim="$build/master/avcosim"
results=${AVCOSIM_RESULTS_DIR:-$root/results}
for study in $("$avcosim" study --list); do
  echo "== study $study"
  "$avcosim" study "$study" --output "$results"
done
echo "== campaign"
"$avcosim" campaign --output "$results/campaign"
echo "Results in $results (each study: report.md, metrics.json, CSV, plots; campaign/: campaign.json, summary.md)"
