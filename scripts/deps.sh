#!/usr/bin/env bash
# Installs the Debian 12 packages foldkit needs, only those that are missing.
# `deps.sh` installs what building and running need (make demo, paper, bench);
# `deps.sh test` adds what only the tests use (make test, make deps). With
# everything present it installs nothing and needs no root, so the pipelines
# run as any user on a prepared machine; otherwise run it as root (or with
# sudo available).
set -euo pipefail
pkgs=(
  g++ make git time
  libeigen3-dev      # dense/sparse linear algebra, sparse LDL^T
  libcgal-dev        # Mesh_3 tetrahedralisation, convex_hull_3, AABB trees
  libgmp-dev libmpfr-dev  # exact arithmetic CGAL links against
  libgsl-dev         # least-squares polynomial fits (volume-fit)
  libarpack2-dev     # shift-invert Lanczos eigen-solver (spangy)
  libsuitesparse-dev # CHOLMOD sparse LDL^T for spangy's shift-invert solves
  zlib1g-dev         # compressed VTK XML arrays, gzip GIFTI, PNG
  libcli11-dev       # command-line parsing for every tool
  nlohmann-json3-dev # JSON results
  libbenchmark-dev   # make bench
  gnuplot-nox        # charts
  jq                 # pipelines/spangy_accuracy: collecting JSON results into CSV
)
test_pkgs=(
  libgtest-dev       # unit tests
  python3-meshio     # tests only: proves our VTK files are readable by meshio
  slurm-wlm slurmctld slurmd  # tests only: a one-node Slurm for tests/cli/slurm_paper.sh
  munge              # Slurm's authentication daemon (started by that test, in its temp dir)
  connectome-workbench # tests only: wb_command opens our GIFTI files (tests/cli/gifti_workbench.sh)
  python3-nibabel    # tests only: reads our GIFTI, writes FreeSurfer surfaces for our readers
  python3-vtk9       # tests only: reads our .pvd/.vtu time series (tests/cli/paraview_series.sh)
  clang libclang-rt-14-dev  # tests only: libFuzzer targets (make fuzz, tests/run.sh) and TSan
  libomp-dev         # tests only: LLVM's OpenMP for make test-tsan (pulls libomp-14-dev: libarcher.so, and libomp5-14)
)
[ "${1:-}" = test ] && pkgs+=("${test_pkgs[@]}")
missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0
echo "deps: installing ${missing[*]}" >&2
SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO=sudo
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
