#!/usr/bin/env bash
# Samples per second of `candela render` with 1, 2 and 4 MPI ranks on this machine, and rank 0's
# communication time as a share of the run (issue 12). Not a test: figures for the README.
#   bench/mpi_scale.sh [SCENE] [SPP]     (default data/scenes/cornell.json, 64 spp)
# Each rank runs one worker thread (--threads 1), so 4 ranks on 2 cores are oversubscribed.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
scene=${1:-data/scenes/cornell.json}
spp=${2:-64}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cp "$scene" "$out/scene.json"
for f in $(grep -o '"file": *"[^"]*"' "$scene" | sed 's/.*"\([^"]*\)"$/\1/'); do
  cp "$(dirname "$scene")/$f" "$out/"
done
printf "%-26s %8s %10s %12s %10s\n" "run" "wall s" "samples" "samples/s" "comm share"
run() {
  local label=$1; shift
  local start end log
  start=$(date +%s.%N)
  log=$("$@" render "$out/scene.json" -o "$out/x.exr" --spp "$spp" --threads 1 --quiet)
  end=$(date +%s.%N)
  local samples comm wall
  samples=$(echo "$log" | sed -n 's/.*rays, \([0-9]*\) samples).*/\1/p' | tail -1)
  comm=$(echo "$log" | sed -n 's/.*rank 0 communicated \([0-9.e-]*\) s.*/\1/p')
  wall=$(echo "$end - $start" | bc -l)
  printf "%-26s %8.2f %10d %12.0f %10s\n" "$label" "$wall" "$samples" \
    "$(echo "$samples / $wall" | bc -l)" \
    "$( [ -n "$comm" ] && printf "%.2f%%" "$(echo "100 * $comm / $wall" | bc -l)" || echo "-")"
}
run "1 process (no mpirun)" build/candela
run "mpirun -np 1" mpirun -np 1 build/candela
run "mpirun -np 2" mpirun -np 2 build/candela
run "mpirun -np 4 --oversubscribe" mpirun -np 4 --oversubscribe build/candela
