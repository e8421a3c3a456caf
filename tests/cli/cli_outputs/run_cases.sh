#!/bin/sh
# Runs every case of cases.txt through a `pathrail` binary and compares, byte for byte, what it
# produced (exit code, stdout, stderr, and every file and folder it wrote into the case's output
# folder) against expected/<case>/, recorded with the build from before the source restructuring.
#
#   sh tests/cli/cli_outputs/run_cases.sh [options] PATHRAIL
#     --root DIR      run the commands from DIR (default: the repository holding this script); the
#                     inputs in cases.txt are relative to it, so outputs name the same relative paths
#     --expected DIR  expected results (default: expected/ next to this script)
#     --work DIR      scratch folder (default: ${TMPDIR:-/tmp}/pathrail-cli-outputs.PID); emptied first
#                     when it is empty or an earlier run's; removed when every case matches
#     --only NAME     run just that case (may be repeated)
#     --update        record: write expected/<case>/ from this binary instead of comparing (also
#                     PATHRAIL_CLI_OUTPUTS_UPDATE=1); without --only every recorded case is
#                     removed first, so expected/ holds exactly the cases of cases.txt
#
# Exit 0 when every case matches, 1 when some differ (the first difference of each is printed:
# case, file, byte offset), 2 on bad usage. Needs only sh, cmp, diff, sed, grep, find, sort.
#
# The case file format is described at the top of cases.txt.

set -u
LC_ALL=C
export LC_ALL

script_dir=$(cd "$(dirname "$0")" && pwd -P) || exit 2
root=$(cd "$script_dir/../../.." && pwd -P) || exit 2
expected=$script_dir/expected
cases=$script_dir/cases.txt
work=
update=${PATHRAIL_CLI_OUTPUTS_UPDATE:-0}
only=
bin=

usage() {
  echo "usage: sh run_cases.sh [--root DIR] [--expected DIR] [--work DIR] [--only NAME]... [--update] PATHRAIL" >&2
  exit 2
}

while [ $# -gt 0 ]; do
  case $1 in
    --root) [ $# -ge 2 ] || usage; root=$2; shift 2 ;;
    --expected) [ $# -ge 2 ] || usage; expected=$2; shift 2 ;;
    --work) [ $# -ge 2 ] || usage; work=$2; shift 2 ;;
    --only) [ $# -ge 2 ] || usage; only="$only $2 "; shift 2 ;;
    --update) update=1; shift ;;
    -*) usage ;;
    *) [ -z "$bin" ] || usage; bin=$1; shift ;;
  esac
