#!/bin/sh
# The speed of `granpipe sweep` (docs/performance.md, "Sweeps"): a 4-member sweep (300 and
# 600 grains of the paper's pipe, 2 seeds, 100,000 steps) with --jobs 1 and --jobs 2,
# alternating, ROUNDS times; the same members run one by one with `granpipe run` and
# `granpipe analyze` (the sweep's analysis: 200 bootstrap replicates); and the
# sweep's own work (plan, validation, collection) timed by running the finished sweep
# again. Prints one line per timing: what, round, seconds. Usage:
#   bench/sweep_speed.sh [GRANPIPE] [ROUNDS] [WORKDIR]
set -eu
bin=${1:-build/granpipe}
rounds=${2:-3}
work=${3:-$(mktemp -d)}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
cd "$work"
grid="--vary grains.count=300,600 --seeds 2 --steps 100000 -q"
now() { date +%s.%N; }
seconds() { echo "$2 - $1" | bc; }
for r in $(seq "$rounds"); do
  for j in 1 2; do
    rm -rf "s$j"
    t0=$(now); "$bin" sweep --out "s$j" $grid --jobs "$j" > /dev/null; t1=$(now)
    echo "sweep_jobs_$j $r $(seconds "$t0" "$t1")"
  done
  t0=$(now)
  for n in 300 600; do
    for seed in 1 2; do
      rm -rf "r$n-$seed"
      "$bin" run --out "r$n-$seed" --set grains.count=$n --seed "$seed" --steps 100000 \
        --no-figures --no-analysis -q > /dev/null
      "$bin" analyze "r$n-$seed" --bootstrap 200 --no-figures > /dev/null
    done
  done
  t1=$(now)
  echo "runs_one_by_one $r $(seconds "$t0" "$t1")"
  t0=$(now); "$bin" sweep --out s1 $grid --jobs 1 > /dev/null; t1=$(now)
  echo "collect_only $r $(seconds "$t0" "$t1")"
done
cmp s1/sweep.csv s2/sweep.csv && echo "sweep.csv identical for --jobs 1 and 2"
