#!/usr/bin/env bash
# activegaze-cli run --camera / --right-camera / --kinematics, --head's calibration, and replay
# --camera / --right-camera / --kinematics: the engine runs on the given files (the report names
# them as engine_camera, engine_right_camera and engine_kinematics) while the simulator renders
# with the scenario's truth. Two unlike cameras: the engine on the two true models does exactly
# what it does on the scenario's truth, and on the left model for both it does not. A malformed
# file, a camera model given as the kinematics, a camera of another resolution or zoom range: a
# clear error naming the file, exit non-zero, and nothing written (no report, no recording folder).
set -euo pipefail
cli=${1:?usage: engine_calibration_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=$(cd "${2:?}" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# look_at_cup shortened to 1.5 s: the engine starts, nothing is searched yet (short and enough to
# show which files it ran on).
sed -e 's/"duration_s": 20.0/"duration_s": 1.5/' "$resources/scenarios/look_at_cup.json" \
  > "$tmp/short.json"
grep -q '"duration_s": 1.5' "$tmp/short.json" || fail "could not shorten the scenario"
camera="$resources/cameras/default_320x240.yml"
[ -f "$camera" ] || fail "no shipped camera $camera"

# A head kinematics file as the calibration writes it: the simulator's head with a 1 % longer
# baseline and a small mounting rotation.
cat > "$tmp/head_kinematics.yml" <<'YAML'
%YAML:1.0
---
model: activegaze_head_kinematics
baseline_m: 0.303
tilt_above_pan_m: 0.1
vergence_forward_m: 0.0
left_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0.5, 0. ]
right_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
YAML

# Good files: the run goes through and the report names them.
"$cli" run --scenario "$tmp/short.json" --camera "$camera" --kinematics "$tmp/head_kinematics.yml" \
  --report "$tmp/r.json" 2> "$tmp/run.log" || { cat "$tmp/run.log"; fail "the run with good files failed"; }
grep -q "\"engine_camera\": \"$camera\"" "$tmp/r.json" || fail "the report does not name --camera"
grep -q "\"engine_kinematics\": \"$tmp/head_kinematics.yml\"" "$tmp/r.json" \
  || fail "the report does not name --kinematics"
frames=$(grep -o '"frames": [0-9]*' "$tmp/r.json" | awk '{print $2}')
[ "$frames" -eq 45 ] || fail "expected 45 frames in 1.5 s, got $frames"
# Without them: the scenario's truth.
"$cli" run --scenario "$tmp/short.json" --report "$tmp/plain.json" 2>/dev/null || fail "plain run failed"
grep -q '"engine_camera": "scenario"' "$tmp/plain.json" || fail "plain run: engine_camera not scenario"
grep -q '"engine_kinematics": "scenario"' "$tmp/plain.json" || fail "plain run: engine_kinematics not scenario"

# expect_error NEEDLE ARGS...: exit 1 or 2, NEEDLE in the message, no report and no recording.
expect_error() {
  local needle=$1; shift
  rm -rf "$tmp/x.json" "$tmp/rec"
  set +e
  out=$("$cli" "$@" 2>&1)
  code=$?
  set -e
  { [ "$code" -eq 1 ] || [ "$code" -eq 2 ]; } || fail "exit code $code for $*: $out"
  grep -q -- "$needle" <<<"$out" || fail "no '$needle' in: $out"
  [ ! -e "$tmp/x.json" ] || fail "a report was written for $*"
  [ ! -e "$tmp/rec" ] || fail "a recording folder was made for $*"
}
run_bad() { expect_error "$1" run --scenario "$tmp/short.json" --record "$tmp/rec" --report "$tmp/x.json" "${@:2}"; }

# Malformed kinematics: the file and the field named.
sed -e 's/baseline_m: 0.303/baseline_m: 3.5/' "$tmp/head_kinematics.yml" > "$tmp/wide.yml"
run_bad "$tmp/wide.yml: field 'baseline_m'" --kinematics "$tmp/wide.yml"
sed -e 's/rotation_deg: \[ 0., 0.5, 0. \]/rotation_deg: [ 0., 0.5 ]/' "$tmp/head_kinematics.yml" > "$tmp/short_list.yml"
run_bad "$tmp/short_list.yml: field 'left_camera.rotation_deg' must be a list of 3 numbers" \
  --kinematics "$tmp/short_list.yml"
printf '%%YAML:1.0\n---\nmodel: activegaze_head_kinematics\nbaseline_m: [ 0.3\n' > "$tmp/broken.yml"
run_bad "$tmp/broken.yml" --kinematics "$tmp/broken.yml"
run_bad "$tmp/missing.yml" --kinematics "$tmp/missing.yml"
# The camera file given as the kinematics, and the other way round.
run_bad "this is a camera model file" --kinematics "$camera"
run_bad "$tmp/head_kinematics.yml" --camera "$tmp/head_kinematics.yml"
# Malformed camera: named.
sed -e 's/zoom_min: .*/zoom_min: -1./' "$camera" > "$tmp/bad_camera.yml"
grep -q 'zoom_min: -1.' "$tmp/bad_camera.yml" || fail "could not break the camera file"
run_bad "$tmp/bad_camera.yml" --camera "$tmp/bad_camera.yml"
# A camera of another resolution than the scenario's images.
sed -e 's/^image_width: .*/image_width: 640/; s/^image_height: .*/image_height: 480/' \
    -e 's/^zoom_centre_x: .*/zoom_centre_x: 320./; s/^zoom_centre_y: .*/zoom_centre_y: 240./' \
  "$camera" > "$tmp/vga.yml"
grep -q '^image_width: 640' "$tmp/vga.yml" || fail "could not make a 640x480 camera"
run_bad "$tmp/vga.yml: the camera model is 640x480 px, but the images are 320x240 px" \
  --camera "$tmp/vga.yml"
# The files are inputs: no output may replace them.
expect_error "is an input" run --scenario "$tmp/short.json" --kinematics "$tmp/head_kinematics.yml" \
  --report "$tmp/head_kinematics.yml"
grep -q "model: activegaze_head_kinematics" "$tmp/head_kinematics.yml" || fail "an input was replaced"

# A head file's calibration applies to the engine; --kinematics overrides its kinematics.
cat > "$tmp/head.yml" <<YAML
%YAML:1.0
---
name: "simulated head"
calibration:
  camera: "$camera"
  kinematics: "head_kinematics.yml"
YAML
"$cli" run --scenario "$tmp/short.json" --head "$tmp/head.yml" --report "$tmp/h.json" 2>/dev/null \
  || fail "the run with --head failed"
grep -q "\"engine_camera\": \"$camera\"" "$tmp/h.json" || fail "--head: calibration.camera not applied"
grep -q "\"engine_kinematics\": \"$tmp/head_kinematics.yml\"" "$tmp/h.json" \
  || fail "--head: calibration.kinematics not applied"
cp "$tmp/head_kinematics.yml" "$tmp/other.yml"
"$cli" run --scenario "$tmp/short.json" --head "$tmp/head.yml" --kinematics "$tmp/other.yml" \
  --report "$tmp/h2.json" 2>/dev/null || fail "the run with --head --kinematics failed"
grep -q "\"engine_kinematics\": \"$tmp/other.yml\"" "$tmp/h2.json" || fail "--kinematics did not override --head"
grep -q "\"engine_camera\": \"$camera\"" "$tmp/h2.json" || fail "--kinematics dropped the head's camera"
sed -e 's/head_kinematics.yml/wide.yml/' "$tmp/head.yml" > "$tmp/wide-head.yml"
expect_error "$tmp/wide.yml: field 'baseline_m'" run --scenario "$tmp/short.json" \
  --head "$tmp/wide-head.yml" --report "$tmp/x.json"

# replay: the recording's scenario by default, the given files with --camera/--kinematics.
"$cli" run --scenario "$tmp/short.json" --record "$tmp/recording" --report "$tmp/rr.json" 2>/dev/null \
  || fail "the recorded run failed"
"$cli" replay "$tmp/recording" --report "$tmp/p.json" 2>/dev/null || fail "replay failed"
grep -q '"engine_kinematics": "scenario"' "$tmp/p.json" || fail "replay: engine_kinematics not scenario"
"$cli" replay "$tmp/recording" --camera "$camera" --kinematics "$tmp/head_kinematics.yml" \
  --report "$tmp/pk.json" 2>/dev/null || fail "replay with files failed"
grep -q "\"engine_camera\": \"$camera\"" "$tmp/pk.json" || fail "replay: --camera not applied"
grep -q "\"engine_kinematics\": \"$tmp/head_kinematics.yml\"" "$tmp/pk.json" \
  || fail "replay: --kinematics not applied"
expect_error "640x480 px, but the images are 320x240" replay "$tmp/recording" --camera "$tmp/vga.yml" \
  --report "$tmp/x.json"
expect_error "$tmp/wide.yml: field 'baseline_m'" replay "$tmp/recording" --kinematics "$tmp/wide.yml" \
  --report "$tmp/x.json"
expect_error "640x480 px, but the images are 320x240" replay "$tmp/recording" \
  --right-camera "$tmp/vga.yml" --report "$tmp/x.json"

# Two unlike cameras (a scenario's right_camera: its zoom centre 8.5 px left and 6.5 px lower,
# its focal length 0.6 % shorter, its k1 other), with the cup found on look_at_cup_offset_head.
# The engine given the two true models as files runs exactly as on the scenario's truth (the same
# search to the last digit); given the left model for both cameras, its first hypothesis along
# the gaze line is not confirmed (measured on seeds 2 and 3: the cup found after 1.60-1.63 s
# instead of 0.87 s).
right='  "right_camera": { "zoom_centre_px": [157.5, 123.0], "fx_px": [10.0, 268.5], "fy_px": [10.0, 269.0], "k1_by_zoom": [[1.0, -0.10], [4.0, -0.04], [9.5, 0.015]], "zoom_max": 9.5 },'
awk -v line="$right" '/^  "camera": \{/ { print line } { print }' \
  "$resources/scenarios/look_at_cup_offset_head.json" > "$tmp/unlike.json"
grep -q '"right_camera"' "$tmp/unlike.json" || fail "could not give the scenario a right camera"
model() {  # model FILE CX CY FX0 FX1 FY0 FY1 K1@1 K1@4 K1@9.5
  printf '%%YAML:1.0\n---\nmodel: activegaze_zoom_camera\nversion: 1\nimage_width: 320\nimage_height: 240\nzoom_centre_x: %s\nzoom_centre_y: %s\nzoom_min: 1.\nzoom_max: 9.5\nfx_intercept_px: %s\nfx_slope_px: %s\nfy_intercept_px: %s\nfy_slope_px: %s\nk1_zoom: [ 1., 4., 9.5 ]\nk1: [ %s, %s, %s ]\n' \
    "${@:2}" > "$1"
}
model "$tmp/true_left.yml" 166.0 116.5 12.0 270.0 12.0 271.0 -0.12 -0.05 0.01
model "$tmp/true_right.yml" 157.5 123.0 10.0 268.5 10.0 269.0 -0.10 -0.04 0.015
search() {  # search REPORT: t_search_s and object_error_m of its first search
  tr -d ' \n' < "$1" | grep -o '"searches":\[{.*' | grep -o '"\(object_error_m\|t_search_s\)":[-0-9.e]*' |
    head -2 | tr '\n' ' '
}
"$cli" run --scenario "$tmp/unlike.json" --seed 2 --report "$tmp/u_truth.json" 2>/dev/null ||
  fail "the run with unlike cameras failed"
"$cli" run --scenario "$tmp/unlike.json" --seed 2 --camera "$tmp/true_left.yml" \
  --right-camera "$tmp/true_right.yml" --report "$tmp/u_both.json" 2>/dev/null ||
  fail "the run with --right-camera failed"
"$cli" run --scenario "$tmp/unlike.json" --seed 2 --camera "$tmp/true_left.yml" \
  --report "$tmp/u_left.json" 2>/dev/null || fail "the run with the left camera for both failed"
grep -q "\"engine_right_camera\": \"$tmp/true_right.yml\"" "$tmp/u_both.json" ||
  fail "the report does not name --right-camera"
grep -q "\"engine_right_camera\": \"$tmp/true_left.yml\"" "$tmp/u_left.json" ||
  fail "without --right-camera, --camera is not named for the right camera"
grep -q '"success_rate": 1.0' "$tmp/u_truth.json" || fail "unlike cameras: the cup not found on the truth"
[ -n "$(search "$tmp/u_truth.json")" ] || fail "no search in the run on the truth"
[ "$(search "$tmp/u_both.json")" = "$(search "$tmp/u_truth.json")" ] ||
  fail "the two true camera files ran otherwise than the truth: $(search "$tmp/u_both.json") vs $(search "$tmp/u_truth.json")"
[ "$(search "$tmp/u_left.json")" != "$(search "$tmp/u_truth.json")" ] ||
  fail "the left camera's model for both cameras made no difference"
# A head file's calibration.right_camera, and a right camera of another resolution.
cat > "$tmp/unlike_head.yml" <<YAML
%YAML:1.0
---
name: "unlike cameras"
calibration:
  camera: "true_left.yml"
  right_camera: "true_right.yml"
YAML
"$cli" run --scenario "$tmp/unlike.json" --seed 2 --head "$tmp/unlike_head.yml" \
  --report "$tmp/u_head.json" 2>/dev/null || fail "the run with calibration.right_camera failed"
[ "$(search "$tmp/u_head.json")" = "$(search "$tmp/u_truth.json")" ] ||
  fail "--head: calibration.right_camera not applied"
run_bad "$tmp/vga.yml: the camera model is 640x480 px" --right-camera "$tmp/vga.yml"
# A right camera over other zooms than the left's: both lenses take one zoom command.
sed -e 's/^zoom_max: .*/zoom_max: 8./' "$tmp/true_right.yml" > "$tmp/short_zoom.yml"
expect_error "$tmp/short_zoom.yml: the right camera model covers zoom 1-8x, the left 1-9.5x" \
  run --scenario "$tmp/unlike.json" --camera "$tmp/true_left.yml" \
  --right-camera "$tmp/short_zoom.yml" --report "$tmp/x.json"
echo "engine calibration: ok"
