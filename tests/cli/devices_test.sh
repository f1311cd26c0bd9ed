#!/usr/bin/env bash
# The head's devices as separate processes, as on a real head: `emulate dynamixel` and `emulate
# visca` each serve a pseudo-terminal behind a symlink, and `run --realtime --motors
# dynamixel:LINK --zoom visca:LINK` drives the look_at_cup scenario through them (the simulator
# renders from the angles the servos report). Then the faults a user meets: a wrong baud rate, a
# missing port, the port disappearing mid-run (the run ends, the report says which device).
set -euo pipefail
cli=${1:?usage: devices_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=$(cd "${2:?}" && pwd)
tmp=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  rm -rf "$tmp"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; for f in "$tmp"/*.log; do echo "--- $f"; cat "$f"; done; exit 1; }
# start_emulator NAME ARGS...: runs `emulate ARGS` in the background; waits for its symlink.
start_emulator() {
  local name=$1; shift
  "$cli" emulate "$@" 2> "$tmp/$name.log" &
  pids+=($!)
  for _ in $(seq 1 200); do [ -L "$tmp/$name" ] && return 0; sleep 0.05; done
  fail "the $name emulator did not create its link"
}
expect_error() {
  local needle=$1; shift
  set +e
  out=$("$@" 2>&1)
  code=$?
  set -e
  { [ "$code" -eq 1 ] || [ "$code" -eq 2 ]; } || fail "exit code $code for $*: $out"
  grep -q -- "$needle" <<<"$out" || fail "no '$needle' in: $out"
}
short() {  # the scenario shortened to $1 seconds
  sed -e "s/\"duration_s\": 20.0/\"duration_s\": $1/" "$resources/scenarios/look_at_cup.json" > "$tmp/s$1.json"
  grep -q "\"duration_s\": $1" "$tmp/s$1.json" || fail "could not shorten the scenario"
  echo "$tmp/s$1.json"
}

start_emulator dxl dynamixel --link "$tmp/dxl"
start_emulator visca visca --link "$tmp/visca"
# The whole look_at_cup in real time through both devices: the cup is found.
"$cli" run --scenario "$resources/scenarios/look_at_cup.json" --realtime \
  --motors "dynamixel:$tmp/dxl" --zoom "visca:$tmp/visca" --report "$tmp/r.json" 2> "$tmp/run.log" \
  || fail "the run through the emulators failed"
grep -q '"motors": "dynamixel:' "$tmp/r.json" || fail "the report does not name the motors"
grep -q '"motor_status": "ok"' "$tmp/r.json" || fail "motors not ok"
grep -q '"zoom_status": "ok"' "$tmp/r.json" || fail "zoom not ok"
grep -q '"success_rate": 1.0' "$tmp/r.json" || fail "the cup was not found through the devices"

# The shipped example head file, its ports pointed at these emulators and its camera calibration
# at the shipped file (the copy is elsewhere): a short run through it. The engine runs on the head
# file's calibration.camera.
sed -e "s|/tmp/ttyDXL|$tmp/dxl|; s|/tmp/ttyVISCA|$tmp/visca|" \
    -e "s|\"../cameras/default_320x240.yml\"|\"$resources/cameras/default_320x240.yml\"|" \
    "$resources/heads/example_head.yml" > "$tmp/head.yml"
grep -q "$tmp/dxl" "$tmp/head.yml" || fail "could not point the head file at the emulator"
"$cli" run --scenario "$(short 3.0)" --realtime --head "$tmp/head.yml" --report "$tmp/h.json" \
  2> "$tmp/head-run.log" || fail "the run with --head failed"
grep -q "\"motors\": \"dynamixel:$tmp/dxl\"" "$tmp/h.json" || fail "--head did not take the motors"
grep -q "\"zoom\": \"visca:$tmp/visca\"" "$tmp/h.json" || fail "--head did not take the zoom"
grep -q "\"engine_camera\": \"$resources/cameras/default_320x240.yml\"" "$tmp/h.json" \
  || fail "--head did not give the engine its calibration.camera"
expect_error "add --realtime" "$cli" run --scenario "$(short 1.0)" --head "$tmp/head.yml" \
  --report "$tmp/x.json"
sed -e 's/id: 2,/id: 1,/' "$tmp/head.yml" > "$tmp/bad-head.yml"
expect_error "bad-head.yml: field 'motors': the four servo IDs must be different" "$cli" run \
  --scenario "$(short 1.0)" --realtime --head "$tmp/bad-head.yml" --report "$tmp/x.json"

# A live session on the head file, its cameras replaced by a video (tests/data/video/vtest,
# 384x288, resized to the 320x240 calibration): the whole pipeline in real time through the
# devices, recorded; attention finds the walking people.
video="$(cd "$resources/.." && pwd)/tests/data/video/vtest_384x288.avi"
[ -f "$video" ] || fail "no test video at $video"
sed -e "s|\"/dev/video0\"|\"$video\"|; s|\"/dev/video1\"|\"$video\"|" \
    "$tmp/head.yml" > "$tmp/live-head.yml"
"$cli" live --head "$tmp/live-head.yml" --duration 4 --record "$tmp/live-rec" \
  --report "$tmp/live.json" 2> "$tmp/live.log" || fail "the live session failed: $(tail -5 "$tmp/live.log")"
grep -q '"mode": "live"' "$tmp/live.json" || fail "not a live report"
grep -q '"motor_status": "ok"' "$tmp/live.json" || fail "live: motors not ok"
grep -q '"zoom_status": "ok"' "$tmp/live.json" || fail "live: zoom not ok"
grep -q '"scored": false' "$tmp/live.json" || fail "a live report must be unscored"
grep -q '"engine_kinematics": "default"' "$tmp/live.json" || fail "live: engine_kinematics not default"
frames=$(grep -o '"frames": [0-9]*' "$tmp/live.json" | grep -o '[0-9]*$')
[ "$frames" -gt 0 ] || fail "live: no frames"
[ "$(wc -l < "$tmp/live-rec/telemetry.csv")" -gt "$frames" ] || fail "live: the recording lacks rows"
# The live recording replays: the vision is slower than the video, so its frames came at
# irregular times, and the replay plays each at its recorded time (no scenario.json: unscored).
rows=$(($(wc -l < "$tmp/live-rec/telemetry.csv") - 1))
awk -F, 'NR > 2 { g = $2 - t; if (g > max) max = g; if (min == "" || g < min) min = g }
         NR > 1 { t = $2 } END { printf "live recording: gaps %.3f to %.3f s\n", min, max }' \
  "$tmp/live-rec/telemetry.csv" >> "$tmp/live.log"
"$cli" replay "$tmp/live-rec" --report "$tmp/live-replay.json" 2> "$tmp/live-replay.log" \
  || fail "the live recording did not replay: $(tail -5 "$tmp/live-replay.log")"
grep -q '"mode": "replay"' "$tmp/live-replay.json" || fail "not a replay report"
grep -q '"scored": false' "$tmp/live-replay.json" || fail "the replay of a live session must be unscored"
grep -q '"success_rate": null' "$tmp/live-replay.json" || fail "success_rate is not null without truth"
# The recording keeps the camera model and the head kinematics the session ran on, and the replay
# runs the engine on them.
grep -q "model: activegaze_head_kinematics" "$tmp/live-rec/kinematics.yml" || fail "no kinematics.yml recorded"
grep -q "\"engine_kinematics\": \"$tmp/live-rec/kinematics.yml\"" "$tmp/live-replay.json" ||
  fail "the replay did not use the recorded kinematics"
grep -q "\"engine_camera\": \"$tmp/live-rec/camera.yml\"" "$tmp/live-replay.json" ||
  fail "the replay did not use the recorded camera"
replayed=$(grep -o '"frames": [0-9]*' "$tmp/live-replay.json" | grep -o '[0-9]*$')
[ "$replayed" -eq "$rows" ] || fail "replayed $replayed of the $rows recorded frames"
grep -q "replayed $rows frames of $tmp/live-rec: .* not scored" "$tmp/live-replay.log" \
  || fail "the replay did not say it is unscored: $(cat "$tmp/live-replay.log")"
# Each frame at its own time: the replay's clock ends after the last recorded frame (a replay at
# the median rate would end at rows / rate, before it when the vision dropped frames).
last_t=$(tail -1 "$tmp/live-rec/telemetry.csv" | cut -d, -f2)
sim_s=$(grep -o '"sim_s": [0-9.e+-]*' "$tmp/live-replay.json" | grep -o '[0-9.e+-]*$')
awk -v s="$sim_s" -v t="$last_t" 'BEGIN { exit !(s > t) }' \
  || fail "the replay ended at $sim_s s, the last frame was recorded at $last_t s"
# calibration.kinematics: the live head runs on the head kinematics file it names (read before any
# device opens; a malformed one stops the session naming the file and the field).
cat > "$tmp/live_kinematics.yml" <<'YAML'
%YAML:1.0
---
model: activegaze_head_kinematics
baseline_m: 0.295
tilt_above_pan_m: 0.1
vergence_forward_m: 0.0
left_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0.3 ]
right_camera:
   offset_m: [ 0., 0., 0.03 ]
   rotation_deg: [ 0., 0., 0. ]
YAML
sed -e 's|^calibration:|calibration:\n  kinematics: "live_kinematics.yml"|' "$tmp/live-head.yml" \
  > "$tmp/kin-head.yml"
grep -q 'kinematics: "live_kinematics.yml"' "$tmp/kin-head.yml" || fail "could not add calibration.kinematics"
"$cli" live --head "$tmp/kin-head.yml" --duration 1 --report "$tmp/kin-live.json" 2> "$tmp/kin-live.log" \
  || fail "the live session on calibration.kinematics failed: $(tail -5 "$tmp/kin-live.log")"
grep -q "\"engine_kinematics\": \"$tmp/live_kinematics.yml\"" "$tmp/kin-live.json" \
  || fail "live: calibration.kinematics not applied"
sed -e 's/baseline_m: 0.295/baseline_m: 9/' "$tmp/live_kinematics.yml" > "$tmp/bad_kinematics.yml"
sed -e 's/live_kinematics.yml/bad_kinematics.yml/' "$tmp/kin-head.yml" > "$tmp/badkin-head.yml"
expect_error "$tmp/bad_kinematics.yml: field 'baseline_m'" "$cli" live --head "$tmp/badkin-head.yml" \
  --duration 1 --report "$tmp/x.json"
[ ! -e "$tmp/x.json" ] || fail "a report was written for a malformed calibration.kinematics"
sed -e '/^cameras:/,/^  right:/d' "$tmp/head.yml" > "$tmp/nocam-head.yml"
expect_error "needs cameras.left and cameras.right" "$cli" live --head "$tmp/nocam-head.yml" \
  --duration 1 --report "$tmp/x.json"
sed -e "s|$video|$tmp/no-such-video.avi|" "$tmp/live-head.yml" > "$tmp/novideo-head.yml"
expect_error "no-such-video.avi" "$cli" live --head "$tmp/novideo-head.yml" --duration 1 \
  --report "$tmp/x.json"

# Outputs never replace inputs: the head file, its videos and calibration.
cp "$tmp/live-head.yml" "$tmp/keep-head.yml"
expect_error "is an input" "$cli" live --head "$tmp/keep-head.yml" --duration 1 --report "$tmp/keep-head.yml"
expect_error "is an input" "$cli" live --head "$tmp/keep-head.yml" --duration 1 --report "$video"
expect_error "is an input" "$cli" run --scenario "$(short 1.0)" --realtime --head "$tmp/keep-head.yml" \
  --report "$tmp/keep-head.yml"
cmp -s "$tmp/live-head.yml" "$tmp/keep-head.yml" || fail "the head file was overwritten"
# A camera path that is a pipe would block the open for ever: refused.
mkfifo "$tmp/fifo.avi"
sed -e "s|$video|$tmp/fifo.avi|" "$tmp/live-head.yml" > "$tmp/fifo-head.yml"
expect_error "not a video file or a camera device" timeout 30 "$cli" live --head "$tmp/fifo-head.yml" \
  --duration 1 --report "$tmp/x.json"
# A second emulator on a link that leads to a running one is refused; the first keeps its link.
expect_error "a symlink to an existing device" "$cli" emulate dynamixel --link "$tmp/dxl"
[ -L "$tmp/dxl" ] || fail "the running emulator lost its link"

# Usage errors: a device needs real time; specs are checked.
expect_error "add --realtime" "$cli" run --scenario "$(short 1.0)" --motors "dynamixel:$tmp/dxl" \
  --report "$tmp/x.json"
expect_error "needs four IDs" "$cli" run --scenario "$(short 1.0)" --realtime \
  --motors "dynamixel:$tmp/dxl,ids=1,2" --report "$tmp/x.json"
expect_error "not a standard rate" "$cli" emulate dynamixel --link "$tmp/x" --baud 12345
expect_error "not a standard rate" "$cli" emulate dynamixel --link "$tmp/x" --baud 1e30
expect_error "bad item" "$cli" run --scenario "$(short 1.0)" --realtime \
  --motors "dynamixel:$tmp/dxl,baud=4295967296" --report "$tmp/x.json"
expect_error "given for two joints" "$cli" run --scenario "$(short 1.0)" --realtime \
  --motors "dynamixel:$tmp/dxl,ids=1,1,2,3" --report "$tmp/x.json"
# A missing port, a wrong baud rate (the servos hear noise: no answer to a ping).
expect_error "cannot open" "$cli" run --scenario "$(short 1.0)" --realtime \
  --motors "dynamixel:$tmp/none" --report "$tmp/x.json"
expect_error "pan (servo 1 on $tmp/dxl): does not answer a ping" "$cli" run \
  --scenario "$(short 1.0)" --realtime --motors "dynamixel:$tmp/dxl,baud=57600" --report "$tmp/x.json"
# Never replaces a file with its symlink.
echo keep > "$tmp/precious"
expect_error "not a symlink" "$cli" emulate visca --link "$tmp/precious"
grep -q keep "$tmp/precious" || fail "the emulator replaced a file"

# The servo port disappears 3 s into a 6 s run: the run ends with exit 1, the report is written
# and names the device; the emulator's link is gone.
start_emulator gone dynamixel --link "$tmp/gone" --disappear-after 3
set +e
"$cli" run --scenario "$(short 6.0)" --realtime --motors "dynamixel:$tmp/gone" \
  --report "$tmp/gone.json" 2> "$tmp/gone-run.log"
code=$?
set -e
[ "$code" -eq 1 ] || fail "exit code $code after the port disappeared"
grep -q "motors: disconnected: serial port $tmp/gone: device gone" "$tmp/gone-run.log" \
  || fail "the run did not say the port went: $(cat "$tmp/gone-run.log")"
grep -q '"name": "motors_disconnected"' "$tmp/gone.json" || fail "no motors_disconnected event"
[ ! -e "$tmp/gone" ] || fail "the link of a disappeared port is still there"
# The servo bus goes away mid-session and comes back (an adapter unplugged and plugged in again:
# the emulator killed, a new one on the same link): the live session says so, tries again every
# --reconnect-s, and ends with the motors ok, without a restart.
start_emulator re dynamixel --link "$tmp/re"
first=${pids[-1]}
sed -e "s|$tmp/dxl|$tmp/re|" "$tmp/live-head.yml" > "$tmp/re-head.yml"
"$cli" live --head "$tmp/re-head.yml" --duration 30 --reconnect-s 0.5 \
  --report "$tmp/re.json" 2> "$tmp/re-live.log" &
live=$!
for _ in $(seq 1 600); do grep -q "live session on" "$tmp/re-live.log" && break; sleep 0.05; done
grep -q "live session on" "$tmp/re-live.log" || fail "the live session did not start"
kill -TERM "$first"
wait "$first" 2>/dev/null || true
for _ in $(seq 1 200); do [ -e "$tmp/re" ] || break; sleep 0.05; done
start_emulator re dynamixel --link "$tmp/re"
for _ in $(seq 1 600); do grep -q "motors reconnected" "$tmp/re-live.log" && break; sleep 0.05; done
kill -TERM "$live"
wait "$live" || fail "the live session ended with an error after reconnecting: $(tail -5 "$tmp/re-live.log")"
grep -q "motors reconnected" "$tmp/re-live.log" || fail "no reconnection: $(tail -5 "$tmp/re-live.log")"
grep -q '"name": "motors_disconnected"' "$tmp/re.json" || fail "no motors_disconnected event"
grep -q '"name": "motors_reconnected"' "$tmp/re.json" || fail "no motors_reconnected event"
grep -q '"motor_status": "ok"' "$tmp/re.json" || fail "the motors did not end ok after reconnecting"
echo "devices_test: ok"
