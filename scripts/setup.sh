#!/usr/bin/env bash
# Installs the Debian packages egotask needs, then configures and builds it.
# Idempotent: when everything is installed and built, a second run only checks.
#
#   scripts/setup.sh                 # install (apt through sudo unless root) + build (Release, build/)
#   scripts/setup.sh --no-build      # install only
#   scripts/setup.sh --no-dev        # without the test tools (clang, libFuzzer)
set -euo pipefail

cd "$(dirname "$0")/.."

PACKAGES=(
  build-essential cmake ninja-build pkg-config ccache git
  libeigen3-dev libopencv-dev libceres-dev libsvm-dev nlohmann-json3-dev libcli11-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev
  libgtest-dev libgmock-dev
  ffmpeg          # ffprobe/ffmpeg: reference numbers in tests and benchmarks only
  chromium chromium-driver curl  # the report page test in a headless browser (tests/report_browser_test.cc)
  python3         # the dependency-table check (scripts/lint/dependency_table.py) and bench scripts
)
# Test and development tools: clang with its sanitizer and libFuzzer runtimes
# (scripts/fuzz.sh), time (peak RSS in scripts/bench/long_run.sh).
DEV_PACKAGES=(clang libclang-rt-14-dev time)

build=1
dev=1
for arg in "$@"; do
  case "$arg" in
    --no-build) build=0 ;;
    --no-dev) dev=0 ;;
    -h|--help) sed -n '2,8p' "$0"; exit 0 ;;
    *) echo "setup.sh: unknown option $arg" >&2; exit 2 ;;
  esac
done

if ((dev)); then PACKAGES+=("${DEV_PACKAGES[@]}"); fi
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if ((${#missing[@]})); then
  echo "setup.sh: installing ${missing[*]}"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  $SUDO apt-get update -q
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -q --no-install-recommends "${missing[@]}"
else
  echo "setup.sh: all ${#PACKAGES[@]} packages are installed"
fi

if ((build)); then
  scripts/build.sh
fi
