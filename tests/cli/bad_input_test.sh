#!/usr/bin/env bash
# activegaze-cli as a careless or hostile user calls it: every bad input gets a clear error naming
# what and where (exit code 1 or 2), outputs are checked before the work starts, and nothing the
# user saved is lost (docs/bad_input.md lists every case).
set -euo pipefail
cli=${1:?usage: bad_input_test.sh ACTIVEGAZE_CLI RESOURCE_DIR}
resources=${2:?}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# expect_error NEEDLE CMD...: the command fails (exit 1 or 2) and says NEEDLE.
expect_error() {
  local needle=$1; shift
  set +e
  out=$("$@" 2>&1)
  code=$?
  set -e
  { [ "$code" -eq 1 ] || [ "$code" -eq 2 ]; } || fail "exit code $code for $*: $out"
  grep -q -- "$needle" <<<"$out" || fail "no '$needle' in: $out"
}
# A one-second look_at_cup: 30 frames.
sed -e 's/"duration_s": 20.0/"duration_s": 1.0/' "$resources/scenarios/look_at_cup.json" \
  > "$tmp/short.json"
grep -q '"duration_s": 1.0' "$tmp/short.json" || fail "could not shorten the scenario"

# --- run: outputs are checked before the run ---
expect_error "does not exist" "$cli" run --scenario "$tmp/short.json" --report /nonexistent/r.json
expect_error "is an input" "$cli" run --scenario "$tmp/short.json" --report "$tmp/short.json"
grep -q '"name": "look_at_cup"' "$tmp/short.json" || fail "the scenario was overwritten"
expect_error "whole number" "$cli" run --scenario "$tmp/short.json" --report "$tmp/r.json" --seed 1.5
expect_error "needs a number" "$cli" run --scenario "$tmp/short.json" --report "$tmp/r.json" --seed 0x10
expect_error "given twice" "$cli" run --scenario "$tmp/short.json" --report "$tmp/r.json" --seed 1 --seed 2
expect_error "not a number" "$cli" run --scenario "$tmp/short.json" --report "$tmp/r.json" \
  --set behaviour.lost_hold_s=1.5junk
# An object moving with a period of 5e-324 s: refused (it gave NaN positions silently).
sed -e 's/"texture": "stripes"/"texture": "stripes", "motion_amplitude_m": [0.01, 0, 0], "motion_period_s": 5e-324/' \
  "$tmp/short.json" > "$tmp/period.json"
expect_error "motion_period_s" "$cli" run --scenario "$tmp/period.json" --report "$tmp/r.json"
# Deeply nested JSON: a clear error, not a crash.
{ printf '{"name": "x", "a": '; head -c 200000 /dev/zero | tr '\0' '['; } > "$tmp/deep.json"
expect_error "nested deeper" "$cli" run --scenario "$tmp/deep.json" --report "$tmp/r.json"

# --- a recording is never destroyed ---
"$cli" run --scenario "$tmp/short.json" --record "$tmp/rec" --report "$tmp/r.json" >/dev/null 2>&1
[ -f "$tmp/rec/recording.json" ] || fail "no recording.json"
before=$(cksum < "$tmp/rec/telemetry.csv")
frames=$(ls "$tmp/rec" | grep -c '^left_')
[ "$frames" -eq 30 ] || fail "expected 30 left frames, got $frames"
expect_error "already holds a recording" "$cli" run --scenario "$tmp/short.json" --record "$tmp/rec" \
  --report "$tmp/r2.json"
[ "$(cksum < "$tmp/rec/telemetry.csv")" = "$before" ] || fail "the refused run changed the recording"
[ "$(ls "$tmp/rec" | grep -c '^left_')" -eq 30 ] || fail "the refused run removed frames"
"$cli" run --scenario "$tmp/short.json" --record "$tmp/rec" --overwrite --report "$tmp/r2.json" \
  >/dev/null 2>&1 || fail "--overwrite did not replace the recording"

# --- a run killed with SIGKILL leaves a recording that replays (all but the frame in flight) ---
"$cli" run --scenario "$resources/scenarios/look_at_cup.json" --record "$tmp/killed" \
  --report "$tmp/killed.json" >/dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1200); do  # waits for rows, not for time (a guard of 1200 polls against a hang)
  [ -f "$tmp/killed/telemetry.csv" ] && [ "$(wc -l < "$tmp/killed/telemetry.csv")" -gt 60 ] && break
  sleep 0.25
done
kill -9 "$pid"
wait "$pid" 2>/dev/null || true
rows=$(($(wc -l < "$tmp/killed/telemetry.csv") - 1))
[ "$rows" -ge 60 ] || fail "the killed run wrote only $rows rows"
out=$("$cli" replay "$tmp/killed" 2>&1) || fail "the killed run's recording does not replay: $out"
replayed=$(echo "$out" | sed -n 's/.*replayed \([0-9]*\) frames.*/\1/p')
[ "$replayed" -ge "$rows" ] || fail "replayed $replayed of $rows rows: $out"
[ ! -e "$tmp/killed.json" ] || fail "a killed run left a report"

