#!/usr/bin/env bash
# Packaging, end to end: cpack makes the .debs; they are unpacked into a scratch root; the installed
# CLI describes the sample; examples/plugin-template builds out of tree against the installed SDK;
# the installed CLI and the installed app load it with the bundled plugins.
#   test_package.sh <build dir> <source dir>
set -euo pipefail
build=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

echo "-- cpack"
(cd "$build" && cpack -G DEB -B "$work/debs" >"$work/cpack.log" 2>&1) || { cat "$work/cpack.log"; fail "cpack failed"; }
runtime=$(ls "$work"/debs/tfdesigner_*.deb)
dev=$(ls "$work"/debs/tfdesigner-dev_*.deb)
depends=$(dpkg-deb -f "$runtime" Depends)
runtime_files=$(dpkg-deb -c "$runtime")
dev_files=$(dpkg-deb -c "$dev")
echo "Depends: $depends"
[[ "$depends" == *libqt6widgets6* && "$depends" == *libc6* ]] || fail "Depends does not come from shlibdeps: $depends"
grep -q "usr/share/applications/tfdesigner.desktop" <<<"$runtime_files" || fail "no desktop file"
grep -q "usr/share/icons/hicolor/scalable/apps/tfdesigner.svg" <<<"$runtime_files" || fail "no SVG icon"
grep -q "usr/share/icons/hicolor/48x48/apps/tfdesigner.png" <<<"$runtime_files" || fail "no PNG icon"
grep -q "tfdesigner/plugins/libtfd_manual.so" <<<"$runtime_files" || fail "no bundled plugins"
grep -q "usr/include/tfdesigner/tfd/PluginInterface.h" <<<"$dev_files" || fail "no SDK headers"
grep -q "cmake/TFDesigner/TFDesignerConfig.cmake" <<<"$dev_files" || fail "no CMake package"
if grep -q "testplugins\|test_" <<<"$runtime_files"; then fail "test files leaked into the package"; fi

root="$work/root"
dpkg-deb -x "$runtime" "$root"
dpkg-deb -x "$dev" "$root"

echo "-- installed CLI"
info=$("$root/usr/bin/tfdesigner-cli" info)
echo "$info"
grep -q "160 x 160 x 160" <<<"$info" || fail "installed CLI did not describe the sample"
"$root/usr/bin/tfdesigner-cli" --version | grep -q "0\.[0-9]" || fail "no version"

echo "-- example plugin against the installed SDK"
cmake -S "$src/examples/plugin-template" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$root/usr" \
      -DCMAKE_BUILD_TYPE=Release >"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "example configure"; }
cmake --build "$work/example" >>"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "example build"; }
grep -q "$root/usr/lib" "$work/example/CMakeCache.txt" <<<"$runtime_files" || fail "the example did not use the installed SDK"
plugin=$(ls "$work"/example/plugins/*.so)
echo "built $plugin"

echo "-- installed plugin manager loads it"
json=$(TFDESIGNER_PLUGIN_PATH="$work/example/plugins" XDG_DATA_HOME="$work/xdg" "$root/usr/bin/tfdesigner-cli" plugins --json)
echo "$json"
python3 - "$json" <<'PY'
import json, sys
d = json.loads(sys.argv[1])
loaded = {p["id"] for p in d["plugins"] if p["loaded"]}
need = {"org.example.opacity-tools", "org.tfdesigner.manual", "org.tfdesigner.history"}
missing = need - loaded
assert not missing, f"not loaded: {missing}; failures: {[p for p in d['plugins'] if not p['loaded']]}"
PY

if [[ -n "${DISPLAY:-}" ]]; then
  echo "-- installed app starts with it"
  TFDESIGNER_PLUGIN_PATH="$work/example/plugins" XDG_CONFIG_HOME="$work/xdg" XDG_DATA_HOME="$work/xdg" \
    timeout 120 "$root/usr/bin/tfdesigner" --screenshot "$work/app.png" || fail "installed app failed"
  [[ -s "$work/app.png" ]] || fail "installed app wrote no screenshot"
fi
echo "package test passed"
