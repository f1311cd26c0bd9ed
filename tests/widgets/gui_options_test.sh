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
  grep -q -- "$needle" <<<"$out" || fail "no '$needle' in: $out"
}
for v in nan inf -1 0x10 1e3 2x ""; do expect_error "--speed needs a number" --speed "$v"; done
for v in nan 1e10 -1 inf 0x10 1,5; do expect_error "--quit-after needs a number" --quit-after "$v"; done
expect_error "does not exist" --quit-after 1 --screenshot /nonexistent/dir/shot.png
# --camera and --kinematics are read before the window opens: a missing or malformed file, or a
# camera of another resolution than the scenario's, is an error naming the file (and the field).
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
resources=$(cd "$(dirname "$0")/../../resources" && pwd)
camera=$resources/cameras/default_320x240.yml
expect_error "/nonexistent/camera.yml" --camera /nonexistent/camera.yml
sed 's/^fx_slope_px:.*/fx_slope_px: many/' "$camera" > "$tmp/bad_camera.yml"
expect_error "bad_camera.yml.*fx_slope_px" --camera "$tmp/bad_camera.yml"
sed -e 's/^image_width:.*/image_width: 640/' -e 's/^image_height:.*/image_height: 480/' \
  "$camera" > "$tmp/camera_640.yml"
expect_error "camera_640.yml: the camera model is 640x480 px" --camera "$tmp/camera_640.yml" \
  --scenario "$resources/scenarios/look_at_cup.json"
expect_error "not a head kinematics file" --kinematics "$camera"
cat > "$tmp/head.yml" <<'YAML'
%YAML:1.0
---
model: activegaze_head_kinematics
baseline_m: 0.302
tilt_above_pan_m: 0.0
vergence_forward_m: 0.0
left_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
right_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
YAML
expect_error "a head takes its files from its head file" --kinematics "$tmp/head.yml" \
  --head "$resources/heads/example_head.yml"
# Valid files reach the window (under Xvfb: the 3-D view needs OpenGL): it starts the scenario on
# them and quits.
out=$(QT_QPA_PLATFORM=xcb timeout 120 xvfb-run -a -s "-screen 0 1600x1000x24" "$app" --scenario "$resources/scenarios/look_at_cup.json" --camera "$camera" \
  --kinematics "$tmp/head.yml" --quit-after 0 2>&1) || fail "valid files refused: $out"
grep -q "engine calibration: camera $camera, kinematics $tmp/head.yml" <<<"$out" ||
  fail "no engine calibration line in: $out"
echo "gui options: ok"
