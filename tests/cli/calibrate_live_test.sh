#!/usr/bin/env bash
# activegaze-cli calibrate live (--cameras, --head) on OpenCV's real stereo chessboard pairs played
# as image sequences, the way a camera delivers them: one view per station, the operator's Enter
# read from the standard input. The calibration equals the one from the same images as folders;
# a head file with emulated Dynamixel motors and VISCA zoom runs the same capture through the
# drivers; a head without a zoom refuses other zooms, --out-head needs motors, and a camera that
# stops delivering frames ends the run with a message and no files.
set -euo pipefail
cli=${1:?usage: calibrate_live_test.sh ACTIVEGAZE_CLI TEST_DATA_DIR}
data=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir "$tmp/L" "$tmp/R" "$tmp/seq"
cp "$data"/stereo_calibration/left*.jpg "$tmp/L/"
cp "$data"/stereo_calibration/right*.jpg "$tmp/R/"
# The 13 pairs (left10 is missing from OpenCV's set) as sequences numbered 0-12, in name order.
i=0
for f in "$tmp"/L/left*.jpg; do
  name=$(basename "$f")
  n=$(printf %02d "$i")
  cp "$f" "$tmp/seq/left_$n.jpg"
  cp "$tmp/R/${name/left/right}" "$tmp/seq/right_$n.jpg"
  i=$((i + 1))
done
board=chessboard:9x6:0.025
cameras="$tmp/seq/left_%02d.jpg,$tmp/seq/right_%02d.jpg"

"$cli" calibrate --images "$tmp/L" --right-images "$tmp/R" --board $board \
  --out-camera "$tmp/files_l.yml" --out-right-camera "$tmp/files_r.yml" \
  --report "$tmp/files.json" 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
"$cli" calibrate --cameras "$cameras" --stations 13 --board $board \
  --out-camera "$tmp/live_l.yml" --out-right-camera "$tmp/live_r.yml" \
  --report "$tmp/live.json" </dev/null 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
grep -q "station 13 of 13: hold the board still" "$tmp/log" ||
  { echo "no prompt for the last station"; cat "$tmp/log"; exit 1; }

# The same images, the same fit: the per-camera RMS, focal lengths and the baseline agree.
key() {  # key FILE NAME: the text after "NAME": up to the next ] or , (first occurrence)
  tr -d ' \n' < "$1" | grep -o "\"$2\":[^],]*" | head -1
}
for k in rms_px fx_px baseline_m views_used; do
  a=$(key "$tmp/files.json" $k)
  b=$(key "$tmp/live.json" $k)
  [ -n "$a" ] && [ "$a" = "$b" ] || { echo "$k: files $a, live $b"; exit 1; }
done
grep -q '"frames": 13' "$tmp/live.json" || { echo "live: not 13 frames"; exit 1; }
grep -q '"stations": 13' "$tmp/live.json" || { echo "live: no live.stations"; exit 1; }
cmp -s "$tmp/files_l.yml" "$tmp/live_l.yml" || { echo "the left camera files differ"; exit 1; }
cmp -s "$tmp/files_r.yml" "$tmp/live_r.yml" || { echo "the right camera files differ"; exit 1; }

# A head file: the same cameras, emulated servos and lens (in this process, over
# pseudo-terminals, through the real drivers); the lens is waited for at 1x.
cat > "$tmp/head.yml" <<EOF
%YAML:1.0
---
name: "emulated head"
motors:
  driver: dynamixel
  port: "emulated"
  pan: { id: 1, direction: 1, offset_deg: 0.0 }
  tilt: { id: 2, direction: 1, offset_deg: 0.0 }
  left_vergence: { id: 3, direction: 1, offset_deg: 0.0 }
  right_vergence: { id: 4, direction: 1, offset_deg: 0.0 }
zoom:
  driver: visca
  port: "emulated"
cameras:
  left: { device: "$tmp/seq/left_%02d.jpg", width: 640, height: 480 }
  right: { device: "$tmp/seq/right_%02d.jpg", width: 640, height: 480 }
EOF
"$cli" calibrate --head "$tmp/head.yml" --zooms 1 --stations 13 --board $board \
  --out-camera "$tmp/head_l.yml" --report "$tmp/head.json" </dev/null 2>"$tmp/log" ||
  { cat "$tmp/log"; exit 1; }
cmp -s "$tmp/files_l.yml" "$tmp/head_l.yml" || { echo "head: the left camera file differs"; exit 1; }
grep -q "Dynamixel motors on" "$tmp/head.json" && grep -q "a VISCA zoom" "$tmp/head.json" ||
  { echo "head: the devices are not named"; cat "$tmp/head.json"; exit 1; }
[ "$(key "$tmp/files.json" rms_px)" = "$(key "$tmp/head.json" rms_px)" ] ||
  { echo "head: another RMS than from the folders"; exit 1; }

# fails NAME EXPECTED-MESSAGE COMMAND...: exits non-zero, says EXPECTED, writes no camera file.
fails() {
  local name=$1 want=$2
  shift 2
  rm -f "$tmp/bad.yml" "$tmp/bad.json"
  if "$@" </dev/null >"$tmp/out" 2>&1; then echo "$name: succeeded"; exit 1; fi
  grep -q -- "$want" "$tmp/out" || { echo "$name: not '$want':"; cat "$tmp/out"; exit 1; }
  [ ! -e "$tmp/bad.yml" ] || { echo "$name: wrote a camera file"; exit 1; }
}
fails "zoom without a lens" "no zoom driver" \
  "$cli" calibrate --cameras "$cameras" --zooms 1,2 --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
fails "head kinematics without motors" "out-head needs views taken at known joint angles" \
  "$cli" calibrate --cameras "$cameras" --out-head "$tmp/h.yml" --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
fails "more stations than frames" "stream ended or failed (after 13 views)" \
  "$cli" calibrate --cameras "$cameras" --stations 14 --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
fails "a malformed sequence" "one %d pattern" \
  "$cli" calibrate --cameras "$tmp/seq/left_%s.jpg,$tmp/seq/right_%02d.jpg" --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
fails "stations offline" "go with --head or --cameras" \
  "$cli" calibrate --images "$tmp/L" --stations 3 --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
fails "two sources" "calibrate needs" \
  "$cli" calibrate --images "$tmp/L" --cameras "$cameras" --board $board \
  --out-camera "$tmp/bad.yml" --report "$tmp/bad.json"
echo "calibrate live: ok"
