#!/usr/bin/env bash
# The ROS 2 options of activegaze-cli refuse what they cannot use, naming it, before any output:
# a domain out of range, a bad ROS_DOMAIN_ID, a --ros2-* option without --ros2, a CYCLONEDDS_URI
# that Cyclone cannot use (exit 1, no report). --ros2-loopback applies its own configuration
# whatever CYCLONEDDS_URI says.
set -euo pipefail
cli=${1:?usage: ros2_cli_test.sh ACTIVEGAZE-CLI RESOURCES}
resources=${2:?}
fail() { echo "FAIL: $*"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
scenario=$resources/scenarios/look_at_cup.json
expect() {  # CODE NEEDLE ARGS...
  local code=$1 needle=$2; shift 2
  set +e
  out=$("$@" 2>&1)
  got=$?
  set -e
  [ "$got" -eq "$code" ] || fail "exit $got (not $code) for $*: $out"
  grep -qF -- "$needle" <<<"$out" || fail "no '$needle' in: $out"
}
run=("$cli" run --scenario "$scenario" --report "$tmp/report.json")
expect 2 "--ros2-domain must be a whole number from 0 to 232" "${run[@]}" --ros2 --ros2-domain 233
expect 2 "--ros2-domain must be a whole number from 0 to 232" "${run[@]}" --ros2 --ros2-domain nan
expect 2 "--ros2-loopback needs --ros2" "${run[@]}" --ros2-loopback
expect 2 "--ros2-images needs --ros2" "${run[@]}" --ros2-images 5
expect 2 "the image rate must be 0-1000 Hz" "${run[@]}" --ros2 --ros2-images -1
expect 2 "ROS_DOMAIN_ID='abc' is not a ROS 2 domain id" env ROS_DOMAIN_ID=abc "${run[@]}" --ros2
[ ! -e "$tmp/report.json" ] || fail "a refused run wrote its report"
expect 1 "CYCLONEDDS_URI='file:///nonexistent/cyclone.xml'" \
  env CYCLONEDDS_URI=file:///nonexistent/cyclone.xml "${run[@]}" --ros2 --ros2-domain 94
[ ! -e "$tmp/report.json" ] || fail "a run whose bridge could not start wrote its report"
# --ros2-loopback does not read CYCLONEDDS_URI; ROS_DOMAIN_ID gives the domain.
expect 0 "ros2: ROS 2 domain 95 (loopback only)" \
  env CYCLONEDDS_URI=file:///nonexistent/cyclone.xml ROS_DOMAIN_ID=95 "${run[@]}" --ros2 --ros2-loopback
grep -q '"success_rate": 1' "$tmp/report.json" || fail "the loopback run: $(head -c 300 "$tmp/report.json")"
echo "ros2 options: ok"
