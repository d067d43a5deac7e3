# Sourced by the dataset scripts of this folder: the egotask binary, a work
# folder, and one table row a sequence ('egotask report' on it, then 'egotask
# eval traj' against its ground truth and the activity labels when it has them).
set -euo pipefail
# --help: the comment block at the top of the script.
case "${1:-}" in
  -h | --help) sed -n '2,/^[^#]/{/^#/s/^# \{0,1\}//p}' "$0"; exit 0 ;;
esac
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/../../.." && pwd)
BIN=${EGOTASK_BIN:-$ROOT/${EGOTASK_BUILD_DIR:-build}/bin/egotask}
SCRIPT=$(basename "$0")
[ -x "$BIN" ] || { echo "$SCRIPT: no egotask binary at $BIN (build first, or set EGOTASK_BIN)" >&2; exit 1; }
command -v python3 >/dev/null || { echo "$SCRIPT: python3 not found" >&2; exit 1; }
layout() { python3 "$ROOT/scripts/bench/datasets/layout.py" "$@"; }
WORK=${WORK:-$(mktemp -d -t egotask-dataset-XXXX)}
mkdir -p "$WORK"
WORK=$(cd "$WORK" && pwd)
# Options after "--" go to every 'egotask report' (e.g. --width 320, --camera pinhole-90).
REPORT_ARGS=()

# Splits "$@" at "--": the part before is echoed NUL-separated into ARGS, the
# part after goes to REPORT_ARGS.
split_args() {
  ARGS=()
  while (($#)); do
    if [ "$1" = "--" ]; then shift; REPORT_ARGS=("$@"); return; fi
    ARGS+=("$1"); shift
  done
}

# The lines above a table: the command, the machine, the date.
suite_preamble() {
  echo "\`scripts/bench/datasets/$SCRIPT $*\`"
  echo
  echo "Machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load average before: $(cut -d' ' -f1-3 /proc/loadavg); $(date -u '+%Y-%m-%d %H:%M UTC')"
  echo
  layout header
}

# suite_run NAME LAYOUT INPUT GT LABELS [report options...]
#   GT: a trajectory file (TUM, KITTI or EuRoC csv) or "-"; LABELS: start,end,class
#   intervals (layout.py read_intervals) or "-". Prints one table row.
suite_run() {
  local name=$1 kind=$2 input=$3 gt=$4 labels=$5
  shift 5
  local out=$WORK/$name eval_json=- label_json=-
  rm -rf "$out"
  if ! /usr/bin/time -f %e -o "$out.time" "$BIN" report "$input" -o "$out" --no-progress -q \
    "$@" "${REPORT_ARGS[@]}" 2>"$out.log"; then
    echo "| $name | $kind | failed: $(tail -n1 "$out.log") |"
    return 1
  fi
  if [ "$gt" != - ]; then
    if "$BIN" eval traj --gt "$gt" --est "$out/trajectory.txt" --json -o "$out/eval.json" \
      >/dev/null 2>"$out.eval.log"; then
      eval_json=$out/eval.json
    else
      echo "$SCRIPT: $name: eval traj failed: $(tail -n1 "$out.eval.log")" >&2
    fi
  fi
  if [ "$labels" != - ]; then
    layout egoseg-labels "$labels" "$out/segment.json" "$out/labels_eval.json" >/dev/null
    label_json=$out/labels_eval.json
  fi
  layout row "$name" "$kind" "$out" "$eval_json" "$label_json" "$(tail -n1 "$out.time")"
}
