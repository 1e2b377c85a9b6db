#!/usr/bin/env bash
# make fuzz: builds the libFuzzer harnesses of fuzz/ with clang (ASan + UBSan) in build-fuzz/ and
# runs each for FUZZ_SECONDS (default 60) from the committed seed corpus, then prints a table of
# executions, coverage and findings. A crash, a leak, a timeout > 1 s, an allocation > 1 GB or an
# escaped non-UserError exception fails the run; the input is kept in build-fuzz/findings/.
# Usage: scripts/fuzz.sh [SECONDS] [HARNESS ...]; FUZZ_SEED=N fixes libFuzzer's seed (CI: 1), 0 = random;
# FUZZ_RUNS=N stops a harness after N executions if that comes before SECONDS (the 1M-run target).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
seconds=${1:-${FUZZ_SECONDS:-60}}
shift || true
harnesses=("$@")
[ ${#harnesses[@]} -gt 0 ] || harnesses=(npy npz bvh h5 config checkpoint stream_frame session_options serve)
build="$root/build-fuzz"
cmake -S "$root/fuzz" -B "$build" -DCMAKE_CXX_COMPILER=clang++ > /dev/null
cmake --build "$build" -j 2 > "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
mkdir -p "$build/findings"
printf '%-14s %8s %12s %10s %8s %8s  %s\n' harness seconds executions "exec/s" cov ft result
status=0
for h in "${harnesses[@]}"; do
  work="$build/corpus/$h"
  mkdir -p "$work"
  dict=()
  [ -f "$root/fuzz/$h.dict" ] && dict=(-dict="$root/fuzz/$h.dict")
  # HDF5 itself mallocs what a corrupt header says and handles the failure (it returns an error,
  # which we report): for h5 only, absurd allocations return null instead of stopping the run, and
  # the 2 GB RSS limit still catches ours. Under ASan any allocation over 64 MB fails at once
  # (a C malloc returns null, a C++ new stops the run): HDF5 asks 654 MB or 1.4 GB for a corrupt
  # object header and ASan spends 3 to 7 s mapping and unmapping it, a false timeout (glibc's lazy
  # mmap costs nothing: same time and RSS as a valid file). A 6 KB input that makes our reader ask
  # 64 MB is a finding worth reading anyway. fuzz/asan.supp and fuzz/lsan.supp hold
  # HDF5's own bugs.
  limits=(-malloc_limit_mb=1024)
  null=0
  asan_h5=""
  if [ "$h" = h5 ]; then limits=(-malloc_limit_mb=1000000000); null=1; asan_h5=":max_allocation_size_mb=64"; fi
  # Readers whose limits sit past libFuzzer's default input size (4 KB from a small corpus): a BVH's
  # frame cap and the lazy tokenizer, an npy version-2 header of hundreds of KB (the old regex's
  # stack overflow). The others keep libFuzzer's default.
  max_len=()
  case "$h" in bvh | npy) max_len=(-max_len=262144) ;; esac
  # The server harness: its network and compute threads allocate across inputs, so libFuzzer's
  # per-input leak check (run whenever an input's mallocs and frees differ) would stop the world to
  # scan the heap after nearly every input: 90 inputs/s instead of 2,400. LeakSanitizer still checks
  # the whole process at exit.
  [ "$h" = serve ] && max_len+=(-detect_leaks=0)
  log="$build/$h.log"
  started=$(date +%s)
  set +e
  (cd "$build/findings" && ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=$null:suppressions="$root/fuzz/asan.supp$asan_h5" LSAN_OPTIONS=suppressions="$root/fuzz/lsan.supp" \
     "$build/fuzz_$h" "${dict[@]}" "${max_len[@]}" -max_total_time="$seconds" -timeout=1 -rss_limit_mb=2048 "${limits[@]}" \
     -seed="${FUZZ_SEED:-0}" -runs="${FUZZ_RUNS:--1}" -print_final_stats=1 -artifact_prefix="$build/findings/$h-" "$work" "$root/fuzz/corpus/$h" > "$log" 2>&1)
  rc=$?
  set -e
  elapsed=$(( $(date +%s) - started ))
  runs=$(grep -o 'stat::number_of_executed_units: [0-9]*' "$log" | awk '{print $2}' | tail -1)
  speed=$(( ${runs:-0} / (elapsed > 0 ? elapsed : 1) ))
  cov=$(grep -o 'cov: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  ft=$(grep -o 'ft: [0-9]*' "$log" | tail -1 | awk '{print $2}')
  result=ok
  if [ $rc -ne 0 ]; then
    result="FOUND (exit $rc): $( (grep -m1 -E 'ERROR|CHECK failed|fuzz: not a UserError|SUMMARY' "$log" || echo 'see the log') | cut -c1-100)"
    status=1
  fi
  printf '%-14s %8s %12s %10s %8s %8s  %s\n' "$h" "$elapsed" "${runs:-?}" "${speed:-?}" "${cov:-?}" "${ft:-?}" "$result"
done
echo "logs: $build/<harness>.log; crashing inputs: $build/findings/"
exit $status
