#!/usr/bin/env bash
# packing.sh -- doc/figures/packing.png: a deposited packing seen from the
# side, each sphere coloured by its coordination number Z
# (doc/08-deposition-packing.md).
#
#   build/tools/adem-deposit N=300 H=40e-6 -o /tmp/p.h5
#   doc/figures/packing.sh /tmp/p.h5
#
# Run from the top of the source tree; needs h5dump (Debian: hdf5-tools)
# and gnuplot.  Writes doc/figures/packing.png (and /tmp/packing.csv, the
# columns x, y, z, r in m and Z, read from the HDF5 datasets
# /particles/position, /particles/radius and /particles/coordination).
set -euo pipefail
h5=${1:?usage: doc/figures/packing.sh RESULT.h5}
csv=${2:-/tmp/packing.csv}
out=${3:-doc/figures/packing.png}

# One number per line from an h5dump of one dataset.
dump() {
  local tmp
  tmp=$(mktemp)
  h5dump -d "$1" -y -w 0 -m "%.9g" -o "$tmp" "$h5" >/dev/null
  tr -d ' \n' < "$tmp" | tr ',' '\n' | sed '/^$/d'
  rm -f "$tmp"
}
pos=$(mktemp); rad=$(mktemp); zz=$(mktemp)
trap 'rm -f "$pos" "$rad" "$zz"' EXIT
dump /particles/position | paste -d, - - - > "$pos"
dump /particles/radius > "$rad"
dump /particles/coordination > "$zz"
{
  echo "x_m,y_m,z_m,r_m,Z"
  paste -d, "$pos" "$rad" "$zz"
} > "$csv"
gnuplot -e "csv='$csv'; out='$out'" "$(dirname "$0")/packing.gp"
echo "wrote $out from $h5 ($(($(wc -l < "$csv") - 1)) spheres)"
