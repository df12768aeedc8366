#!/usr/bin/env bash
# Runs a command as a user would and checks what the user sees.
#   expect.sh CODE REGEX [--absent PATH]... [--present PATH]... -- COMMAND...
# CODE: the exit status; REGEX: an extended regex that stdout+stderr must
# match (".*" for any; CMake drops empty arguments); --absent: a file that must not exist afterwards (no
# partial output); --present: a file that must exist afterwards.
set -u
code=$1
regex=$2
shift 2
absent=()
present=()
while [ $# -gt 0 ] && [ "$1" != "--" ]; do
  case $1 in
    --absent) absent+=("$2"); shift 2 ;;
    --present) present+=("$2"); shift 2 ;;
    *) echo "expect.sh: unknown option $1" >&2; exit 99 ;;
  esac
done
shift
for f in "${absent[@]}" "${present[@]}"; do rm -f "$f"; done
output=$("$@" 2>&1)
status=$?
fail=0
if [ "$status" -ne "$code" ]; then
  echo "exit status $status, expected $code"; fail=1
fi
if [ -n "$regex" ] && ! grep -Eq -- "$regex" <<<"$output"; then
  echo "output does not match: $regex"; fail=1
fi
for f in "${absent[@]}"; do
  [ -e "$f" ] && { echo "file should not exist: $f"; fail=1; }
  # No temporary leftovers beside it either.
  ls -a "$(dirname "$f")" 2>/dev/null | grep -q "^\.$(basename "$f").tmp-" && { echo "temporary file left beside $f"; fail=1; }
done
for f in "${present[@]}"; do [ -s "$f" ] || { echo "file missing or empty: $f"; fail=1; }; done
if [ $fail -ne 0 ]; then
  echo "--- command: $*"
  echo "--- output:"
  echo "$output"
fi
exit $fail
