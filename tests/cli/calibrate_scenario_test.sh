#!/usr/bin/env bash
# activegaze-cli calibrate --scenario on resources/scenarios/calibration.json: the simulated head
# takes its own views (ten zooms 1x-7.94x at 38 board stations, and a zoom sweep), calibrates both
# cameras and the stereo pair, and the report's errors against the simulator's true camera are
# within bounds on every seed tried. The scenario's stations were chosen while looking at its own
# seed (19), and so was the ChArUco detector's one-marker interpolation; seeds 1-3 here were not
# used for either. Measured on seeds 1-3 (docs/calibration.md): zoom centre 0.063-0.067 px; focal
# length 0.15-0.17 %; k1 up to 5x 0.014-0.017; the whole model 0.41-0.55 px at the worst pixel;
# baseline 0.5-0.8 mm; camera mounts 0.040-0.046 deg and 0.74-0.90 mm, baseline from the
# kinematics 0.67-0.87 mm; the epipolar error at new joint states and zooms 0.31-0.47 px.
set -euo pipefail
cli=${1:?usage: calibrate_scenario_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
within() {  # within NAME VALUE LOW HIGH
  awk -v v="$2" -v lo="$3" -v hi="$4" 'BEGIN { exit !(v != "" && v >= lo && v <= hi) }' ||
    { echo "$1 = '$2', expected $3-$4"; exit 1; }
}
for seed in 1 2 3; do
  "$cli" calibrate --scenario "$resources/scenarios/calibration.json" --seed "$seed" \
    --out-camera "$tmp/left$seed.yml" --out-right-camera "$tmp/right$seed.yml" \
    --out-head "$tmp/head$seed.yml" --report "$tmp/r$seed.json" 2>"$tmp/log$seed" || { cat "$tmp/log$seed"; exit 1; }
  flat=$(tr -d ' \n' < "$tmp/r$seed.json")
  value() { echo "$flat" | grep -o "\"$1\":[-0-9.e]*" | head -1 | sed 's/.*://'; }
  grep -q '"saved":true' <<<"$flat" || { echo "seed $seed: not saved"; exit 1; }
  # The issue's target: 0.5 px.
  within "seed $seed zoom_centre_error_px" "$(value zoom_centre_error_px)" 0 0.5
  # The issue's target: 0.3 %.
  within "seed $seed focal_error_max_rel" "$(value focal_error_max_rel)" 0 0.003
  # The issue's target: 0.02. Above 5x (0.05 at 7.94x) k1 moves no pixel by more than about
  # 0.1 px, so there it is bounded through the whole model below instead.
  within "seed $seed k1_error_max_to_5x" "$(value k1_error_max_to_5x)" 0 0.02
  # Where the calibrated model puts each ray against the true camera, worst pixel of the image
  # at any zoom (the extreme corners of the wide zooms).
  within "seed $seed model_error_max_px" "$(value model_error_max_px)" 0 1.0
  # The issue's target: 1 mm of the 300 mm baseline.
  within "seed $seed baseline_error_m" "$(value baseline_error_m)" 0 0.001
  grep -q "model: activegaze_zoom_camera" "$tmp/left$seed.yml"
  # The kinematic calibration (3 stations x 45 joint states, 4096-count encoders, each camera's
  # focal lengths refined with it, held by a 0.2 % prior). The issue's targets: 0.1 deg and 1 mm.
  # Measured on seeds 1-3: 0.040-0.046 deg, 0.74-0.90 mm (with the zoom calibration's focal
  # lengths held: 1.3-1.6 mm, along the right camera's optical axis).
  within "seed $seed hand_eye_rotation_error_deg" "$(value hand_eye_rotation_error_deg)" 0 0.1
  within "seed $seed hand_eye_translation_error_m" "$(value hand_eye_translation_error_m)" 0 0.001
  within "seed $seed hand_eye_baseline_error_m" "$(value hand_eye_baseline_error_m)" 0 0.0015
  # Views at joint states left out of the fit: as good as the fitted ones (0.5 px), and their
  # epipolar error with the extrinsics recomputed from the joints below 1 px.
  held=$(echo "$flat" | grep -o '"held_out":{[^}]*}')
  within "seed $seed held-out rms_px" "$(echo "$held" | grep -o '"rms_px":[-0-9.e]*' | sed 's/.*://')" 0 0.8
  within "seed $seed held-out epipolar_rms_px" "$(echo "$held" | grep -o '"epipolar_rms_px":[-0-9.e]*' | sed 's/.*://')" 0 1.0
  # At new joint states and new zooms (1.12x, 2.24x, 4.47x: between the calibrated ones), the
  # extrinsics recomputed from the joints with each camera's zoom model there: measured on seeds
  # 1-3 0.46-0.47, 0.37-0.38 and 0.31-0.32 px over 12, 12 and 8 pairs (at 4.47x station 6 is
  # too near: no marker whole in the view), corners triangulated within 3.8, 2.7 and 2.5 mm. The
  # bound 1 px is the held-out one's: the corners' noise is in pixels at every zoom.
  checks=$(grep -o '"zoom_checks":\[[^]]*' <<<"$flat" | grep -o '{[^}]*}')
  test "$(wc -l <<<"$checks")" -eq 3 || { echo "seed $seed: zoom checks: $checks"; exit 1; }
  while read -r check; do
    field() { grep -o "\"$1\":[-0-9.e]*" <<<"$check" | sed 's/.*://'; }
    within "seed $seed zoom check $(field zoom) pairs" "$(field pairs)" 6 12
    within "seed $seed zoom check $(field zoom) epipolar_rms_px" "$(field epipolar_rms_px)" 0 1.0
    within "seed $seed zoom check $(field zoom) triangulation_rms_m" "$(field triangulation_rms_m)" 0 0.006
  done <<<"$checks"
  grep -q "model: activegaze_head_kinematics" "$tmp/head$seed.yml"
  # The engine on the calibrated files (each camera its own, and the kinematics) finds the cup as
  # it does on the true head (the scenario's own, without files): measured on seeds 1-5 with seed
  # 1's files, the same error to the mm (0.8-2.9 cm); the default files instead give 0.9-2.8 cm,
  # worse on seeds 1-3. Here (each seed's own files, run seeds 2-4): 1.4, 1.1, 0.9 cm against
  # 1.4, 1.1, 2.9 cm on the truth.
  run_seed=$((seed + 1))
  "$cli" run --scenario "$resources/scenarios/look_at_cup_offset_head.json" --seed "$run_seed" \
    --report "$tmp/true$seed.json" >/dev/null 2>&1
  "$cli" run --scenario "$resources/scenarios/look_at_cup_offset_head.json" --seed "$run_seed" \
    --camera "$tmp/left$seed.yml" --right-camera "$tmp/right$seed.yml" \
    --kinematics "$tmp/head$seed.yml" --report "$tmp/cal$seed.json" >/dev/null 2>&1
  for r in true cal; do
    grep -q '"engine_kinematics": "'"$([ $r = cal ] && echo "$tmp/head$seed.yml" || echo scenario)"'"' \
      "$tmp/$r$seed.json" || { echo "seed $seed: $r run used the wrong kinematics"; exit 1; }
    rflat=$(tr -d ' \n' < "$tmp/$r$seed.json")
    within "seed $seed $r run success_rate" "$(echo "$rflat" | grep -o '"success_rate":[-0-9.e]*' | sed 's/.*://')" 1 1
  done
  e_true=$(tr -d ' \n' < "$tmp/true$seed.json" | grep -o '"object_error_m":[-0-9.e]*' | sed 's/.*://')
  e_cal=$(tr -d ' \n' < "$tmp/cal$seed.json" | grep -o '"object_error_m":[-0-9.e]*' | sed 's/.*://')
  # 5 mm: a fifth of the cup's 4 cm radius, well below the 2.8 cm the default files give.
  within "seed $seed calibrated minus true object_error_m" "$(awk -v a="$e_cal" -v b="$e_true" 'BEGIN { print a - b }')" -1 0.005
done
echo "calibrate --scenario: ok"
