#!/usr/bin/env bash
# Runs each parser harness of tests/fuzz for FUZZ_SECONDS (`make fuzz`; docs/verification.md,
# "Fuzzing"). New inputs go to $FUZZ_BUILD/corpus/<harness>/ (the checked-in corpus under
# tests/fuzz/corpus/ is only read), inputs that crash to $FUZZ_BUILD/findings/. Exits 1 if
# any harness found something, naming the inputs.
#   FUZZ_BUILD (build-fuzz)  FUZZ_SECONDS (60 per harness)  FUZZ_HARNESSES (all six)
set -euo pipefail

build=${FUZZ_BUILD:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
source_dir=$(cd "$(dirname "$0")" && pwd)
harnesses=${FUZZ_HARNESSES:-"scenario set_override csv_state lammps_data lammps_dump checkpoint"}

# Longest input per harness (bytes): a few times the largest seed, small enough that the
# fuzzer spends its time on structure rather than on long numbers.
max_len() {
    case $1 in
        set_override) echo 1024 ;;
        lammps_dump | checkpoint) echo 16384 ;;
        *) echo 8192 ;;
    esac
}

status=0
for h in $harnesses; do
    work="$build/corpus/$h"
    findings="$build/findings/$h"
    mkdir -p "$work" "$findings"
    dict=()
    name=$h
    [ "$h" = set_override ] && name=scenario  # the same keys
    [ -f "$source_dir/$name.dict" ] && dict=(-dict="$source_dir/$name.dict")
    echo "granpipe fuzz: $h for ${seconds} s"
    # -rss_limit_mb: an input that makes a reader ask for gigabytes is a finding, not a
    # machine that swaps; -timeout: one input taking 10 s is a hang.
    if ! "$build/tests/fuzz/fuzz_$h" -max_total_time="$seconds" -max_len="$(max_len "$h")" \
        -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 "${dict[@]}" \
        -artifact_prefix="$findings/" "$work" "$source_dir/corpus/$h" \
        2> "$build/fuzz-$h.log"; then
        status=1
    fi
    grep -E '^stat::number_of_executed_units|^Done' "$build/fuzz-$h.log" || true
done

found=$(for h in $harnesses; do find "$build/findings/$h" -type f; done | sort)
if [ -n "$found" ]; then
    echo "granpipe fuzz: inputs that crashed a parser (logs in $build/fuzz-<harness>.log):"
    echo "$found"
    exit 1
fi
exit $status
