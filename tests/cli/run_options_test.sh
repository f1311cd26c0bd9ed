#!/usr/bin/env bash
# activegaze-cli run: --telemetry writes the per-frame CSV with the attention columns and no
# images; --set applies an engine parameter and rejects an unknown key, a bad number and a value
# out of range with a message naming it (exit code 2); --help lists every command's options.
set -euo pipefail
cli=${1:?usage: run_options_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" run --scenario "$resources/scenarios/look_at_cup.json" --telemetry "$tmp/t.csv" \
  --set behaviour.person.gain_per_s=8,behaviour.lost_hold_s=1.5 --report "$tmp/r.json" >/dev/null 2>&1
header=$(head -1 "$tmp/t.csv")
case "$header" in
  *",zdf,p_o_left,p_o_right,left_x_px,left_y_px,right_x_px,right_y_px,person_x_m,person_y_m,person_z_m") ;;
  *) echo "unexpected header: $header"; exit 1 ;;
esac
rows=$(($(wc -l < "$tmp/t.csv") - 1))
[ "$rows" -eq 600 ] || { echo "expected 600 frames, got $rows"; exit 1; }
if ls "$tmp" | grep -q png; then echo "--telemetry wrote images"; exit 1; fi
grep -q '"success_rate": 1' "$tmp/r.json" || { echo "the run did not find the cup"; exit 1; }
expect_error() {
  local needle=$1; shift
  set +e
  out=$("$cli" run --scenario "$resources/scenarios/look_at_cup.json" --report "$tmp/x.json" "$@" 2>&1)
  code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "exit code $code for $*"; exit 1; }
  grep -q -- "$needle" <<<"$out" || { echo "no '$needle' in: $out"; exit 1; }
}
expect_error "unknown parameter" --set no.such.key=1
expect_error "not a number" --set behaviour.lost_hold_s=abc
expect_error "outside" --set behaviour.lost_hold_s=99
expect_error "KEY=VALUE" --set behaviour.lost_hold_s
help=$("$cli" --help)
for command in kinematics landmarks render run replay attend track-face skin-chart live emulate; do
  grep -qE "^$command( DIR)? options" <<<"$help" || { echo "--help has no '$command options'"; exit 1; }
done
echo "run options: ok"
