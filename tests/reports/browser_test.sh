#!/usr/bin/env bash
# Runs check_report.js on a report page, saving a screenshot; exit 77 (a
# skip) with the reason where node, chromium or playwright-core is missing.
#   browser_test.sh INDEX.html SCREENSHOT.png CHECK_REPORT_OPTION...
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
page=$1
shot=$2
shift 2
command -v node >/dev/null 2>&1 || { echo "SKIP: no node (scripts/setup.sh installs nodejs)"; exit 77; }
rm -f "$shot"
node "$here/check_report.js" "$page" --screenshot "$shot" "$@"
code=$?
[ "$code" -ne 0 ] || [ -s "$shot" ] || { echo "FAIL: no screenshot $shot"; exit 1; }
[ "$code" -ne 0 ] || echo "screenshot: $shot"
exit $code
