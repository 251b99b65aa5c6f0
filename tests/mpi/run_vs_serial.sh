#!/usr/bin/env bash
# ghostfsi run on NP ranks against the same binary on one rank (the serial code path): the
# gathered fields, probes.csv and summary.json agree to round-off (1e-12 relative to each
# quantity's largest value). Left out: the momentum residual, itself round-off, and the total
# momentum, a sum that cancels to about 1e-17 of sum m |v| here (Taylor-Green is symmetric),
# which the particle velocities in the fields bound instead. Still water
# stops at 0.005 s: before ties were decided by the geometry, the ghost geometry's ties
# turned summation order into jumps after that (tests/mpi/test_mpi_fluid.cpp).
# usage: run_vs_serial.sh GHOSTFSI_EXE SOURCE_DIR MPIEXEC NP
set -euo pipefail
exe=$1 src=$2 mpiexec=$3 np=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
status=0
check() {
  local name=$1
  shift
  for n in 1 "$np"; do
    OMP_NUM_THREADS=1 "$mpiexec" --oversubscribe --allow-run-as-root -np "$n" "$exe" run "$@" \
      --quiet --out "$work/${name}_np$n" > /dev/null
  done
  echo "== $name on $np ranks against one"
  /usr/bin/python3 "$src/scripts/mpi_compare.py" "$work/${name}_np$np" "$work/${name}_np1" \
    --tol 1e-12 --skip momentum_residual_max momentum_x momentum_y | tail -3 || status=1
}
check poiseuille "$src/cases/poiseuille.toml" --set time.t_end=0.03 \
  --set analysis.poiseuille.t_transient=0.01
check still_water "$src/cases/still_water.toml" --set time.t_end=0.005 \
  --set output.probes_every=0.0005 --set output.fields_every=0.0025
check taylor_green "$src/cases/taylor_green.toml" --set fluid.dx=0.02 --set time.t_end=0.05
# Inflow ramped over 2 s: no particle has crossed an opening by 0.01 s, so the ids still match.
check fsi2 "$src/cases/turek_hron_fsi2.toml" --set fluid.dx=0.01 --set time.t_end=0.01 \
  --set analysis.flux_t_from=0.005 --set output.fields_every=0.005
exit $status
