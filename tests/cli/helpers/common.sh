# Sourced by tests/cli/*.sh. Each test runs in a fresh temporary folder.
set -euo pipefail
# A command that ends a test through set -e names itself, so that no test
# fails with an empty log (pipeline_demo_small once did: a kill that lost a
# race with the process it aimed at).
trap 'echo "FAIL: ${BASH_SOURCE[0]}:$LINENO: \"$BASH_COMMAND\" exited $?" >&2' ERR
BIN=${FOLDKIT_BIN:?FOLDKIT_BIN not set (run through tests/run.sh)}
SHARED=${FOLDKIT_SHARED:-}
PY=/usr/bin/python3

fail() { echo "FAIL: $*" >&2; exit 1; }
skip() { echo "$*"; exit 77; }
need_shared() { [ -f "$SHARED/data/$1" ] || skip "skipped: $SHARED/data/$1 absent"; }

# expect_error STATUS PATTERN -- command...: the command must exit with STATUS
# and print PATTERN (extended regex) on stderr.
expect_error() {
  local want=$1 pattern=$2; shift 3
  local rc=0
  "$@" >out.txt 2>err.txt || rc=$?
  [ "$rc" -eq "$want" ] || { cat err.txt >&2; fail "'$*' exited $rc, expected $want"; }
  grep -Eq -- "$pattern" err.txt || { cat err.txt >&2; fail "'$*' stderr lacks /$pattern/"; }
}

# cube_mesh: a Netgen .mesh of the cube [100,110] x [200,210] x [300,310]
# (volume 1000) split into six tets around its diagonal, written by hand: an
# independent golden input whose corners and volume are known exactly.
cube_mesh() {
  cat <<'M'
8
100 200 300
110 200 300
110 210 300
100 210 300
100 200 310
110 200 310
110 210 310
100 210 310
6
1 1 2 3 7
1 1 3 4 7
1 1 4 8 7
1 1 8 5 7
1 1 5 6 7
1 1 6 2 7
0
M
}

# strip_provenance FILE: the file without the provenance every output records
# (docs/design.md section 3.6): the root attributes line of .vtu/.pvd, the
# title of legacy .vtk, the '#' lines of CSV, the .foldkit member of JSON.
# same_data A B: A and B are the same bytes apart from it (two runs of one
# command with other --threads or -o differ only in their command line).
strip_provenance() {
  case $1 in
    *.json) $PY -c 'import json, sys
d = json.load(open(sys.argv[1]))
d.pop("foldkit", None)
print(json.dumps(d))' "$1" ;;
    *.vtk) sed '2s/.*/foldkit/' "$1" ;;
    *.csv) grep -v '^#' "$1" ;;
    *) sed '/^  foldkit_version=/d' "$1" ;;
  esac
}
same_data() { cmp -s <(strip_provenance "$1") <(strip_provenance "$2"); }

# demo_pipeline W R [make args...]: the demo pipeline (pipelines/demo.mk) of
# this checkout on a small mesh, work folder ./W, results ./R: GA 22 22.5 23,
# pictures at 22 and 23, 120 eigenpairs, grow on one thread. The make args
# follow these, and on make's command line the last assignment of a variable
# wins: demo_pipeline w r PICTURES=23 draws GA 23 only.
REPO_ROOT=$(cd "${BASH_SOURCE[0]%/*}/../../.." && pwd)
demo_pipeline() {
  local w=$1 r=$2; shift 2
  make --no-print-directory -C "$REPO_ROOT" -f pipelines/demo.mk BIN="$BIN" W="$PWD/$w" R="$PWD/$r" \
    GA="22 22.5 23" PICTURES="22 23" SPANGY_OPTS="--eigenpairs 120" \
    PREP_OPTS="--surface-spacing 0.12 --interior-spacing 0.3" GROW_OPTS="--threads 1" "$@"
}

# uv_sphere NLAT NLON RADIUS [XSCALE] > file.off: a closed UV sphere of
# NLAT latitude bands and NLON longitudes ((NLAT - 1) NLON + 2 vertices,
# each ring turned 0.3 rad from the last), poles on the z axis; z scaled by
# XSCALE (default 1; above 1 a prolate spheroid, whose small lambda_1 A needs
# fewer eigenpairs than a sphere's). Outward triangles, %.17g coordinates.
uv_sphere() {
  awk -v nlat="$1" -v nlon="$2" -v R="$3" -v sx="${4:-1}" 'BEGIN {
    pi = atan2(0, -1); nv = (nlat - 1) * nlon + 2; nf = 2 * nlon * (nlat - 1)
    print "OFF"; print nv, nf, 0
    printf "%.17g %.17g %.17g\n", 0, 0, R * sx
    for (i = 1; i < nlat; i++) for (j = 0; j < nlon; j++) {
      t = pi * i / nlat; p = 2 * pi * j / nlon + 0.3 * i
      printf "%.17g %.17g %.17g\n", R * sin(t) * cos(p), R * sin(t) * sin(p), R * sx * cos(t)
    }
    printf "%.17g %.17g %.17g\n", 0, 0, -R * sx
    s = nv - 1
    for (j = 0; j < nlon; j++) print 3, 0, 1 + j, 1 + (j + 1) % nlon
    for (i = 1; i < nlat - 1; i++) for (j = 0; j < nlon; j++) {
      a = 1 + (i - 1) * nlon + j; b = 1 + (i - 1) * nlon + (j + 1) % nlon
      c = a + nlon; d = b + nlon
      print 3, a, c, d; print 3, a, d, b
    }
    for (j = 0; j < nlon; j++) print 3, s, 1 + (nlat - 2) * nlon + (j + 1) % nlon, 1 + (nlat - 2) * nlon + j
  }'
}