done
[ -n "$bin" ] || usage
case $bin in /*) ;; *) bin=$(pwd -P)/$bin ;; esac
[ -x "$bin" ] || { echo "run_cases.sh: $bin is not an executable" >&2; exit 2; }
[ -f "$cases" ] || { echo "run_cases.sh: $cases is missing" >&2; exit 2; }
root=$(cd "$root" && pwd -P) || exit 2
case $expected in /*) ;; *) expected=$(pwd -P)/$expected ;; esac
[ -n "$work" ] || work=${TMPDIR:-/tmp}/pathrail-cli-outputs.$$
case $work in /*) ;; *) work=$(pwd -P)/$work ;; esac
[ "$update" = 0 ] || [ "$update" = 1 ] || update=1

# The scratch folder is only ever emptied when it is this script's (marker file) or empty.
if [ -d "$work" ] && [ ! -f "$work/.run_cases.work" ] && [ -n "$(ls -A "$work")" ]; then
  echo "run_cases.sh: $work exists and is not a scratch folder of this script; give another --work" >&2
  exit 2
fi
rm -rf "$work" && mkdir -p "$work" && : >"$work/.run_cases.work" ||
  { echo "run_cases.sh: cannot create $work" >&2; exit 2; }
mkdir -p "$expected" || exit 2
if [ "$update" = 1 ] && [ -z "$only" ]; then
  for d in "$expected"/*; do
    if [ -d "$d" ] && [ -f "$d/exit_code" ]; then rm -rf "$d" || exit 2; fi
  done
fi
cd "$root" || exit 2

# replace STRING TOKEN REPLACEMENT: sets $replaced to STRING with every TOKEN replaced, literally.
replace() {
  r_s=$1 replaced=
  while :; do
    case $r_s in
      *"$2"*) replaced=$replaced${r_s%%"$2"*}$3; r_s=${r_s#*"$2"} ;;
      *) break ;;
    esac
  done
  replaced=$replaced$r_s
}

# run_case NAME ARGS: runs the steps of one case into $work/NAME/, laid out as expected/NAME/:
# exit_code, stdout, stderr, files.list and files/ (the case's {out} folder, removed when empty).
run_case() {
  rc_dir=$work/$1
  rc_out=$rc_dir/files
  mkdir -p "$rc_out" || return 1
  : >"$rc_dir/exit_code"
  : >"$rc_dir/stdout"
  : >"$rc_dir/stderr"
  rc_rest="$2 ;"
  set -f
  set --
  for rc_w in $rc_rest; do
    if [ "$rc_w" = ";" ]; then
      "$bin" "$@" </dev/null >>"$rc_dir/stdout" 2>>"$rc_dir/stderr"
      echo $? >>"$rc_dir/exit_code"
      set --
      continue
    fi
    replace "$rc_w" "{out}" "$rc_out"
    replace "$replaced" "{data}" "."
    set -- "$@" "$replaced"
  done
  set +f
  # The absolute {out} folder becomes "{out}" again in stdout and stderr (never in the files the
  # tool wrote); when neither names it, neither is rewritten.
  if grep -F -q -e "$rc_out" "$rc_dir/stdout" "$rc_dir/stderr"; then
    rc_pattern=$(printf '%s\n' "$rc_out" | sed -e 's/[]\/$*.^[]/\\&/g')
    for rc_f in "$rc_dir/stdout" "$rc_dir/stderr"; do
      sed -e "s/$rc_pattern/{out}/g" "$rc_f" >"$rc_f.n" && mv "$rc_f.n" "$rc_f" || return 1
    done
  fi
  # Every folder and file the case wrote, sorted, one "d ./x" or "f ./x" a line.
  if rmdir "$rc_out" 2>/dev/null; then
    : >"$rc_dir/files.list"
  else
    (cd "$rc_out" && find . ! -name . \( -type d -exec printf 'd %s\n' {} + -o -type f -exec printf 'f %s\n' {} + \
                                       -o -exec printf '? %s\n' {} + \) | sort) >"$rc_dir/files.list" || return 1
  fi
}

# first_difference EXPECTED ACTUAL LABEL: prints where two files first differ; 0 when equal.
first_difference() {
  if [ ! -f "$1" ]; then
    echo "  $3: missing in expected/ ($1)"
    return 1
  fi
  if [ ! -f "$2" ]; then
    echo "  $3: not written by this build"
    return 1
  fi
  fd_cmp=$(cmp -- "$1" "$2" 2>&1) && return 0
  case $fd_cmp in
    *EOF*) echo "  $3: $(wc -c <"$1" | tr -d ' ') bytes expected, $(wc -c <"$2" | tr -d ' ') now, equal up to the shorter ($fd_cmp)" ;;
    *) fd_off=$(printf '%s\n' "$fd_cmp" | sed -n 's/.*differ: [a-z]* \([0-9][0-9]*\).*/\1/p')
       echo "  $3: first difference at byte offset $((${fd_off:-1} - 1)) ($fd_cmp)" ;;
  esac
  # A few lines of context when both are text (diff of expected vs now).
  if grep -q -I . "$1" 2>/dev/null && grep -q -I . "$2" 2>/dev/null; then
    diff -- "$1" "$2" | head -n 12 | sed 's/^/    /'
  fi
  return 1
}

