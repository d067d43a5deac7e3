#!/usr/bin/env bash
# Sanitizer runs of the test suite (docs/reliability.md has the results):
#
#   scripts/sanitize.sh asan   # ASan + UBSan build in build-asan/, the whole suite
#                              # (.ci/run runs both; with $EGOTASK_TEST_CACHE the
#                              # tests read the inputs a plain run rendered)
#   scripts/sanitize.sh tsan   # ThreadSanitizer build in build-tsan/, the engine's
#                              # threaded tests (mapping worker, row stripes, --threads 2)
#
# Extra arguments go to ctest (e.g. -R bad_input). A sanitizer report fails the
# test: the runtime options below make any report fatal and give the process an
# exit code no command of egotask uses (ASan 86, UBSan 87, TSan 88), so the
# end-to-end tests, which check exit codes and stderr, see it too.
set -euo pipefail
cd "$(dirname "$0")/.."
mode=${1:-}
shift || true
JOBS=${EGOTASK_JOBS:-2}
export CCACHE_BASEDIR=${CCACHE_BASEDIR:-$PWD}
supp="$PWD/scripts/sanitizer"
# -O1: with instrumentation, -O3 takes some three times longer to compile (the
# whole build is the cost of a sanitizer run on a 2-core machine) for a run
# time that the instrumentation dominates anyway.
OPT=${EGOTASK_SANITIZE_OPT:--O1 -DNDEBUG}

case "$mode" in
  asan)
    BUILD_DIR=${EGOTASK_BUILD_DIR:-build-asan}
    if [ ! -f "$BUILD_DIR/build.ninja" ]; then
      cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_FLAGS_RELEASE="$OPT" -DEGOTASK_SANITIZE=ON >/dev/null
    fi
    cmake --build "$BUILD_DIR" -j "$JOBS"
    export ASAN_OPTIONS="exitcode=86:abort_on_error=0:detect_leaks=1:detect_stack_use_after_return=0:suppressions=$supp/asan.supp"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
    export UBSAN_OPTIONS="exitcode=87:halt_on_error=1:print_stacktrace=1:suppressions=$supp/ubsan.supp"
    # Sanitized code runs several times slower: tests that wait on the clock scale their waits.
    export EGOTASK_TEST_TIME_SCALE=${EGOTASK_TEST_TIME_SCALE:-4}
    cd "$BUILD_DIR"
    ctest --output-on-failure -j "$JOBS" -LE slow "$@"
    ;;
  tsan)
    BUILD_DIR=${EGOTASK_BUILD_DIR:-build-tsan}
    if [ ! -f "$BUILD_DIR/build.ninja" ]; then
      cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_FLAGS_RELEASE="$OPT" -DEGOTASK_TSAN=ON >/dev/null
    fi
    tests=(vo_depth_mapper_test tests_egomotion_test tests_determinism_cli_test)
    cmake --build "$BUILD_DIR" -j "$JOBS" --target egotask "${tests[@]}"
    export TSAN_OPTIONS="exitcode=88:halt_on_error=1:second_deadlock_stack=1:suppressions=$supp/tsan.supp"
    export EGOTASK_TEST_TIME_SCALE=${EGOTASK_TEST_TIME_SCALE:-8}
    # Left out, as the longest under TSan with nothing more to show: the
    # report's determinism test (--threads 1 only: nothing of ours runs
    # concurrently) and three of egomotion_test's five walks (the same
    # tracker-and-mapper interplay as the street walk kept; the glance keeps
    # relocalisation against older keyframes), and the loop corrections' two
    # 360-frame runs (375 s under TSan; what they add runs after the frames,
    # in Finish, on one thread).
    export GTEST_FILTER=${GTEST_FILTER:--DeterminismTest.ReportGivesTheSameBytes:EgomotionTest.StreetWalkWithBlurIsTrackedWithoutBreaks:EgomotionTest.CorridorWalkIsTrackedWithoutBreaks:EgomotionTest.ABlankStretchIsBridgedWithoutABreak:EgomotionTest.LoopCorrectionsLeaveNoStepBetweenFrames}
    cd "$BUILD_DIR"
    ctest --output-on-failure -j "$JOBS" -R '^(vo/depth_mapper_test|tests/egomotion_test|tests/determinism_cli_test)$' "$@"
    ;;
  *)
    sed -n '2,13p' "$0"
    exit 2
    ;;
esac
