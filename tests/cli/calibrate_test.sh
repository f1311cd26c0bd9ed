#!/usr/bin/env bash
# activegaze-cli calibrate on OpenCV's real stereo chessboard pairs (tests/data/stereo_calibration):
# the report has the documented keys and the measured values (RMS, focal length, baseline), the
# camera YAML loads back and the ROS camera_info files are written; a wrong board saves nothing,
# too few views save nothing and say what to do, and an output that is an input is refused before
# any work.
set -euo pipefail
cli=${1:?usage: calibrate_test.sh ACTIVEGAZE_CLI TEST_DATA_DIR}
data=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/L" "$tmp/R" "$tmp/ros" "$tmp/few"
cp "$data"/stereo_calibration/left*.jpg "$tmp/L/"
cp "$data"/stereo_calibration/right*.jpg "$tmp/R/"
cp "$data"/stereo_calibration/left0[1-4].jpg "$tmp/few/"
"$cli" calibrate --images "$tmp/L" --right-images "$tmp/R" --board chessboard:9x6:0.025 \
  --out-camera "$tmp/left.yml" --out-right-camera "$tmp/right.yml" --ros-dir "$tmp/ros" \
  --report "$tmp/report.json" 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
# The report's numbers, checked with the tolerances of tests/core/calibration (one-term model:
# RMS 0.20 px measured; fx within 1 % of stereo_calib's 534.8 px; baseline 83.1 mm measured).
flat=$(tr -d ' \n' < "$tmp/report.json")
# value KEY CAMERA: the first number of "KEY":{"CAMERA":[N...; value KEY: "KEY":N.
value() {
  if [ $# -eq 2 ]; then
    echo "$flat" | grep -o "\"$1\":{[^}]*" | grep -o "\"$2\":\[[-0-9.e]*" | head -1 | sed 's/.*\[//'
  else
    echo "$flat" | grep -o "\"$1\":[-0-9.e]*" | head -1 | sed 's/.*://'
  fi
}
within() {  # within NAME VALUE LOW HIGH
  awk -v v="$2" -v lo="$3" -v hi="$4" 'BEGIN { exit !(v != "" && v >= lo && v <= hi) }' ||
    { echo "$1 = '$2', expected $3-$4"; cat "$tmp/report.json"; exit 1; }
}
for key in rms_px fx_px fy_px k1 zoom_centre_px views_used views_rejected baseline_m \
  held_out_rms_px coverage stereo saved problems; do
  grep -q "\"$key\":" <<<"$flat" || { echo "no $key in the report"; exit 1; }
done
grep -q '"saved":true' <<<"$flat" && grep -q '"problems":\[\]' <<<"$flat"
for cam in left right; do
  within "views_used $cam" "$(value views_used $cam)" 13 13
  within "rms_px $cam" "$(value rms_px $cam)" 0.05 0.3
  within "held_out_rms_px $cam" "$(value held_out_rms_px $cam)" 0.05 0.4
  within "fx_px $cam" "$(value fx_px $cam)" 529.5 540.2
  within "k1 $cam" "$(value k1 $cam)" -0.4 -0.1
done
within baseline_m "$(value baseline_m)" 0.0802 0.0862
within epipolar_rms_px "$(value epipolar_rms_px)" 0 0.5
grep -q "model: activegaze_zoom_camera" "$tmp/left.yml"
grep -q "image_width: 640" "$tmp/right.yml"
for f in left_zoom1.00.yaml right_zoom1.00.yaml; do
  grep -q "distortion_model: plumb_bob" "$tmp/ros/$f" || { echo "no ROS file $f"; exit 1; }
done
# The calibrated camera loads where the engine loads cameras.
"$cli" track-face --images "$tmp/L" --camera "$tmp/left.yml" --out "$tmp/t.csv" --max-frames 1 \
  >/dev/null 2>&1 || { echo "the calibrated camera does not load"; exit 1; }

expect_failure() {
  local want_code=$1 needle=$2; shift 2
  set +e
  out=$("$cli" "$@" 2>&1)
  code=$?
  set -e
  [ "$code" -eq "$want_code" ] || { echo "exit code $code for $*: $out"; exit 1; }
  grep -q -- "$needle" <<<"$out" || { echo "no '$needle' in: $out"; exit 1; }
}
# Too few views: nothing saved, the report says why and what to do.
expect_failure 1 "not saved" calibrate --images "$tmp/few" --board chessboard:9x6:0.025 \
  --out-camera "$tmp/few.yml" --report "$tmp/few.json"
[ ! -e "$tmp/few.yml" ] || { echo "a refused calibration was saved"; exit 1; }
grep -q "only 4 views" "$tmp/few.json" && grep -q "coverage" "$tmp/few.json"
# A damaged image among the views costs that view only, and says so.
cp -r "$tmp/L" "$tmp/damaged"
head -c 300 "$tmp/L/left05.jpg" > "$tmp/damaged/left05.jpg"
"$cli" calibrate --images "$tmp/damaged" --board chessboard:9x6:0.025 --out-camera "$tmp/d.yml" \
  --report "$tmp/d.json" 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
grep -q '"views_used":{"left":\[12\]' <<<"$(tr -d ' \n' < "$tmp/d.json")" || { echo "damaged: views_used"; cat "$tmp/d.json"; exit 1; }
grep -q "left05.jpg" "$tmp/d.json" || { echo "the damaged view is not named"; exit 1; }
# The wrong board: no view is usable.
expect_failure 1 "0 usable views" calibrate --images "$tmp/L" --board chessboard:7x5:0.025 \
  --out-camera "$tmp/w.yml" --report "$tmp/w.json"
[ ! -e "$tmp/w.yml" ]
# An output that is one of the input images, a malformed board, a missing folder: usage errors.
cp "$tmp/L/left01.jpg" "$tmp/keep.jpg"
expect_failure 2 "is an input" calibrate --images "$tmp/L" --board chessboard:9x6:0.025 \
  --out-camera "$tmp/L/left01.jpg" --report "$tmp/x.json"
cmp -s "$tmp/L/left01.jpg" "$tmp/keep.jpg" || { echo "an input image was overwritten"; exit 1; }
expect_failure 2 "not COLSxROWS" calibrate --images "$tmp/L" --board chessboard:9by6:0.025 \
  --out-camera "$tmp/x.yml" --report "$tmp/x.json"
expect_failure 2 "not a folder" calibrate --images "$tmp/nowhere" --board chessboard:9x6:0.025 \
  --out-camera "$tmp/x.yml" --report "$tmp/x.json"
expect_failure 2 "calibrate needs" calibrate --images "$tmp/L" --out-camera "$tmp/x.yml"
echo "calibrate: ok"
