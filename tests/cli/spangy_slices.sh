#!/usr/bin/env bash
# spangy on slam_example_mesh at N = 2300: once failed with a slice
# disagreement (an LDL^T shift with huge pivot growth). Bands B0..B5 lie
# wholly below lambda_1499 on this mesh, so they must equal the N = 1500
# run's; B6 holds more eigenpairs at N = 2300, so its power cannot fall.
source "${BASH_SOURCE%/*}/helpers/common.sh"
need_shared slam_example_mesh.gii
m=$SHARED/data/slam_example_mesh.gii
"$BIN/spangy" "$m" --eigenpairs 1500 -q -o n1500.json || fail "N = 1500 failed"
"$BIN/spangy" "$m" --eigenpairs 2300 -q -o n2300.json || fail "N = 2300 failed"
jq -e -s '(.[0].band_ranges[5][1] < 1499) and
  ([range(0; 6) as $k | ((.[0].band_power[$k] - .[1].band_power[$k]) / .[0].band_power[$k] | fabs) < 1e-6] | all)
  and (.[1].band_power[6] >= .[0].band_power[6])' n1500.json n2300.json > /dev/null ||
  fail "band powers of N = 1500 and 2300 disagree: $(jq -c .band_power n1500.json) vs $(jq -c .band_power n2300.json)"
echo ok
