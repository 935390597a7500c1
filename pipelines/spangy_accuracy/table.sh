#!/usr/bin/env bash
# table.sh CSV MESH: markdown table of one mesh's rows of spangy_accuracy.csv
# (as quoted in results/convergence/SPANGY.md).
set -euo pipefail
awk -F, -v mesh="\"$2\"" '
  function v(x) { return x == "" ? "-" : sprintf("%.4g", x) }
  NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); c[$i] = i }
            print "| N | runs | lambda_max/lambda_1 | bands | B4 | B5 | B6 | B4+B5+B6 | B6 err | fold err | sum_c2/int_h2 | wall s | cpu s | factorisation s | Lanczos s |"
            print "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"; next }
  $1 == mesh {
    printf "| %d | %d | %.0f | %d | %s | %s | %s | %s | %s | %s | %.4f | %.3g | %.3g | %.3g | %.3g |\n",
      $c["N"], $c["runs"], $c["ratio"], $c["bands"], v($c["B4"]), v($c["B5"]),
      v($c["B6"]),
      ($c["bands"] >= 7 ? sprintf("%.4g", $c["folding_power"]) : "null"),
      ($c["err_B6"] == "" ? "-" : sprintf("%.1f %%", 100 * $c["err_B6"])),
      ($c["err_folding"] == "" ? "-" : sprintf("%.1f %%", 100 * $c["err_folding"])),
      $c["sum_c2_over_int_h2"], $c["wall_s"], $c["cpu_s"], $c["factorisation_s"], $c["lanczos_s"] }' "$1"
