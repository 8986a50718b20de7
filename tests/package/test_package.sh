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
grep -q "usr/share/doc/tfdesigner-dev/html/index.html" <<<"$dev_files" || fail "no API reference in -dev"
for internal in Parallel.h Translate.h; do  # shared by the bundled code, not promised by the SDK
  grep -q "usr/include/tfdesigner/tfd/$internal" <<<"$dev_files" && fail "-dev installs the internal header $internal"
done
grep -q "classtfd_1_1TransferFunction.html" <<<"$dev_files" || fail "the API reference does not document TransferFunction"
if grep -q "testplugins\|test_" <<<"$runtime_files"; then fail "test files leaked into the package"; fi
# What Debian asks of a package: copyright, changelog, manual pages, AppStream, under /usr.
for f in usr/share/doc/tfdesigner/copyright usr/share/doc/tfdesigner/USER_GUIDE.md usr/share/doc/tfdesigner/screenshots/gallery-ch2.png usr/share/doc/tfdesigner/changelog.gz usr/share/man/man1/tfdesigner.1.gz \
         usr/share/man/man1/tfdesigner-cli.1.gz usr/share/metainfo/org.tfdesigner.TFDesigner.metainfo.xml; do
  grep -q "$f" <<<"$runtime_files" || fail "no $f"
done
grep -q "usr/share/doc/tfdesigner-dev/copyright" <<<"$dev_files" || fail "no copyright file in -dev"
if grep -q "usr/local" <<<"$runtime_files$dev_files"; then fail "files under /usr/local"; fi
[[ -n "$(dpkg-deb --ctrl-tarfile "$runtime" | tar -t | grep -x "./triggers")" ]] || fail "no ldconfig trigger"
[[ -n "$(dpkg-deb --ctrl-tarfile "$runtime" | tar -t | grep -x "./shlibs")" ]] || fail "no shlibs file"
desktop-file-validate "$src/packaging/tfdesigner.desktop" || fail "desktop-file-validate"
appstreamcli validate --no-net "$src/packaging/org.tfdesigner.TFDesigner.metainfo.xml" >/dev/null || fail "appstreamcli validate"
# lintian: no error and no warning (the overrides in packaging/debian say why each remaining tag is
# accepted). Run on the release-like package only when the build strips (every build here does:
# CPACK_STRIP_FILES).
echo "-- lintian"
lintian --tag-display-limit 0 "$runtime" "$dev" >"$work/lintian.log" 2>&1 || true
grep -v "root privileges" "$work/lintian.log" || true
if grep -qE "^(E|W): " "$work/lintian.log"; then fail "lintian reports errors or warnings"; fi

root="$work/root"
if [[ $(id -u) -eq 0 ]]; then
  # Installed by dpkg into a throw-away root with its own package database (dependencies are the
  # host's, so they are not checked there; maintainer scripts run without chroot).
  echo "-- dpkg --root install"
  mkdir -p "$root/var/lib/dpkg/info" "$root/var/lib/dpkg/updates" && touch "$root/var/lib/dpkg/status"
  dpkg --root="$root" --force-depends --force-script-chrootless --log=/dev/null -i "$runtime" "$dev" >"$work/dpkg.log" 2>&1 \
    || { cat "$work/dpkg.log"; fail "dpkg could not install the packages"; }
  status=$(dpkg --root="$root" -s tfdesigner)
  grep -q "Status: install ok installed" <<<"$status" || fail "tfdesigner is not installed in the scratch root"
  listed=$(dpkg --root="$root" -L tfdesigner)
  grep -q "/usr/bin/tfdesigner-cli" <<<"$listed" || fail "dpkg does not list the CLI"
else
  dpkg-deb -x "$runtime" "$root"
  dpkg-deb -x "$dev" "$root"
fi

echo "-- installed CLI"
info=$("$root/usr/bin/tfdesigner-cli" info)
echo "$info"
grep -q "160 x 160 x 160" <<<"$info" || fail "installed CLI did not describe the sample"
version=$("$root/usr/bin/tfdesigner-cli" --version)
grep -q "0\.[0-9]" <<<"$version" || fail "no version"

echo "-- example plugin against the installed SDK"
cmake -S "$src/examples/plugin-template" -B "$work/example" -G Ninja -DCMAKE_PREFIX_PATH="$root/usr" \
      -DCMAKE_BUILD_TYPE=Release >"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "example configure"; }
cmake --build "$work/example" >>"$work/example.log" 2>&1 || { cat "$work/example.log"; fail "example build"; }
grep -q "$root/usr/lib" "$work/example/CMakeCache.txt" || fail "the example did not use the installed SDK"
(cd "$work/example" && LD_LIBRARY_PATH="$root/usr/lib/$(gcc -print-multiarch)" ctest --output-on-failure >"$work/example-tests.log" 2>&1) \
  || { cat "$work/example-tests.log"; fail "the example's own tests"; }
