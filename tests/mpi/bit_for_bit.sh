#!/usr/bin/env bash
# A case on 1, 2 and 3 ranks writes the same probes.csv bit for bit, and so does the serial build
# where given (but for the energy record's columns, energy_*: a distributed run sums it exactly,
# one process in chunks, so their last bits may differ; those columns are compared to 1e-9); a
# restart from the 2-rank run's checkpoint on 3 ranks continues bit for bit.
# usage: bit_for_bit.sh GEOSPH_MPI_BINARY CASE.yaml END RESTART_END [SERIAL_BINARY|"" [--set K=V ...]]
set -euo pipefail
geosph=$1 case=$2 end=$3 restart_end=$4 serial=${5:-}
shift $(( $# < 5 ? $# : 5 ))
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
every=$(awk -v e="$end" 'BEGIN { print e / 3 }')
opts=(--quiet --threads 1 --set "time.end=$end" --set "output.checkpoint_interval=$every" "$@")
for n in 1 2 3; do
  OMP_WAIT_POLICY=passive "${mpi[@]}" -np $n "$geosph" run "$case" --out "$out/np$n" "${opts[@]}"
done
if [ -n "$serial" ]; then "$serial" run "$case" --out "$out/serial" "${opts[@]}"; fi
status=0
# Columns energy_* within 1e-9 (relative, or absolute below 1), the others the same text.
same_but_energy() {
  awk -F, 'NR == FNR { a[FNR] = $0; next }
    { n = split(a[FNR], x, ","); if (n != NF) exit 1
      for (k = 1; k <= NF; ++k) {
        if (FNR == 1) { name[k] = $k; if ($k != x[k]) exit 1; continue }
        if (name[k] ~ /^energy_/) { d = $k - x[k]; s = ($k < 0 ? -$k : $k); if (s < 1) s = 1
          if ((d < 0 ? -d : d) > 1e-9 * s) exit 1 }
        else if ($k != x[k]) exit 1 } }
    END { if (FNR != length(a)) exit 1 }' "$1" "$2"
}
if [ -n "$serial" ]; then
  if cmp -s "$out/np1/probes.csv" "$out/serial/probes.csv"; then
    echo "serial: probes.csv the same as on 1 rank"
  elif same_but_energy "$out/np1/probes.csv" "$out/serial/probes.csv"; then
    echo "serial: probes.csv the same as on 1 rank but for the energy record's last bits (within 1e-9)"
  else
    echo "serial: probes.csv DIFFERS from 1 rank's:"; diff "$out/np1/probes.csv" "$out/serial/probes.csv" | head -5
    status=1
  fi
fi
# summary.json's results (named results and counters, e.g. particles through a pile) alike too.
results() {
  /usr/bin/python3 -c 'import json, sys; print(json.dumps(json.load(open(sys.argv[1]))["results"], sort_keys=True))' "$1"
}
for run in np2 np3; do
  if [ "$(results "$out/np1/summary.json")" != "$(results "$out/$run/summary.json")" ]; then
    echo "$run: summary.json's results DIFFER from 1 rank's"; status=1
  fi
  if cmp -s "$out/np1/probes.csv" "$out/$run/probes.csv"; then
    echo "$run: probes.csv the same as on 1 rank ($(wc -l < "$out/np1/probes.csv") rows)"
  else
    echo "$run: probes.csv DIFFERS from 1 rank's:"; diff "$out/np1/probes.csv" "$out/$run/probes.csv" | head -5
    status=1
  fi
done
# The uninterrupted run to restart_end on 1 rank; the 2-rank run continued on 3 ranks.
"${mpi[@]}" -np 1 "$geosph" run "$case" --out "$out/long" "${opts[@]}" --set "time.end=$restart_end"
# A checkpoint from within the run (the last one is its end, past which the run sampled once more).
checkpoint=$(ls "$out"/np2/checkpoints/*.h5 | sort | tail -2 | head -1)
OMP_WAIT_POLICY=passive "${mpi[@]}" -np 3 "$geosph" run "$case" --out "$out/np2" --restart "$checkpoint" \
  "${opts[@]}" --set "time.end=$restart_end"
if cmp -s "$out/long/probes.csv" "$out/np2/probes.csv"; then
  echo "restart of the 2-rank run on 3 ranks from $(basename "$checkpoint"): the same as 1 rank uninterrupted"
else
  echo "restart on 3 ranks DIFFERS:"; diff "$out/long/probes.csv" "$out/np2/probes.csv" | head -5
  status=1
fi
exit $status
