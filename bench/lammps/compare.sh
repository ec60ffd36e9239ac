#!/bin/sh
# Times LAMMPS (GRANULAR package, Debian's `lammps`) and granpipe on the same systems, one
# core each, runs alternating, and prints the median steps/s of each and their ratio
# (docs/performance.md, "Against LAMMPS"). Needs a Release build in $BUILD (default
# build) and `lmp` (apt-get install lammps).
#   bench/lammps/compare.sh [tiles ...]     (default: 1 10 100, i.e. 600 to 60,000 grains)
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${BUILD:-build}
reps=${REPS:-3}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
command -v lmp >/dev/null || { echo "compare.sh: lmp not found (apt-get install lammps)" >&2; exit 2; }
[ $# -gt 0 ] || set -- 1 10 100
median() { sort -g | awk '{v[NR] = $1} END {print v[int((NR + 1) / 2)]}'; }
printf '%7s %9s %7s %14s %14s %7s\n' grains walls steps lammps_st/s granpipe_st/s ratio
for tiles in "$@"; do
    data="$work/pipe_$tiles.data"
    "$build/bench/granpipe_lammps_state" "$data" "$tiles" >/dev/null
    steps=$((20000 / tiles))
    [ "$steps" -ge 500 ] || steps=500
    : >"$work/lammps" && : >"$work/granpipe"
    rep=0
    while [ "$rep" -lt "$reps" ]; do
        (cd "$work" && OMP_NUM_THREADS=1 lmp -in "$here/in.pipe" -var data "$data" \
            -var steps "$steps" -log none -screen lammps_out.txt)
        awk '/^Loop time of/ {print $9 / $4}' "$work/lammps_out.txt" >>"$work/lammps"
        OMP_NUM_THREADS=1 "$build/bench/granpipe_bench_suite" --no-paper --threads 1 --rounds 1 \
            --sizes $((600 * tiles)) --steps "$steps" | awk '$1 == "tiled" {print $6}' \
            >>"$work/granpipe"
        rep=$((rep + 1))
    done
    walls=$(awk '/atoms$/ {print $1}' "$data")
    l=$(median <"$work/lammps")
    g=$(median <"$work/granpipe")
    printf '%7d %9d %7d %14.0f %14.0f %7.2f\n' $((600 * tiles)) $((walls - 600 * tiles)) \
        "$steps" "$l" "$g" "$(echo "$g $l" | awk '{print $1 / $2}')"
done
