#!/usr/bin/env bash
# The kinematic calibration from files, as a user with a real head would run it: the simulated head
# writes what it takes (calibrate --scenario --export-views: zoom folders, a zoom sweep, and
# kinematics/ with joints.csv and the left and right images), and calibrate --images
# --right-images --kinematics reads them back: it saves a head kinematics file close to the one
# the scenario run saved (the same images, read from PNG). Bad joint readings are errors naming the
# file, the line and the column; a missing image costs its joint state only; --out-head without
# joint readings and --export-views into a folder in use are refused.
set -euo pipefail
cli=${1:?usage: calibrate_kinematics_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
board=charuco:11x8:0.045:0.034:4X4_50
within() {  # within NAME VALUE LOW HIGH
  awk -v v="$2" -v lo="$3" -v hi="$4" 'BEGIN { exit !(v != "" && v >= lo && v <= hi) }' ||
    { echo "$1 = '$2', expected $3-$4"; exit 1; }
}
# hand_eye's KEY (a number) in a report.
hand_eye() { tr -d ' \n' < "$1" | grep -o '"hand_eye":{.*' | grep -o "\"$2\":[-0-9.e]*" | head -1 |
  sed 's/.*://'; }

"$cli" calibrate --scenario "$resources/scenarios/calibration.json" --zooms 1,2 \
  --export-views "$tmp/views" --out-camera "$tmp/a.yml" --out-right-camera "$tmp/b.yml" \
  --out-head "$tmp/sim_head.yml" --report "$tmp/sim.json" 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
test -f "$tmp/views/left/zoom_1/station00.png"
test -f "$tmp/views/right/zoom_sweep/00.png"
test -f "$tmp/views/kinematics/left/s00_j00.png"
test -f "$tmp/views/kinematics/right/s05_z1.41_j03.png"
head -1 "$tmp/views/kinematics/joints.csv" |
  grep -qx 'image,station,pan_deg,tilt_deg,left_vergence_deg,right_vergence_deg,zoom'
# 3 stations x (45 joint states at 1x + the check's 4 at 1.41x).
test "$(($(wc -l < "$tmp/views/kinematics/joints.csv") - 1))" -eq 147

"$cli" calibrate --images "$tmp/views/left" --right-images "$tmp/views/right" \
  --kinematics "$tmp/views/kinematics" --board "$board" --out-camera "$tmp/c.yml" \
  --out-right-camera "$tmp/d.yml" --out-head "$tmp/head.yml" --report "$tmp/files.json" \
  2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
grep -q '"saved": true' "$tmp/files.json"
grep -q "model: activegaze_head_kinematics" "$tmp/head.yml"
# Measured: 0.515 px from the simulator's frames, 0.515 px from the PNGs (read as grey by libpng,
# converted by OpenCV in the simulator: corners differ by hundredths of a pixel).
sim_rms=$(hand_eye "$tmp/sim.json" rms_px)
files_rms=$(hand_eye "$tmp/files.json" rms_px)
within "hand_eye.rms_px from files" "$files_rms" 0 0.8
within "difference of the two runs' RMS" "$(awk -v a="$sim_rms" -v b="$files_rms" 'BEGIN { d = a - b; print d < 0 ? -d : d }')" 0 0.03
within "held-out epipolar_rms_px" "$(hand_eye "$tmp/files.json" epipolar_rms_px)" 0 1.0
# The check at new joint states and a new zoom (1.41x), read back from the files: the same 12
# pairs as on the simulator, the epipolar error within the bound (2 px x 1.41 with the default
# --max-rms-px 1).
zoom_check() { tr -d ' \n' < "$1" | grep -o '"zoom_checks":\[{[^]]*' | grep -o "\"$2\":[-0-9.e]*" |
  head -1 | sed 's/.*://'; }
for run in sim files; do
  test "$(zoom_check "$tmp/$run.json" pairs)" = 12 || { echo "$run: zoom check pairs"; exit 1; }
  within "$run zoom check zoom" "$(zoom_check "$tmp/$run.json" zoom)" 1.41 1.42
  within "$run zoom check epipolar_rms_px" "$(zoom_check "$tmp/$run.json" epipolar_rms_px)" 0 2.8
done
# The two head files agree on the baseline within 1 mm (measured 0.26 mm).
b1=$(grep '^baseline_m' "$tmp/sim_head.yml" | awk '{ print $2 }')
b2=$(grep '^baseline_m' "$tmp/head.yml" | awk '{ print $2 }')
within "baseline difference, m" "$(awk -v a="$b1" -v b="$b2" 'BEGIN { d = a - b; print d < 0 ? -d : d }')" 0 0.001

# A joint reading with a bad angle: an error naming joints.csv, the line and the column.
cp -r "$tmp/views/kinematics" "$tmp/bad"
sed -i '3s/^\([^,]*,[^,]*\),[^,]*/\1,abc/' "$tmp/bad/joints.csv"
if "$cli" calibrate --images "$tmp/views/left" --right-images "$tmp/views/right" \
  --kinematics "$tmp/bad" --board "$board" --out-camera "$tmp/e.yml" --out-head "$tmp/h2.yml" \
  --report "$tmp/bad.json" 2>"$tmp/log"; then
  echo "a bad joint reading was accepted"; exit 1
fi
grep -q "joints.csv:3: column 'pan_deg'" "$tmp/log" || { cat "$tmp/log"; exit 1; }
test ! -e "$tmp/e.yml" && test ! -e "$tmp/h2.yml"

# A missing image: that joint state is rejected, by name, and the rest still calibrates.
cp -r "$tmp/views/kinematics" "$tmp/gap"
rm "$tmp/gap/right/s00_j04.png"
"$cli" calibrate --images "$tmp/views/left" --right-images "$tmp/views/right" \
  --kinematics "$tmp/gap" --board "$board" --out-camera "$tmp/f.yml" --out-head "$tmp/h3.yml" \
  --report "$tmp/gap.json" 2>"$tmp/log" || { cat "$tmp/log"; exit 1; }
grep -q 's00_j04.png[^}]*not found' <<<"$(tr -d '\n' < "$tmp/gap.json")" ||
  { echo "the missing image is not named in views_rejected"; exit 1; }

# --out-head without joint readings; --export-views into a folder that holds files.
if "$cli" calibrate --images "$tmp/views/left" --board "$board" --out-camera "$tmp/g.yml" \
  --out-head "$tmp/h4.yml" --report "$tmp/g.json" 2>"$tmp/log"; then
  echo "--out-head without joint readings was accepted"; exit 1
fi
grep -q "out-head needs views taken at known joint angles" "$tmp/log"
if "$cli" calibrate --scenario "$resources/scenarios/calibration.json" --zooms 1 \
  --export-views "$tmp/views" --out-camera "$tmp/h.yml" --report "$tmp/h.json" 2>"$tmp/log"; then
  echo "--export-views into a used folder was accepted"; exit 1
fi
grep -q "give a new or empty folder" "$tmp/log"
echo "calibrate --kinematics: ok"
