#!/usr/bin/env bash
# activegaze-cli track-face on rendered frames: one CSV row per frame with the documented columns,
# the face tracked on every frame; missing input and a bad --gaze-source for run are usage errors
# (exit code 2) that say what is wrong.
set -euo pipefail
cli=${1:?usage: track_face_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
"$cli" render --scenario "$resources/scenarios/head_pose_sweep.json" --frames 12 --out "$tmp/r" >/dev/null 2>&1
mkdir "$tmp/left"
mv "$tmp"/r/left_*.png "$tmp/left/"
"$cli" track-face --images "$tmp/left" --out "$tmp/track.csv" >/dev/null 2>&1
header=$(head -1 "$tmp/track.csv")
expected="frame,state,face_x,face_y,face_w,face_h,right_eye_outer_x,right_eye_outer_y,right_eye_inner_x,right_eye_inner_y,left_eye_inner_x,left_eye_inner_y,left_eye_outer_x,left_eye_outer_y,mouth_right_x,mouth_right_y,mouth_left_x,mouth_left_y,yaw_deg,pitch_deg,roll_deg,confidence"
[ "$header" = "$expected" ] || { echo "unexpected header: $header"; exit 1; }
rows=$(($(wc -l < "$tmp/track.csv") - 1))
[ "$rows" -eq 12 ] || { echo "expected 12 rows, got $rows"; exit 1; }
tracking=$(grep -c ',tracking,' "$tmp/track.csv" || true)
[ "$tracking" -eq 12 ] || { echo "tracked on $tracking of 12 frames"; cat "$tmp/track.csv"; exit 1; }
expect_usage_error() {
  local needle=$1; shift
  set +e
  out=$("$cli" "$@" 2>&1)
  code=$?
  set -e
  [ "$code" -eq 2 ] || { echo "exit code $code for $*"; exit 1; }
  grep -q -- "$needle" <<<"$out" || { echo "no '$needle' in: $out"; exit 1; }
}
expect_usage_error "track-face needs" track-face --out "$tmp/x.csv"
expect_usage_error "gaze-source" run --scenario "$resources/scenarios/look_at_cup.json" \
  --gaze-source telepathy --report "$tmp/x.json"
set +e
out=$("$cli" track-face --images "$tmp/nowhere" --out "$tmp/x.csv" 2>&1)
code=$?
set -e
[ "$code" -eq 1 ] && grep -q "not a folder" <<<"$out" || { echo "missing folder: $code $out"; exit 1; }
echo "track-face: ok"
