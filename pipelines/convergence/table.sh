#!/usr/bin/env bash
# Markdown tables of runs.csv (collect.sh): one table per thickness, then
# the cheapest run within 5% of the reference on each measure, and the time
# step and mass scaling variations against their own mesh. VARY: their spacing.
# Usage: table.sh runs.csv
set -euo pipefail
awk -F, -v vary="${VARY:-0.05}" '
function pct(x) { return x == "" ? "-" : sprintf("%.1f", 100 * x) }
# signed % difference of column k of row r from the base row
function d(r, k) { return sprintf("%+.2f%%", 100 * (v[r, c[k]] - v[base, c[k]]) / v[base, c[k]]) }
NR == 1 { for (i = 1; i <= NF; i++) { gsub(/"/, "", $i); c[$i] = i }; next }
{ gsub(/"/, ""); n++; for (i = 1; i <= NF; i++) v[n, i] = $i
  h = $c["hi_mm"]; if (!(h in seen)) { seen[h] = 1; his[++nh] = h } }
END {
  print "Errors in % against the reference run of the same Hi (finest spacing, density 0.01,"
  print "dt-scale 1, or below where the finest mesh needed it). CPU s: mesh-prep + grow"
  print "22 -> 34 GW, one thread. H/a: initial cortical thickness over the mesh spacing a."
  print "gix: GI - 1. -: not computable (B6 is 0 in the reference: N = 1500 eigenpairs do not"
  print "reach band 6 on its surface)."
  for (k = 1; k <= nh; k++) {
    h = his[k]
    printf "\n### Hi = %s mm\n\n", h
    print "| run | varied | tets | H/a | steps to 34 | CPU s | volume 29 | GI 29 | gix 29 | fold 29 | B6 29 | volume 34 | GI 34 | gix 34 | fold 34 | B6 34 | fold 34 value |"
    print "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for (r = 1; r <= n; r++) if (v[r, c["hi_mm"]] == h)
      printf "| %s | %s | %d | %.2f | %d | %.1f | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %.2f |\n",
        v[r, c["case"]], v[r, c["family"]], v[r, c["tets"]], v[r, c["h_over_a"]], v[r, c["steps34"]],
        v[r, c["cpu34_s"]], pct(v[r, c["e_volume29"]]), pct(v[r, c["e_gi29"]]), pct(v[r, c["e_gix29"]]),
        pct(v[r, c["e_fold29"]]), pct(v[r, c["e_b6_29"]]), pct(v[r, c["e_volume34"]]), pct(v[r, c["e_gi34"]]),
        pct(v[r, c["e_gix34"]]), pct(v[r, c["e_fold34"]]), pct(v[r, c["e_b6_34"]]), v[r, c["fold34"]]
  }
  print "\n### Cheapest run within 5% of the reference (both 29 and 34 GW)\n"
  print "A run qualifies when it and every finer spacing of its thickness are within 5% of"
  print "the reference on the measure (a run within 5% by chance, between worse runs, does not).\n"
  print "| Hi (mm) | measure | cheapest run | H/a | CPU s | reference | reference CPU s |"
  print "|---:|---|---|---:|---:|---|---:|"
  split("volume gi gix fold b6", ms, " ")
  for (k = 1; k <= nh; k++) for (m = 1; m <= 5; m++) {
    h = his[k]; best = 0; ref = 0
    e29 = c["e_" ms[m] (ms[m] == "b6" ? "_29" : "29")]; e34 = c["e_" ms[m] (ms[m] == "b6" ? "_34" : "34")]
    for (r = 1; r <= n; r++) if (v[r, c["hi_mm"]] == h && v[r, c["case"]] == v[r, c["ref"]]) ref = r
    for (r = 1; r <= n; r++) {
      if (v[r, c["hi_mm"]] != h || v[r, c["family"]] != "spacing" || r == ref) continue
      ok = 1
      for (q = 1; q <= n; q++)
        if (v[q, c["hi_mm"]] == h && v[q, c["family"]] == "spacing" && q != ref &&
            v[q, c["spacing"]] <= v[r, c["spacing"]] &&
            !(v[q, e29] != "" && v[q, e29] <= 0.05 && v[q, e34] != "" && v[q, e34] <= 0.05)) ok = 0
      if (ok && (best == 0 || v[r, c["cpu34_s"]] < v[best, c["cpu34_s"]])) best = r
    }
    printf "| %s | %s | %s | %s | %s | %s | %.1f |\n", h, ms[m], best ? v[best, c["case"]] : "none (only the reference)",
      best ? sprintf("%.2f", v[best, c["h_over_a"]]) : "-", best ? sprintf("%.1f", v[best, c["cpu34_s"]]) : "-",
      v[ref, c["case"]], v[ref, c["cpu34_s"]]
  }
  # Time step and mass scaling on one mesh: against that mesh at the defaults.
  base = 0
  for (r = 1; r <= n; r++) if (v[r, c["family"]] == "spacing" && v[r, c["spacing"]] == vary && v[r, c["hi_mm"]] == 2.48) base = r
  if (base) {
    printf "\n### Time step and mass scaling on the %s mesh (Hi 2.48 mm): difference from dt-scale 1, density 0.01\n\n", vary
    print "| run | dt-scale | density | steps to 34 | CPU s | volume 34 | GI 34 | fold 29 | fold 34 | B6 34 |"
    print "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    for (r = 1; r <= n; r++) if (r == base || v[r, c["family"]] == "dt-scale" || v[r, c["family"]] == "density")
      printf "| %s | %s | %s | %d | %.1f | %s | %s | %s | %s | %s |\n", v[r, c["case"]], v[r, c["dt_scale"]], v[r, c["density"]],
        v[r, c["steps34"]], v[r, c["cpu34_s"]], d(r, "volume34"), d(r, "gi34"), d(r, "fold29"), d(r, "fold34"), d(r, "b6_34")
  }
}' "$1"
