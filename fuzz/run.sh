#!/usr/bin/env bash
# Fuzzes the case-file parser and validator for a bounded time (default 60 s):
#
#   fuzz/run.sh            # 60 s
#   fuzz/run.sh 300        # 5 min
#   fuzz/run.sh 60 -jobs=2 -workers=2   # extra arguments go to libFuzzer
#
# Builds build-fuzz/case_parser_fuzzer if needed (fuzz/build.sh), seeds the corpus
# build-fuzz/corpus with examples/*.toml, tests/io/cases/*.toml and fuzz/seeds/*.toml
# (kept between runs, so coverage accumulates), uses the TOML dictionary fuzz/case.dict,
# and stops at the time limit. Inputs are limited to MAX_LEN bytes (default 4096), one
# input may take at most TIMEOUT seconds (default 10; longer counts as a hang) and
# RSS_MB of memory (default 2048). Exit status 0: no crash, hang, leak or uncaught
# exception; otherwise non-zero, with the reproducer in build-fuzz/artifacts/
# (rerun one with: build-fuzz/case_parser_fuzzer build-fuzz/artifacts/crash-...).
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_TOTAL=${1:-60}
shift || true
BUILD_DIR=${BUILD_DIR:-build-fuzz}
FUZZER=$BUILD_DIR/case_parser_fuzzer
if [ ! -x "$FUZZER" ] || [ fuzz/case_parser_fuzzer.cpp -nt "$FUZZER" ] || [ fuzz/build.sh -nt "$FUZZER" ] || \
   [ -n "$(find include/slidebeam -name '*.hpp' -newer "$FUZZER" 2>/dev/null | head -1)" ]; then
  fuzz/build.sh
fi
CORPUS=$BUILD_DIR/corpus
ARTIFACTS=$BUILD_DIR/artifacts
mkdir -p "$CORPUS" "$ARTIFACTS"
for f in examples/*.toml tests/io/cases/*.toml fuzz/seeds/*.toml; do
  [ -f "$f" ] && cp "$f" "$CORPUS/seed-$(basename "$(dirname "$f")")-$(basename "$f")"
done
export ASAN_OPTIONS="detect_leaks=1:${ASAN_OPTIONS:-}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:${UBSAN_OPTIONS:-}"
echo "fuzzing the case parser for ${SECONDS_TOTAL} s (corpus $CORPUS, artifacts $ARTIFACTS)"
"$FUZZER" "$CORPUS" -dict=fuzz/case.dict -max_total_time="$SECONDS_TOTAL" \
  -max_len="${MAX_LEN:-4096}" -timeout="${TIMEOUT:-10}" -rss_limit_mb="${RSS_MB:-2048}" \
  -artifact_prefix="$ARTIFACTS/" -print_final_stats=1 "$@"
