#!/usr/bin/env bash
# Layout rules CI enforces (DESIGN.md, STYLE.md), run by ctest:
#  1. no file under core/ includes a Qt header;
#  2. no C++ source under core/, widgets/ or app/ exceeds 800 lines.
# Usage: check_layout.sh REPO_ROOT. Exits non-zero and names the offending files.
set -u
root=${1:?usage: check_layout.sh REPO_ROOT}
status=0
if [ -d "$root/core" ]; then
  qt=$(grep -rlE '^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"](Q[A-Za-z]|Qt[A-Za-z]*/)' "$root/core" 2>/dev/null)
  if [ -n "$qt" ]; then
    echo "core/ must not include Qt headers (DESIGN.md); offending files:"
    echo "$qt" | sed 's/^/  /'
    status=1
  fi
fi
for dir in core widgets app; do
  [ -d "$root/$dir" ] || continue
  while IFS= read -r f; do
    n=$(wc -l < "$f")
    if [ "$n" -gt 800 ]; then
      echo "$f has $n lines; STYLE.md asks to split sources before 800"
      status=1
    fi
  done < <(find "$root/$dir" -type f \( -name '*.cc' -o -name '*.h' -o -name '*.cpp' \))
done
[ $status -eq 0 ] && echo "layout ok: $root"
exit $status
