#!/usr/bin/env bash
# The fuzzers (tests/fuzz/), under AddressSanitizer and UBSan, each for a bounded time from a
# copy of its committed seed corpus:
# - fuzz_kernels, the differential fuzzer: every usable kernel against the reference on
#   libFuzzer-made images and options (FUZZ_SECONDS, default 50);
# - fuzz_decode: the image reader on arbitrary bytes (FUZZ_DECODE_SECONDS, default 30).
# A difference, a broken promise of the reader or a sanitizer report fails the step and
# leaves the input in build-fuzz/crash-*.
set -euo pipefail
cd "$(dirname "$0")/../.."
start=$(date +%s)
scripts/install-deps.sh core fuzz
tests/fuzz/build.sh build-fuzz
echo "== 20-fuzz: built in $(( $(date +%s) - start )) s"
corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
cp tests/fuzz/corpus/* "$corpus"/
status=0
build-fuzz/fuzz_kernels -max_total_time="${FUZZ_SECONDS:-50}" -max_len=4096 -timeout=30 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/ "$corpus" \
  > build-fuzz/fuzz.log 2>&1 || status=$?
# libFuzzer's progress lines hidden; the report (or the final stats) shown.
grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse|INITED|RELOAD)' build-fuzz/fuzz.log | tail -60
echo "== 20-fuzz: kernels done in $(( $(date +%s) - start )) s, fuzzer exit status $status"
decode_corpus=$(mktemp -d)
trap 'rm -rf "$corpus" "$decode_corpus"' EXIT
cp tests/fuzz/decode_corpus/* "$decode_corpus"/
decode_status=0
build-fuzz/fuzz_decode -max_total_time="${FUZZ_DECODE_SECONDS:-30}" -max_len=4096 -timeout=30 \
  -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/ "$decode_corpus" \
  > build-fuzz/fuzz_decode.log 2>&1 || decode_status=$?
grep -vE '^#[0-9]+[[:space:]]+(NEW|REDUCE|pulse|INITED|RELOAD)' build-fuzz/fuzz_decode.log | tail -40
echo "== 20-fuzz: done in $(( $(date +%s) - start )) s, decoder fuzzer exit status $decode_status"
[ "$status" -eq 0 ] && [ "$decode_status" -eq 0 ]
