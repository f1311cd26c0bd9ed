#!/usr/bin/env bash
# Fails when any translations/activegaze_<lang>.ts misses a user-visible string of the sources or
# has an unfinished entry. lupdate re-reads the sources into a copy of each .ts: a string new in
# the sources arrives unfinished, one gone from them is marked vanished.
set -euo pipefail
root=${1:?usage: check_translations.sh SOURCE_ROOT}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
status=0
for ts in "$root"/translations/activegaze_*.ts; do
  copy="$tmp/$(basename "$ts")"
  cp "$ts" "$copy"
  (cd "$root" && lupdate -silent -locations none -I . -tr-function-alias QT_TRANSLATE_NOOP+=AG_TR_NOOP \
     widgets app/gui core/pipeline/engine_parameters.cc -ts "$copy") >/dev/null
  unfinished=$(grep -c 'type="unfinished"' "$copy" || true)
  vanished=$(grep -c 'type="vanished"\|type="obsolete"' "$copy" || true)
  total=$(grep -c '<source>' "$copy" || true)
  echo "$(basename "$ts"): $total strings, $unfinished unfinished or missing, $vanished vanished"
  if [ "$unfinished" -ne 0 ] || [ "$vanished" -ne 0 ] || [ "$total" -lt 100 ]; then
    grep -B3 'type="unfinished"' "$copy" | grep '<source>' | head -20 || true
    status=1
  fi
done
exit $status
