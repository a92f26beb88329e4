#!/bin/bash
# Alternates two hsm builds run by run on the same scenario and prints each one's
# min/median/max of the run's own wall clock (log.txt) and the ratio of the medians.
# This VM's speed drifts by more than most changes are worth, so only alternated runs compare.
#
#   tests/benchmarks/alternate_runs.sh N NEW_HSM NEW_SCENARIO OLD_HSM OLD_SCENARIO [hsm run options...]
#   e.g. tests/benchmarks/alternate_runs.sh 9 build/plugin/hsm examples/scenarios/nbdl-frontal-15g.xml \
#            /tmp/build-old/plugin/hsm /tmp/old-src/examples/scenarios/nbdl-frontal-15g.xml
set -euo pipefail
if [ $# -lt 5 ]; then sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'; exit 2; fi
n=$1 newHsm=$2 newScenario=$3 oldHsm=$4 oldScenario=$5
shift 5
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
wall() { grep -o '[0-9.]* s wall clock' "$1/log.txt" | cut -d' ' -f1; }
for i in $(seq "$n"); do
    "$newHsm" run "$newScenario" -q -o "$out/new" "$@" >/dev/null
    "$oldHsm" run "$oldScenario" -q -o "$out/old" "$@" >/dev/null
    echo "$(wall "$out/new") $(wall "$out/old")"
done | python3 -c '
import sys
rows = [l.split() for l in sys.stdin if l.strip()]
new = sorted(float(r[0]) for r in rows); old = sorted(float(r[1]) for r in rows)
med = lambda v: v[len(v) // 2]
print(f"new: {new[0]:.3f} {med(new):.3f} {new[-1]:.3f} s   old: {old[0]:.3f} {med(old):.3f} {old[-1]:.3f} s   "
      f"(min median max of {len(rows)})   ratio of medians {med(new) / med(old):.3f}")'