# check_case NAME: 0 when $work/NAME equals $expected/NAME; otherwise prints the differences.
check_case() {
  cc_exp=$expected/$1
  cc_got=$work/$1
  # Fast path: identical trees (an empty folder written by the case is not kept by git, so a case
  # that writes one always takes the detailed path below).
  diff -r -q -- "$cc_exp" "$cc_got" >/dev/null 2>&1 && return 0
  if [ ! -d "$cc_exp" ]; then
    echo "  no expected results in $cc_exp (record them with --update)"
    return 1
  fi
  cc_bad=0
  for cc_f in exit_code stdout stderr files.list; do
    first_difference "$cc_exp/$cc_f" "$cc_got/$cc_f" "$cc_f" || cc_bad=1
  done
  # Every file either side (a missing or extra one shows in files.list above, too).
  for cc_f in $(sed -n 's/^f \.\///p' "$cc_exp/files.list" "$cc_got/files.list" | sort -u); do
    first_difference "$cc_exp/files/$cc_f" "$cc_got/files/$cc_f" "file {out}/$cc_f" || cc_bad=1
  done
  return $cc_bad
}

total=0
failed=0
failed_names=
seen=" "
line_number=0
while IFS= read -r line || [ -n "$line" ]; do
  line_number=$((line_number + 1))
  case $line in '#'* | '') continue ;; esac
  case $line in *'|'*) ;; *) echo "cases.txt:$line_number: expected 'name | args'" >&2; exit 2 ;; esac
  name=${line%%|*}
  args=${line#*|}
  set -f
  set -- $name
  set +f
  [ $# -eq 1 ] || { echo "cases.txt:$line_number: the name must be one word" >&2; exit 2; }
  name=$1
  case $name in *[!A-Za-z0-9_.-]*) echo "cases.txt:$line_number: bad case name '$name'" >&2; exit 2 ;; esac
  case $seen in *" $name "*) echo "cases.txt:$line_number: duplicate case '$name'" >&2; exit 2 ;; esac
  seen="$seen$name "
  if [ -n "$only" ]; then
    case $only in *" $name "*) ;; *) continue ;; esac
  fi
  total=$((total + 1))
  run_case "$name" "$args" || { echo "run_cases.sh: cannot run case $name" >&2; exit 2; }
  if [ "$update" = 1 ]; then
    rm -rf "$expected/$name" && cp -R "$work/$name" "$expected/$name" ||
      { echo "run_cases.sh: cannot record case $name" >&2; exit 2; }
    echo "recorded $name"
  else
    if ! check_case "$name" >"$work/report"; then
      failed=$((failed + 1))
      failed_names="$failed_names $name"
      echo "DIFFERS: case $name (cases.txt:$line_number): pathrail${args}"
      cat "$work/report"
    fi
  fi
done <"$cases"

if [ -n "$only" ]; then
  for o in $only; do
    case $seen in *" $o "*) ;; *) echo "run_cases.sh: no case named '$o'" >&2; exit 2 ;; esac
  done
fi

if [ "$update" = 1 ]; then
  echo "recorded $total cases into $expected"
  rm -rf "$work"
  exit 0
fi
if [ -z "$only" ]; then
  # A recorded case that cases.txt no longer lists is stale.
  for d in "$expected"/*; do
    [ -d "$d" ] || continue
    case $seen in
      *" ${d##*/} "*) ;;
      *) echo "DIFFERS: expected/${d##*/} has no case in cases.txt (stale: rerun with --update)"
         failed=$((failed + 1)) failed_names="$failed_names expected/${d##*/}" ;;
    esac
  done
fi
if [ "$failed" -ne 0 ]; then
  echo "FAILED: $failed of $total cases differ:$failed_names (this build's outputs are kept in $work)"
  exit 1
fi
echo "all $total cases byte-identical"
rm -rf "$work"
exit 0
