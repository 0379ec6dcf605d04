#!/usr/bin/env bash
# A distributed run that fails stops every rank with one message naming the rank, and none
# hangs: a blow-up on one rank, a case the distribution does not take yet, a command that only
# runs on one rank. usage: failures.sh GEOSPH_MPI_BINARY
set -uo pipefail
geosph=$1
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
mpi=(timeout 120 mpirun --oversubscribe -np 2)
[ "$(id -u)" -eq 0 ] && mpi+=(--allow-run-as-root)
status=0
expect() {  # what, exit code wanted, text wanted in the output, command...
  local what=$1 code=$2 text=$3
  shift 3
  "$@" > "$out/log" 2>&1
  local rc=$?
  if [ $rc -eq "$code" ] && grep -q -- "$text" "$out/log"; then
    echo "$what: exit $rc, '$(grep -m1 -- "$text" "$out/log")'"
  else
    echo "$what: exit $rc (wanted $code, '$text'):"; tail -5 "$out/log"; status=1
  fi
}
expect "a density that blows up" 1 "rank [01] of 2: run stopped: step .* density" \
  "${mpi[@]}" "$geosph" run cases/dam_break/dam_break.yaml --out "$out/blow" --quiet --threads 1 \
  --set time.end=0.5 --set phases.0.eos.sound_speed=3
expect "held reservoirs (particles added and removed)" 1 "which a distributed run does not do yet" \
  "${mpi[@]}" "$geosph" run cases/darcy_plug/darcy_plug.yaml --out "$out/plug" --quiet --threads 1
expect "the momentum-conserving drag" 1 "momentum-conserving drag solves over every particle" \
  "${mpi[@]}" "$geosph" run cases/submerged_soil/submerged_soil.yaml --out "$out/drag" --quiet \
  --threads 1 --set particles.dx=0.02 --set time.end=0.01 \
  --set couplings.0.implicit_drag=momentum_conserving
expect "a strength-reduction sweep" 2 "case runs on one rank" \
  "${mpi[@]}" "$geosph" run cases/slope_dry/slope_dry.yaml --out "$out/slope" --quiet
expect "a check on two ranks" 2 "only 'geosph run' runs on several ranks" \
  "${mpi[@]}" "$geosph" check cases/dam_break/dam_break.yaml
expect "a bad key" 2 "time.cfl" \
  "${mpi[@]}" "$geosph" run cases/dam_break/dam_break.yaml --out "$out/key" --set time.cfl=3
exit $status
