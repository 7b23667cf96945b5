#!/usr/bin/env bash
# One CLI case: runs lp in a fresh directory and checks the exit code, a
# pattern in stderr (or stdout), and that no output file was left behind.
#   cli_case.sh LP RC PATTERN [--ini TEXT] [--absent FILE] -- ARGS...
# --ini writes TEXT (with \n escapes) to s.ini in the run directory;
# --file NAME TEXT writes any file the same way.
set -u
lp=$1 want_rc=$2 pattern=$3
shift 3
ini="" absent=() files=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  case $1 in
    --ini) ini=$2; shift 2 ;;
    --absent) absent+=("$2"); shift 2 ;;
    --file) files+=("$2" "$3"); shift 3 ;;
    *) echo "cli_case.sh: bad option $1" >&2; exit 2 ;;
  esac
done
shift
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 2
[ -n "$ini" ] && printf '%b\n' "$ini" > s.ini
for ((k = 0; k < ${#files[@]}; k += 2)); do
  text=${files[k+1]}
  [ "$text" = "<empty>" ] && text=""  # CMake drops empty arguments
  printf "%b" "$text" > "${files[k]}"
done
if [ "${1:-}" = sh ]; then "$@"; else "$lp" "$@"; fi > out.txt 2> err.txt
rc=$?
status=0
if [ "$rc" != "$want_rc" ]; then
  echo "FAIL: exit code $rc, want $want_rc"; status=1
fi
if ! grep -Eq -- "$pattern" err.txt out.txt; then
  echo "FAIL: output does not match: $pattern"; status=1
fi
for f in "${absent[@]}"; do
  if compgen -G "$f*" > /dev/null; then
    echo "FAIL: $f left on disk after a failed run"; status=1
  fi
done
echo "--- stderr:"; cat err.txt
[ $status = 0 ] && echo "ok: exit $rc, message matches"
exit $status
