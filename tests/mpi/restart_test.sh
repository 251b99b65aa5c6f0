#!/usr/bin/env bash
# A run on NP ranks stopped after its first checkpoint and restarted on NP ranks ends
# with the same outputs, bit for bit, as the same run left alone (Poiseuille, 2 s: long enough
# that the stop lands mid-run; at 0.5 s an idle machine had finished before mpirun passed it on).
# usage: restart_test.sh GHOSTFSI_EXE SOURCE_DIR MPIEXEC NP
set -euo pipefail
exe=$1 src=$2 mpiexec=$3 np=$4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() {
  OMP_NUM_THREADS=1 exec "$mpiexec" --oversubscribe --allow-run-as-root -np "$np" "$exe" run \
    "$src/cases/poiseuille.toml" --set time.t_end=2.0 --set output.checkpoint_every=0.01 \
    --set output.fields_every=0.05 --set analysis.poiseuille.t_transient=0.01 --quiet "$@"
}
(run --out "$work/ref" > /dev/null)
run --out "$work/cut" > /dev/null 2>&1 &  # exec: $! is mpirun itself
pid=$!
# Stop the run as soon as its first checkpoint (t = 0.01 s) is there.
for _ in $(seq 1 3000); do
  test -f "$work/cut/checkpoint.h5" && break
  sleep 0.01
done
kill -TERM "$pid" 2>/dev/null || { echo "the run ended before it could be stopped"; exit 1; }
wait "$pid" 2>/dev/null || true
t=$(/usr/bin/python3 -c "import h5py; print(h5py.File('$work/cut/checkpoint.h5')['/'].attrs['t'])")
echo "stopped; restarting from the checkpoint at t = $t s"
test ! -f "$work/cut/summary.json" || { echo "the stopped run wrote summary.json"; exit 1; }
(run --out "$work/cut" --restart "$work/cut" > /dev/null)
/usr/bin/python3 "$src/scripts/mpi_compare.py" "$work/cut" "$work/ref" --tol 0
