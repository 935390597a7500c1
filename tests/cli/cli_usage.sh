#!/usr/bin/env bash
# One usage-error convention for every tool (docs/design.md sections 2.1,
# 2.2): an unknown option, a missing positional and a bad value each exit 2
# with exactly the two lines
#   <tool>: error: <message>
#   Run '<tool> --help' for usage.
# positionals are named in upper case, and -o /dev/null needs no --force.
# The list of tools is tools/*.cpp, so a new tool is held to it too.
. "$(dirname "$0")/helpers/common.sh"
root=$(cd "$(dirname "$0")/../.." && pwd)

# A command line each tool parses (the inputs need not exist: parsing comes
# first), and the option of a floating-point value.
declare -A args float
args[gi]="s.vtu";                                  float[gi]=""
args[grow]="s.vtu --to-ga 23 -o o.vtu";            float[grow]="--dt-scale"
args[json-diff]="a.json b.json";                   float[json-diff]="--rtol"
args[mesh-convert]="s.vtu -o o.vtu";               float[mesh-convert]=""
args[mesh-diff]="a.vtu b.vtu";                     float[mesh-diff]="--atol"
args[mesh-prep]="-o o.vtu";                        float[mesh-prep]="--surface-spacing"
args[montage]="a.png -o o.png";                    float[montage]=""
args[render]="s.vtu -o o.png";                     float[render]="--zoom"
args[scene-slab]="-o o.vtu";                       float[scene-slab]="--spacing"
args[series]="s.vtu -o o.pvd";                     float[series]=""
args[slab-onset]="--lambda-over-h 2 -o o.csv";     float[slab-onset]="--ratio"
args[richardson]="l.txt";                        float[richardson]="--safety"
args[shape-gen]="icosphere -o o.vtu";              float[shape-gen]="--radius"
args[spangy]="s.vtu";                              float[spangy]="--max-memory-gib"
args[study-table]="1,s.vtu,g.json,p.json";         float[study-table]=""
args[surface-check]="s.vtu";                       float[surface-check]=""
args[surface-extract]="s.vtu -o o.vtu";            float[surface-extract]=""
args[volume-fit]="s.vtu";                          float[volume-fit]="--check"
args[wrinkle-measure]="s.vtu";                     float[wrinkle-measure]=""

# usage_error TOOL PATTERN -- command...: exit 2, stderr exactly the two
# lines, the first matching "^TOOL: error: PATTERN".
usage_error() {
  local tool=$1 pattern=$2; shift 3
  local rc=0
  "$@" >out.txt 2>err.txt </dev/null || rc=$?
  [ "$rc" -eq 2 ] || { cat err.txt >&2; fail "'$*' exited $rc, expected 2"; }
  [ "$(wc -l <err.txt)" -eq 2 ] || { cat err.txt >&2; fail "'$*': stderr is not two lines"; }
  head -n1 err.txt | grep -Eq -- "^$tool: error: $pattern" ||
    { cat err.txt >&2; fail "'$*': first line is not '$tool: error: $pattern'"; }
  [ "$(sed -n 2p err.txt)" = "Run '$tool --help' for usage." ] ||
    { cat err.txt >&2; fail "'$*': second line is not the --help hint"; }
}

n=0
for src in "$root"/tools/*.cpp; do
  t=$(basename "$src" .cpp)
  [ -n "${args[$t]+x}" ] || fail "tools/$t.cpp: no command line for $t in this test"
  # shellcheck disable=SC2206
  a=(${args[$t]})
  usage_error "$t" "The following argument was not expected: --no-such-option" -- \
    "$BIN/$t" "${a[@]}" --no-such-option
  usage_error "$t" "--threads: must be an integer, got 'many'" -- "$BIN/$t" "${a[@]}" --threads many
  usage_error "$t" "--threads: Value 0 not in range" -- "$BIN/$t" "${a[@]}" --threads 0
  if [ -n "${float[$t]}" ]; then
    usage_error "$t" "${float[$t]}: must be a number, got 'x1'" -- "$BIN/$t" "${a[@]}" "${float[$t]}" x1
  fi
  # Missing positional (or, for tools without one, their required -o / input).
  usage_error "$t" "" -- "$BIN/$t"
  # Positionals in --help: upper case.
  "$BIN/$t" --help >help.txt || fail "$t --help failed"
  awk '/^POSITIONALS:/ { p = 1; next } /^[A-Z]+:/ { p = 0 } p && NF { print $1 }' help.txt >pos.txt
  if grep -vEx '[A-Z][A-Z_]*' pos.txt; then fail "$t: positional not in upper case (above)"; fi
  n=$((n + 1))
done
want=$(ls "$root"/tools/*.cpp | wc -l)
[ "$n" -eq "$want" ] || fail "$n tools checked, expected $want (every tools/*.cpp)"

# A usage error found by the tool itself (not CLI11) has the same two lines.
usage_error volume-fit "no input" -- "$BIN/volume-fit"
usage_error gi "--format: xml not in \{json,line\}" -- "$BIN/gi" s.vtu --format xml
echo keep >exists.json
usage_error gi "output 'exists.json' exists; use --force" -- "$BIN/gi" s.vtu -o exists.json

# -o /dev/null without --force, for every tool that writes a file with -o.
"$BIN/shape-gen" icosphere --subdivisions 2 -q -o s.vtu
"$BIN/mesh-prep" --surface-spacing 0.2 --interior-spacing 0.4 -q -o st.vtu
"$BIN/scene-slab" --nx 4 --ny 1 --nz 2 -q -o slab.vtu
"$BIN/surface-extract" st.vtu -q -o surf.vtu
{ echo "GA,volume_ml,bll_mm"; for g in 22 24 26 28; do echo "$g,$((g * 3)),$((g + 10))"; done; } >t.csv
for cmd in "gi s.vtu" "surface-check s.vtu" "spangy s.vtu --eigenpairs 20" "shape-gen icosphere" \
  "mesh-convert s.vtu" "render s.vtu --width 32 --height 32" "surface-extract st.vtu" \
  "grow st.vtu --to-ga 22.01" "mesh-prep --surface-spacing 0.2 --interior-spacing 0.4" \
  "scene-slab --nx 4 --ny 1 --nz 2" "series surf.vtu" "volume-fit --csv t.csv" "wrinkle-measure slab.vtu"; do
  # shellcheck disable=SC2086
  $BIN/$cmd -q -o /dev/null 2>err.txt || { cat err.txt; fail "$cmd -o /dev/null refused"; }
done
"$BIN/render" s.vtu --width 32 --height 32 -q -o p.png
"$BIN/montage" p.png -q -o /dev/null || fail "montage -o /dev/null refused"
[ -c /dev/null ] || fail "/dev/null is no longer a character device"
# A bad value of a hidden deprecated spelling is named as typed (CLI11 gives
# hidden options no name: the message began ": Value"), and a sign check
# says what is wrong without printing DBL_MAX.
usage_error slab-onset "--tol: Value -1 is not positive$" -- "$BIN/slab-onset" --lambda-over-h 1 -o o.csv --tol -1
usage_error richardson "--safety: Value 0 is not positive$" -- "$BIN/richardson" l.txt --safety 0
echo "cli usage ok: $n tools"
