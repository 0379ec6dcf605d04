#!/usr/bin/env bash
# Runs every shipped case for a short time on 1 and 2 threads and keeps each probes.csv, so that a
# refactor can be checked bit for bit against the tree before it:
#   apps/scripts/probe_regression.sh OLD_BUILD/geosph before/ ; ... NEW_BUILD/geosph after/ ;
#   diff -r before after
# A third argument keeps only the case files matching that pattern (grep -E).
# STEPS_TIME (default 0.05 s of simulated time) keeps it to a few minutes on two cores.
set -euo pipefail
bin=$(realpath "$1")
out=$(mkdir -p "$2" && realpath "$2")
end=${STEPS_TIME:-0.05}
cd "$(dirname "$0")/../.."
for f in $(find cases -name '*.yaml' | sort | grep -E "${3:-.}"); do
  name=$(basename "$f" .yaml)
  for t in 1 2; do
    d=$(mktemp -d)
    args=(--set time.end="$end" --set output.probe_interval=0.005 --set output.frame_interval="$end")
    case "$f" in cases/bench/*) args+=(--set particles.dx=0.01) ;; esac
    if "$bin" run "$f" --quiet --threads "$t" --out "$d" "${args[@]}" > "$d/log" 2>&1; then
      # A strength-reduction case is a sweep: its table of runs.
      if [ -f "$d/strength_reduction.csv" ]; then
        cp "$d/strength_reduction.csv" "$out/${name}_t$t.csv"
      else
        cp "$d/probes.csv" "$out/${name}_t$t.csv"
      fi
    else
      echo "$f (threads $t) failed: $(tail -1 "$d/log")" | tee "$out/${name}_t$t.failed"
    fi
    rm -rf "$d"
  done
done
ls "$out" | wc -l
