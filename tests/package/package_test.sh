#!/usr/bin/env bash
# The Debian package as a user gets it: `cpack -G DEB` on this build, then
#  - its name, control fields and contents (binaries, resources, desktop entry, icon, man pages,
#    copyright, docs);
#  - its Depends name the package of every shared library the binaries link directly (checked
#    with dpkg -S against this machine's Debian 12 packages), and dlib's landmark model;
#  - the files unpacked into an empty folder run: `activegaze-cli run --scenario look_at_cup`
#    finds the installed resources (not the source tree's) and finds the cup.
# (A full install into a fresh Debian 12 root is measured in docs/packaging.md; it needs the
# network for the dependencies.)
set -euo pipefail
build=${1:?usage: package_test.sh BUILD_DIR}
build=$(cd "$build" && pwd)
fail() { echo "FAIL: $*"; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
version=$(sed -n 's/^CMAKE_PROJECT_VERSION:STATIC=//p' "$build/CMakeCache.txt")
[ -n "$version" ] || fail "no project version in $build/CMakeCache.txt"
(cd "$build" && cpack -G DEB -B "$tmp/out" >"$tmp/cpack.log" 2>&1) || { cat "$tmp/cpack.log"; fail "cpack"; }
arch=$(dpkg --print-architecture)
deb="$tmp/out/activegaze_${version}_${arch}.deb"
[ -f "$deb" ] || fail "no $deb: $(ls "$tmp/out")"

field() { dpkg-deb -f "$deb" "$1"; }
[ "$(field Package)" = activegaze ] || fail "Package: $(field Package)"
[ "$(field Version)" = "$version" ] || fail "Version: $(field Version)"
[ "$(field Architecture)" = "$arch" ] || fail "Architecture: $(field Architecture)"
depends=$(field Depends)
# The package names in Depends, alternatives and version constraints dropped.
tr ',|' '\n\n' <<<"$depends" | sed 's/(.*)//; s/ //g' | grep -v '^$' | sort -u > "$tmp/depends"
grep -qx libdlib-data "$tmp/depends" || fail "Depends lacks libdlib-data (the landmark model): $depends"

dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' > "$tmp/contents"
for f in /usr/bin/activegaze /usr/bin/activegaze-cli \
    /usr/share/activegaze/resources/scenarios/look_at_cup.json \
    /usr/share/activegaze/resources/faces/astronaut.png \
    /usr/share/activegaze/resources/skin/skin_chart.yml \
    /usr/share/applications/activegaze.desktop \
    /usr/share/icons/hicolor/scalable/apps/activegaze.svg \
    /usr/share/man/man1/activegaze-cli.1.gz /usr/share/man/man1/activegaze.1.gz \
    /usr/share/doc/activegaze/copyright /usr/share/doc/activegaze/changelog.gz \
    /usr/share/doc/activegaze/docs/ros2.md; do
  grep -qx "$f" "$tmp/contents" || fail "the package lacks $f"
done
# Nothing from the build or source tree, no tests, no static libraries.
if grep -E '\.a$|_test$|/build/|/work/' "$tmp/contents"; then fail "stray files in the package"; fi

mkdir "$tmp/root"
dpkg-deb -x "$deb" "$tmp/root"
grep -q '^Exec=activegaze$' "$tmp/root/usr/share/applications/activegaze.desktop" || fail "desktop Exec"
grep -q '^Icon=activegaze$' "$tmp/root/usr/share/applications/activegaze.desktop" || fail "desktop Icon"
zcat "$tmp/root/usr/share/man/man1/activegaze-cli.1.gz" | grep -q '^\.TH ACTIVEGAZE-CLI 1' || fail "man page"
if command -v groff >/dev/null; then
  warnings=$(zcat "$tmp/root/usr/share/man/man1/activegaze-cli.1.gz" | groff -man -Tutf8 -ww 2>&1 >/dev/null || true)
  [ -z "$warnings" ] || fail "man page warnings: $warnings"
fi

# Every library the binaries link directly comes from a package in Depends.
for bin in "$tmp/root/usr/bin/activegaze" "$tmp/root/usr/bin/activegaze-cli"; do
  ldd "$bin" > "$tmp/ldd"
  grep -q 'not found' "$tmp/ldd" && fail "$(basename "$bin"): $(grep 'not found' "$tmp/ldd")"
  for soname in $(objdump -p "$bin" | awk '$1 == "NEEDED" {print $2}'); do
    path=$(awk -v s="$soname" '$1 == s && $2 == "=>" {print $3}' "$tmp/ldd")
    [ -n "$path" ] || fail "$(basename "$bin"): $soname not resolved"
    pkg=$(dpkg -S "$path" 2>/dev/null || dpkg -S "$(readlink -f "$path")" 2>/dev/null ||
          dpkg -S "${path#/usr}" 2>/dev/null || true)
    pkg=${pkg%%:*}
    [ -n "$pkg" ] || fail "$(basename "$bin"): no Debian package owns $path ($soname)"
    grep -qx "$pkg" "$tmp/depends" || fail "$(basename "$bin") links $soname ($pkg), not in Depends: $depends"
  done
done

# Run from the unpacked files, anywhere but the source tree, with no AG_RESOURCE_DIR.
cd "$tmp"
unset AG_RESOURCE_DIR
"$tmp/root/usr/bin/activegaze-cli" --version > version.txt
grep -qx "resources: $tmp/root/usr/share/activegaze/resources" version.txt || fail "$(cat version.txt)"
"$tmp/root/usr/bin/activegaze-cli" run --scenario look_at_cup --report "$tmp/report.json" 2> run.log ||
  { cat run.log; fail "run"; }
grep -q '"scenario": "look_at_cup"' "$tmp/report.json" || fail "report: $(head -c 300 "$tmp/report.json")"
grep -q '"success_rate": 1.0,' "$tmp/report.json" || fail "the cup not found: $(grep success_rate "$tmp/report.json")"
echo "package: $(basename "$deb") ($(du -k "$deb" | cut -f1) KiB), $(wc -l < "$tmp/depends") dependencies: ok"
