#!/usr/bin/env bash
# activegaze's command line refuses bad numbers and outputs before any window opens: nan, inf,
# hex and out-of-range values (--speed nan aborted; --quit-after nan or 1e10 never quit).
set -euo pipefail
app=${1:?usage: gui_options_test.sh ACTIVEGAZE}
export QT_QPA_PLATFORM=offscreen XDG_RUNTIME_DIR=/tmp
fail() { echo "FAIL: $*"; exit 1; }
expect_error() {
  local needle=$1; shift
  set +e
  out=$(timeout 120 "$app" "$@" 2>&1)
  code=$?
  set -e
  [ "$code" -eq 2 ] || fail "exit code $code for $*: $out"
  echo "$out" | grep -q -- "$needle" || fail "no '$needle' in: $out"
}
for v in nan inf -1 0x10 1e3 2x ""; do expect_error "--speed needs a number" --speed "$v"; done
for v in nan 1e10 -1 inf 0x10 1,5; do expect_error "--quit-after needs a number" --quit-after "$v"; done
expect_error "does not exist" --quit-after 1 --screenshot /nonexistent/dir/shot.png
echo "gui options: ok"
