#!/usr/bin/env bash
# MPI scaling of a plan-view floe field (in.floes) with lmp_seaice: loop time per step on
# 1 and 2 ranks, median of 3, and the speed-up.  Usage: bench/scaling.sh [n] [steps]
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
lmp=${LMP:-$here/../build/lmp_seaice}
n=${1:-200}
steps=${2:-200}
mpirun=(mpirun --oversubscribe --allow-run-as-root)
median() { sort -g | awk '{a[NR]=$1} END {print a[int((NR+1)/2)]}'; }
for np in 1 2; do
  t=$(for k in 1 2 3; do
        "${mpirun[@]}" -np $np "$lmp" -in "$here/in.floes" -log none -var n $n -var steps $steps \
          | awk '/^Loop time/ {print $4}'
      done | median)
  echo "$np rank(s): $(( n * n )) floes, $steps steps, loop time $t s (median of 3)"
  eval "t$np=$t"
done
awk -v a="$t1" -v b="$t2" 'BEGIN {printf "speed-up on 2 ranks: %.2f\n", a / b}'
