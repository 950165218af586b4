#!/usr/bin/env bash
# test.sh - set up (scripts/setup.sh) and run every test with ctest, then build the tree
# again with AddressSanitizer + UndefinedBehaviorSanitizer and run the tests of what the bus,
# the command line and the disk may throw at the programs (ctest label `security`,
# CMakeLists.txt) in that build, every report fatal (docs/security.md).
#
#   scripts/test.sh [BUILD_DIR]        (the sanitizer build goes to BUILD_DIR-asan)
#   EPI_SKIP_SANITIZE=1 scripts/test.sh   the suite only
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${1:-$here/build}"
"$here/scripts/setup.sh" "$build"
(cd "$build" && ctest --output-on-failure -j"$(nproc)" --timeout 600)
[ -n "${EPI_SKIP_SANITIZE:-}" ] && exit 0

asan="$build-asan"
cmake_args=(-S "$here" -B "$asan" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DEPI_SANITIZE=ON)
[ -n "${CI:-}" ] && cmake_args+=(-DEPI_WERROR=ON)
cmake "${cmake_args[@]}" >/dev/null
cmake --build "$asan" -j"$(nproc)" >/dev/null
echo "test.sh: sanitizer build in $asan; running ctest -L security"
cd "$asan"
LSAN_OPTIONS="suppressions=$here/tests/sanitizer.supp" \
ASAN_OPTIONS="abort_on_error=1:detect_leaks=1" \
UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1" \
EPI_FUZZ_SECONDS="${EPI_FUZZ_SECONDS:-20}" \
  ctest --output-on-failure -j"$(nproc)" --timeout 600 -L security
