#!/usr/bin/env bash
# The serial results of two ghostfsi binaries, bit for bit: still water to 0.3 s, Taylor-Green
# 50^2 to 0.1 s, FSI2 (dx = 0.01, inlet ramp 0.01 s) to 0.02 s, Poiseuille on 2 threads to
# 0.03 s. Compares summary.json (but wall_seconds), probes.csv, the last frame
# (scripts/mpi_compare.py --tol 0) and every dataset and attribute of every frame and of
# checkpoint.h5. Needs Debian's python3-h5py.
# usage: scripts/serial_identity.sh BASE_EXE NEW_EXE   (e.g. main's build/src/ghostfsi and this one)
set -euo pipefail
base=$1 new=$2
src=$(cd "$(dirname "$0")/.." && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
same_h5='
import sys, h5py, numpy as np
def walk(g, out, pre=""):
    for k, v in g.items():
        if isinstance(v, h5py.Dataset): out[pre + k] = v[()]
        else: walk(v, out, pre + k + "/")
    for k, v in g.attrs.items(): out[pre + "@" + k] = v
a, b = {}, {}
walk(h5py.File(sys.argv[1]), a); walk(h5py.File(sys.argv[2]), b)
bad = [k for k in a if k not in b or np.asarray(a[k]).tobytes() != np.asarray(b[k]).tobytes()]
sys.exit(1 if bad or len(a) != len(b) else 0)'
status=0
run_both() {
  local name=$1 threads=$2
  shift 2
  for which in base new; do
    exe=$base
    [ "$which" = new ] && exe=$new
    OMP_NUM_THREADS=$threads "$exe" run "$@" --quiet --out "$work/${name}_$which" > /dev/null
  done
  /usr/bin/python3 "$src/scripts/mpi_compare.py" "$work/${name}_new" "$work/${name}_base" --tol 0 \
    | tail -1 || status=1
  for f in "$work/${name}_base/checkpoint.h5" "$work/${name}_base"/fields/*.h5; do
    rel=${f#"$work/${name}_base/"}
    /usr/bin/python3 -c "$same_h5" "$f" "$work/${name}_new/$rel" || { echo "$name: $rel differs"; status=1; }
  done
  echo "$name: checkpoint and $(ls "$work/${name}_base/fields" | wc -l) frames compared"
}
run_both still_water 1 "$src/cases/still_water.toml" --set time.t_end=0.3
run_both taylor_green 1 "$src/cases/taylor_green.toml" --set fluid.dx=0.02 --set time.t_end=0.1
run_both fsi2 1 "$src/cases/turek_hron_fsi2.toml" --set fluid.dx=0.01 --set time.t_end=0.02 \
  --set inlet.ramp_time=0.01 --set analysis.flux_t_from=0.0
run_both poiseuille 2 "$src/cases/poiseuille.toml" --set time.t_end=0.03
[ $status = 0 ] && echo "bit for bit the same" || echo "DIFFERENT"
exit $status
