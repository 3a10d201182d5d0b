#!/usr/bin/env bash
# Holds the floors of the tree (README, "Layout"): core/ includes nothing of fmi/, the units or
# the master; a unit includes fmi/ and core/ only (and its own floor); the master reaches units
# only through the FMI ABI headers; every project include is written from the project root.
# Prints each violation with its file and line; exits 1 if there is any.
set -uo pipefail
root=${1:?usage: check_layering.sh <project root>}
cd "$root" || exit 2
failed=0

# forbid <folder> <regex of forbidden include paths> <what the rule is>
forbid() {
  local hits
  hits=$(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.c' \
           "^\s*#\s*include\s+\"($2)" "$1" 2>/dev/null)
  if [ -n "$hits" ]; then
    echo "layering: $3:"
    echo "$hits"
    failed=1
  fi
}

forbid core 'fmi/|fmu_plant/|fmu_controllers/|master/|tests/|bench/' \
  'core/ includes fmi/, a unit, the master, tests or benchmarks'
forbid fmu_plant 'fmu_controllers/|master/|tests/|bench/' 'a plant unit includes beyond fmi/ and core/'
forbid fmu_controllers 'fmu_plant/|master/|tests/|bench/' 'a controller unit includes beyond fmi/ and core/'
forbid master 'fmu_plant/|fmu_controllers/|fmi/src/|fmi/unit|tests/|bench/' \
  'the master includes a unit or the export layer (it talks to units through the C ABI only)'

# Every quoted include names an existing file by its path from the project root.
while IFS=: read -r file line text; do
  inc=${text#*\"}
  inc=${inc%%\"*}
  if [ ! -f "$inc" ]; then
    echo "layering: $file:$line: #include \"$inc\" is not a path from the project root"
    failed=1
  fi
done < <(grep -rnE --include='*.cpp' --include='*.hpp' --include='*.h' --include='*.c' \
           '^\s*#\s*include\s+"' core fmi fmu_plant fmu_controllers master tests bench)

exit $failed