plugin=$(ls "$work"/example/plugins/*.so)
echo "built $plugin"
# Nothing of the designers' internals or DCMTK in the SDK.
if grep -q "dcmtk\|BoundaryEmphasis\|SomMap\|MapTransferFunction" <<<"$dev_files"; then fail "designer internals or DCMTK in the SDK"; fi
grep -rq "dcmtk\|DicomImport\|SomReduction" "$root/usr/include/tfdesigner" && fail "an SDK header includes import or designer internals"

cli=("$root/usr/bin/tfdesigner-cli")
export XDG_DATA_HOME="$work/xdg" XDG_CONFIG_HOME="$work/xdg"
echo "-- installed plugin manager loads it with the bundled plugins"
json=$(TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" plugins --json)
echo "$json"
python3 - "$json" <<'PY'
import json, sys
d = json.loads(sys.argv[1])
loaded = {p["id"] for p in d["plugins"] if p["loaded"]}
need = {"org.example.bands", "org.tfdesigner.manual", "org.tfdesigner.history", "org.tfdesigner.som"}
missing = need - loaded
assert not missing, f"not loaded: {missing}; failures: {[p for p in d['plugins'] if not p['loaded']]}"
commands = {c["name"]: c["plugin"] for c in d["commands"]}
assert commands.get("bands") == "org.example.bands", commands
PY
# (Captured first: grep -q stops reading early, and under pipefail the writer's SIGPIPE would fail.)
help=$(TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" --help)
grep -q "bands \[--volume" <<<"$help" || fail "--help does not list the example's command"

echo "-- the example's kind renders through the installed CLI as its table says"
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" bands --volume sample:64 --band 40:120:#f0c8a0:0.5 \
  --band 700:300:#ffffff:0.9 -o "$work/bands.json" --as-1d "$work/one.json" || fail "bands command"
grep -q '"kind": "org.example.bands"' "$work/bands.json" || fail "bands.json is not of the example's kind"
for tf in bands one; do
  TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" render sample:64 --tf "$work/$tf.json" --size 160x160 \
    --shading -o "$work/$tf.png" || fail "render with $tf.json"
done
python3 - "$work/bands.png" "$work/one.png" "$src/tests/package" <<'PY'
import sys
sys.path.insert(0, sys.argv[3])
from png_pixels import BACKGROUND, pixels
wa, ha, ba, a = pixels(sys.argv[1]); wb, hb, bb, b = pixels(sys.argv[2])
assert (wa, ha) == (wb, hb)
worst = max(abs(a[y][x * ba + c] - b[y][x * bb + c]) for y in range(ha) for x in range(wa) for c in range(3))
lit = sum(1 for y in range(ha) for x in range(wa) if tuple(a[y][x * ba:x * ba + 3]) != BACKGROUND)
print(f"bands kind vs its 1D table: largest channel difference {worst}, {lit} pixels lit")
assert worst <= 1, worst
assert lit > wa * ha // 10, lit
PY
echo "-- the example's kind gets what a 1D TF gets: a legend, a ParaView export, other tools' TF files"
# Keyed on its classification (a 1D table), not on its kind: the legend bar appears at the right
# edge, ParaView gets its table as RGB points, and a Slicer file holds it too.
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" render sample:64 --tf "$work/bands.json" --size 160x160 --legend \
  -o "$work/bands-legend.png" || fail "render --legend with the example's kind"
cmp -s "$work/bands.png" "$work/bands-legend.png" && fail "--legend drew nothing for the example's kind"
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" export-paraview sample:64 --tf "$work/bands.json" -o "$work/bands-pv" \
  >"$work/bands-pv.log" 2>&1 || { cat "$work/bands-pv.log"; fail "export-paraview with the example's kind"; }
python3 - "$work/bands-pv/transfer_function.json" <<'PY' || fail "ParaView's TF for the example's kind"
import json, sys
maps = json.load(open(sys.argv[1]))
rgb, alpha = maps[0]["RGBPoints"], maps[0]["Points"]
assert len(rgb) == 4 * 512 and len(alpha) == 4 * 512, (len(rgb), len(alpha))
# The band at 40 (opacity 0.5, #f0c8a0) peaks there, in its colour; the white band (700, 0.9),
# cut by the sample's range (up to 687), is the most opaque, in white.
near = min(range(0, len(alpha), 4), key=lambda i: abs(alpha[i] - 40))
assert abs(alpha[near] - 40) < 3 and abs(alpha[near + 1] - 0.5) < 0.02, alpha[near:near + 2]
assert all(abs(rgb[near + 1 + k] - c / 255) < 0.01 for k, c in enumerate((0xf0, 0xc8, 0xa0))), rgb[near:near + 4]
best = max(range(0, len(alpha), 4), key=lambda i: alpha[i + 1])
assert alpha[best] > 600 and alpha[best + 1] > 0.75 and min(rgb[best + 1:best + 4]) > 0.99, (alpha[best:best + 2], rgb[best:best + 4])
print("ParaView map of the bands kind: 512 points; %.2f at %.0f; peak %.2f at %.0f" % (alpha[near + 1], alpha[near], alpha[best + 1], alpha[best]))
PY
grep -q "written as its 1D table" "$work/bands-pv.log" || fail "export-paraview did not say the kind goes as its table"
# The example's file format (a TfFileFormat it registers): there and back through tf convert.
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" tf convert "$work/bands.json" "$work/bands.bands.csv" \
  || fail "tf convert to the example's format"
grep -q "^# range" "$work/bands.bands.csv" || fail "the example's format was not written"
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" tf convert "$work/bands.bands.csv" "$work/bands-back.json" \
  || fail "tf convert from the example's format"
grep -q '"kind": "org.example.bands"' "$work/bands-back.json" || fail "the example's format did not read back as its kind"

echo "-- the example's 2D kind (a table over value and the derived gradient) renders, on boundaries only"
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" bands --volume sample:64 --band 40:120:#f0c8a0:0.5 \
  --band 700:300:#ffffff:0.9 --edge 0.05:0.3 -o "$work/edge.json" || fail "bands --edge"
grep -q '"kind": "org.example.edge-bands"' "$work/edge.json" || fail "edge.json is not of the example's 2D kind"
TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" render sample:64 --tf "$work/edge.json" --size 160x160 --shading \
  -o "$work/edge.png" || fail "render with the example's 2D kind"
python3 - "$work/edge.png" "$work/bands.png" "$src/tests/package" <<'PY' || fail "the 2D kind's picture"
import sys
sys.path.insert(0, sys.argv[3])
from png_pixels import lit
edge, n = lit(sys.argv[1]); full, _ = lit(sys.argv[2])
print(f"edge-bands: {edge} pixels lit, bands: {full}")
assert n // 50 < edge < full, (edge, full)  # something, and less than the bands everywhere
PY
# A 2D table has no one colour per value: no legend (said), and Slicer's 1D file refuses it by kind.
out=$(TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" render sample:64 --tf "$work/edge.json" --size 64x64 --legend \
  -o "$work/edge-legend.png" 2>&1) || fail "render --legend with the 2D kind: $out"
grep -q "no colour legend" <<<"$out" || fail "the missing legend is not said: $out"
if out=$(TFDESIGNER_PLUGIN_PATH="$work/example/plugins" "${cli[@]}" tf convert "$work/edge.json" "$work/edge.vp" 2>&1); then
  fail "a 2D kind was written as a Slicer 1D file"
fi
grep -q "org.example.edge-bands" <<<"$out" || fail "the refusal does not name the kind: $out"
# Without the plugin the kind is named, not drawn as an empty box.
if out=$("${cli[@]}" --plugin-path "$work/nowhere" render sample:64 --tf "$work/bands.json" -o "$work/x.png" 2>&1); then
  fail "rendering a kind whose plugin is missing succeeded"
fi
grep -q "org.example.bands" <<<"$out" || fail "the missing kind is not named: $out"

if [[ -n "${DISPLAY:-}" ]]; then
  echo "-- installed app starts with it and draws its kind"
  python3 - "$work/bands.json" "$work/bands.tfds" <<'PY'
import json, sys
tf = json.load(open(sys.argv[1]))
json.dump({"format": "tfdesigner-session", "version": 1, "volume": {"source": "sample:64"}, "transferFunction": tf,
           "view": {}, "history": {}}, open(sys.argv[2], "w"))
PY
  TFDESIGNER_PLUGIN_PATH="$work/example/plugins" timeout 120 "$root/usr/bin/tfdesigner" --screenshot "$work/app.png" "$work/bands.tfds" \
    || fail "installed app failed (status $?) on a session with the example's kind"
  [[ -s "$work/app.png" ]] || fail "installed app wrote no screenshot"
  status=0
  timeout 120 "$root/usr/bin/tfdesigner" --plugin-path "$work/nowhere" --screenshot "$work/app-missing.png" "$work/bands.tfds" \
    2>"$work/app-missing.log" || status=$?
  [[ $status == 3 ]] || { cat "$work/app-missing.log"; fail "without the plugin the app should report the undrawable kind (status $status)"; }
  grep -q "org.example.bands" "$work/app-missing.log" || fail "the app did not name the missing kind"
fi
echo "package test passed"
