#!/usr/bin/env bash
# A case on 1, 2 and 3 ranks (and on the serial build, where given) writes the same probes.csv
# bit for bit; a restart from the 2-rank run's checkpoint on 3 ranks continues bit for bit.
# usage: bit_for_bit.sh GEOSPH_MPI_BINARY CASE.yaml END RESTART_END [SERIAL_BINARY]
set -euo pipefail
geosph=$1 case=$2 end=$3 restart_end=$4 serial=${5:-}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(mpirun --oversubscribe)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
opts=(--quiet --threads 1 --set "time.end=$end" --set output.checkpoint_interval=0.05)
for n in 1 2 3; do
  OMP_WAIT_POLICY=passive "${mpi[@]}" -np $n "$geosph" run "$case" --out "$out/np$n" "${opts[@]}"
done
if [ -n "$serial" ]; then "$serial" run "$case" --out "$out/serial" "${opts[@]}"; fi
status=0
for run in np2 np3 ${serial:+serial}; do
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
