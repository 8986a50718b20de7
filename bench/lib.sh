# What the GL benchmark scripts share (sourced, after `set -euo pipefail`): with `build` set to the
# build folder, `cli` (tfdesigner-cli), `work` (a temporary folder removed on exit), `run` (a
# command under Xvfb, its last line of output), `field` (one number of a JSON line, rounded) and
# `ratio` (A / B as 1.23x). bench_scans converts mricron's ch2 MRI and the 1 mm head CT
# (make_clinical_ct.py) to $work/ch2.mha and $work/ct.mha.
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cli="$build/bin/tfdesigner-cli"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { xvfb-run -a -s "-screen 0 1280x1024x24" "$@" 2>/dev/null | tail -1; }
# (the JSON on standard input: a gallery's is longer than one argument may be)
field() { printf '%s' "$2" | /usr/bin/python3 -c "import json,sys; print(round(json.load(sys.stdin)['$1'], 1))"; }
ratio() { /usr/bin/python3 -c "print(f'{$1/$2:.2f}x')"; }
bench_scans() {
  local ct
  mapfile -t ct < <(/usr/bin/python3 "$here/make_clinical_ct.py" "$build/bench-data")
  "$cli" convert "${ct[0]}" -o "$work/ct.mha" >/dev/null 2>&1
  "$cli" convert /usr/share/mricron/templates/ch2.nii.gz -o "$work/ch2.mha" >/dev/null 2>&1
}