# --- replay: a recording it cannot score is not scored; bad recordings are named ---
"$cli" replay "$tmp/rec" --report "$tmp/replay.json" >/dev/null 2>&1 || fail "replay failed"
grep -q '"scored": true' "$tmp/replay.json" || fail "the replay with its scenario was not scored"
expect_error "is an input" "$cli" replay "$tmp/rec" --report "$tmp/rec/telemetry.csv"
cp -r "$tmp/rec" "$tmp/other"
sed -i -e 's/"seed": 1/"seed": 7/' "$tmp/other/scenario.json"
expect_error "not the scenario this recording was made from" "$cli" replay "$tmp/other"
rm "$tmp/other/scenario.json"
"$cli" replay "$tmp/other" --report "$tmp/unscored.json" >/dev/null 2>&1 || fail "replay without truth failed"
grep -q '"scored": false' "$tmp/unscored.json" || fail "no scored: false"
grep -q '"success_rate": null' "$tmp/unscored.json" || fail "success_rate is not null without truth"
# A killed run: the last row cut off half-way. The rows before it replay.
cp -r "$tmp/rec" "$tmp/cut"
head -c -20 "$tmp/rec/telemetry.csv" > "$tmp/cut/telemetry.csv"
out=$("$cli" replay "$tmp/cut" 2>&1) || fail "a cut-off recording did not replay: $out"
grep -q "incomplete" <<<"$out" || fail "no warning about the cut-off row: $out"
grep -q "replayed 29 frames" <<<"$out" || fail "expected 29 frames: $out"
# A huge last timestamp (it made replay run for ever): beyond the bound on a gap between frames.
cp -r "$tmp/rec" "$tmp/late"
last=$(tail -1 "$tmp/rec/telemetry.csv")
sed -i '$d' "$tmp/late/telemetry.csv"
echo "$last" | awk -F, 'BEGIN{OFS=","} {$2="9999999"; print}' >> "$tmp/late/telemetry.csv"
expect_error "line 31: frame 29 comes 1e+07 s after the previous frame; a recording's frames are at most 60 s apart" \
  "$cli" replay "$tmp/late"
# Hex and junk in numbers.
cp -r "$tmp/rec" "$tmp/hex"
sed -i '3s/^\([0-9]*\),\([^,]*\),[^,]*,/\1,\2,0x10,/' "$tmp/hex/telemetry.csv"
expect_error "line 3: not a number: '0x10'" "$cli" replay "$tmp/hex"
# Images of the wrong size.
cp -r "$tmp/rec" "$tmp/size"
cp "$resources/faces/astronaut.png" "$tmp/size/left_00005.png"
expect_error "the recording's camera is 320x240" "$cli" replay "$tmp/size"

# --- track-face and attend never overwrite an input ---
mkdir "$tmp/images"
cp "$tmp/rec/left_00000.png" "$tmp/images/a.png"
before=$(cksum < "$tmp/images/a.png")
expect_error "is an input" "$cli" track-face --images "$tmp/images" --out "$tmp/images/a.png"
expect_error "is an input" "$cli" attend --images "$tmp/images" --out "$tmp/images/a.png"
[ "$(cksum < "$tmp/images/a.png")" = "$before" ] || fail "an input image was overwritten"
cp "$resources/faces/astronaut.png" "$tmp/images/b.png"
expect_error "the first was 320x240" "$cli" track-face --images "$tmp/images" --out "$tmp/t.csv"
[ ! -e "$tmp/t.csv" ] || fail "a failed track-face left its output"
printf 'not an image' > "$tmp/images/b.png"
expect_error "b.png: image is not a PNG" "$cli" attend --images "$tmp/images" --out "$tmp/t.csv"

# --- YAML that would crash OpenCV's parser ---
{ printf '%%YAML:1.0\n---\nmodel: '; head -c 300000 /dev/zero | tr '\0' '['; } > "$tmp/deep.yml"
expect_error "nested deeper" "$cli" kinematics --camera "$tmp/deep.yml"
expect_error "nested deeper" "$cli" track-face --images "$tmp/images" --out "$tmp/t.csv" --model "$tmp/deep.yml"
expect_error "nested deeper" "$cli" attend --images "$tmp/images" --out "$tmp/t.csv" --chart "$tmp/deep.yml"

# --- kinematics --json prints JSON (no inf or nan) ---
"$cli" kinematics --json --object 0,1.2,-1 > "$tmp/k.jsonl" 2>/dev/null || true
[ -s "$tmp/k.jsonl" ] || fail "kinematics --json printed nothing"
if grep -qiE '(^|[^a-z])(inf|nan)([^a-z]|$)' "$tmp/k.jsonl"; then fail "non-JSON number: $(grep -iE 'inf|nan' "$tmp/k.jsonl" | head -1)"; fi
expect_error "--zoom must be within" "$cli" kinematics --zoom 1000
echo "bad input: ok"
