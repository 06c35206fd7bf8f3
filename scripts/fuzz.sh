#!/usr/bin/env bash
# Fuzzes every scene loader from one command (docs/fuzzing.md):
#
#   bash scripts/fuzz.sh [SECONDS_PER_LOADER] [FORMAT ...]    (default: 60 s; obj mtl off ply gltf glb png)
#   bash scripts/fuzz.sh cli [INPUTS] [fuzz_cli.py run options]   (default: 300 inputs)
#
# The cli mode fuzzes the whole command instead (scripts/fuzz_cli.py): mutated seeds of every
# format through `svogi render` (both volumes) and `svogi validate` of the release build, under
# a 4 GiB address-space and a 30 s limit; it needs only Python 3 and build/release/tools/svogi.
#
# Installs Debian's clang 16 and its libFuzzer runtime if they are missing, builds the `fuzz`
# preset (tests/fuzz: libFuzzer, AddressSanitizer, UndefinedBehaviorSanitizer) and runs each
# harness for a bounded time over a working corpus in build/fuzz/corpus/<format>, seeded from
# tests/fuzz/seeds/<format> (and, for OFF, the small meshes of CGAL's data set in data/meshes).
# A finding (a crash, a sanitizer report, a hang past 10 s, more than 2 GB, or a broken loader
# contract, tests/fuzz/loader_contract.hpp) stops that harness and is kept in
# build/fuzz/findings/<format>/; once fixed, it is copied to tests/fuzz/regressions/<format>/,
# where tests/core/fuzz_regression_test.cpp keeps it fixed. The table of executions, coverage and
# findings goes to the terminal and to build/fuzz/summary.md; the exit status is 1 when any
# harness found something.
set -euo pipefail
if [ "${1:-}" = cli ]; then
    shift
    count="${1:-300}"
    if [ $# -gt 0 ]; then shift; fi
    cd "$(dirname "${BASH_SOURCE[0]}")/.."
    [ -x build/release/tools/svogi ] || cmake --build --preset release --target svogi
    exec python3 scripts/fuzz_cli.py run --count "$count" "$@"
fi
source "$(dirname "${BASH_SOURCE[0]}")/setup.sh"
svogi_install_fuzz_tools() {
    local -a SVOGI_PACKAGES=(clang-16 libclang-rt-16-dev)  # this call only
    svogi_install_packages
}
svogi_install_fuzz_tools
cd "$svogi_root"

seconds="${1:-60}"
if [ $# -gt 0 ]; then shift; fi
formats=("$@")
[ ${#formats[@]} -gt 0 ] || formats=(obj mtl off ply gltf glb png)

# Leaks inside third-party libraries are not the loaders' findings (tests/fuzz/lsan.supp says which).
export LSAN_OPTIONS="suppressions=$svogi_root/tests/fuzz/lsan.supp${LSAN_OPTIONS:+:$LSAN_OPTIONS}"

cmake --preset fuzz >/dev/null
cmake --build --preset fuzz

summary=build/fuzz/summary.md
{
    echo "| loader | seconds | executions | executions/s | coverage (edges) | corpus | findings |"
    echo "|---|---|---|---|---|---|---|"
} >"$summary"
found=0
index=0
for format in "${formats[@]}"; do
    index=$((index + 1))
    harness="build/fuzz/tests/fuzz/fuzz_$format"
    [ -x "$harness" ] || { echo "svogi fuzz: no harness for '$format' ($harness)" >&2; exit 2; }
    corpus="build/fuzz/corpus/$format"
    findings="build/fuzz/findings/$format"
    log="build/fuzz/fuzz_$format.log"
    mkdir -p "$corpus" "$findings"
    cp -n tests/fuzz/seeds/"$format"/* "$corpus"/
    if [ "$format" = off ]; then
        find data/meshes -name '*.off' -size -64k -exec cp -n {} "$corpus"/ \; 2>/dev/null || true
    fi
    dict=()
    if [ -f "tests/fuzz/dict/$format.dict" ]; then dict=(-dict="tests/fuzz/dict/$format.dict"); fi
    before=$(find "$findings" -type f | wc -l)
    echo "svogi fuzz ($index/${#formats[@]}): $format for $seconds s"
    # libFuzzer's own status lines go to the log; the latest one is shown every 15 s.
    "$harness" "${dict[@]}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
        -max_len=16384 -print_final_stats=1 -artifact_prefix="$findings/" "$corpus" \
        >"$log" 2>&1 &
    pid=$!
    while kill -0 "$pid" 2>/dev/null; do
        sleep 15
        status_line=$(grep -aE '^#[0-9]+' "$log" | tail -1 || true)
        if [ -n "$status_line" ]; then echo "  $format: $status_line"; fi
    done
    rc=0
    wait "$pid" || rc=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
    cov=$(grep -aoE 'cov: [0-9]+' "$log" | tail -1 | cut -d' ' -f2 || true)
    size=$(find "$corpus" -type f | wc -l)
    new=$(( $(find "$findings" -type f | wc -l) - before ))
    if [ "$rc" -ne 0 ] && [ "$new" -eq 0 ]; then
        echo "svogi fuzz: fuzz_$format exited with $rc and kept no finding; see $log" >&2
        new=1
    fi
    if [ "$new" -gt 0 ]; then
        found=1
        echo "  $format: FINDING, see $log and $findings/"
        grep -a -m3 -E 'svogi fuzz finding|ERROR: (AddressSanitizer|libFuzzer)|runtime error' "$log" | sed 's/^/    /' || true
    fi
    echo "| $format | $seconds | ${runs:-?} | ${rate:-?} | ${cov:-?} | $size | $new |" | tee -a "$summary"
done
echo
cat "$summary"
exit "$found"
