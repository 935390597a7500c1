#!/usr/bin/env bash
# results/validation/table.md from the per-case CSVs of run_case.sh.
# Predictions (plane strain, thin film on a deep substrate):
#   lambda = 2 pi h (Ef / (3 Es))^(1/3), eps_c = (1/4) (3 Es / Ef)^(2/3)
# with Ef/Es = mu_f/mu_s (incompressible) and with the plane-strain moduli
# Ebar = E / (1 - nu^2) = 2 mu / (1 - nu), nu = (3K - 2 mu) / (2 (3K + mu)).
# Measured: onset = strain at which the RMS top displacement (about its mean)
# first reaches the imperfection amplitude A = 1e-4 (log-linear interpolation
# between states); wavelength = dominant cosine mode at the first state whose
# RMS exceeds 0.05 h; crease = strain at which the sharpest bend of the top
# profile first exceeds 45 degrees.
set -euo pipefail
R=$1
K=5 MUF=1 H=0.04 HC=0.06 A=1e-4
row() { # case ratio [K]
  awk -F, -v r="$2" -v K="${3:-$K}" -v muf=$MUF -v h=$H -v A=$A -v name="$1" '
    function nu(m) { return (3*K - 2*m) / (2*(3*K + m)) }
    function eb(m) { return 2*m / (1 - nu(m)) }
    NR == 1 { next }
    { gsub(/"/, ""); e = $5; a = $6 }
    !on && a >= A { on = (NR == 2 || pa <= 0) ? e : pe + (e - pe) * (log(A) - log(pa)) / (log(a) - log(pa)) }
    !wl && a >= 0.05*h { wl = $9; wli = $10; we = e; n = $8 }
    { pe = e; pa = a; last = e }
    END {
      pi = atan2(0, -1); mus = muf / r
      li = 2*pi*h*(r/3)^(1/3); lp = 2*pi*h*(eb(muf)/(3*eb(mus)))^(1/3)
      ei = 0.25*(3/r)^(2/3); ep = 0.25*(3*eb(mus)/eb(muf))^(2/3)
      if (!on) on_s = "> " sprintf("%.3f", last) " (none)"; else on_s = sprintf("%.3f", on)
      if (!wl) { wl_s = "no wrinkles by strain " sprintf("%.3f", last); e1 = e2 = "-" }
      else { wl_s = sprintf("%.3f (n = %d, interpolated %.3f, at strain %.3f)", wl, n, wli, we)
             e1 = sprintf("%+.0f%%", 100*(wli/li - 1)); e2 = sprintf("%+.0f%%", 100*(wli/lp - 1)) }
      kk = (K == 5) ? "" : sprintf(", K = %g", K)
      printf "| %s, mu_f/mu_s = %g%s | wavelength | %.3f | %.3f | %s | %s | %s |\n", name, r, kk, li, lp, wl_s, e1, e2
      if (on) { o1 = sprintf("%+.0f%%", 100*(on/ei - 1)); o2 = sprintf("%+.0f%%", 100*(on/ep - 1)) } else o1 = o2 = "-"
      printf "| %s, mu_f/mu_s = %g%s | onset strain | %.4f | %.4f | %s | %s | %s |\n", name, r, kk, ei, ep, on_s, o1, o2
    }' "$R/$1.csv"
}
crease() { # case
  awk -F, -v name="$1" -v hc=$HC '
    NR == 1 { next }
    { gsub(/"/, ""); e = $5; d = $11 }
    !cr && d >= 45 { cr = (NR == 2) ? e : pe + (e - pe) * (45 - pd) / (d - pd) }
    !c2 && $6 >= 0.01*hc { c2 = e }
    { pe = e; pd = d; last = e }
    END {
      s = cr ? sprintf("%.3f", cr) : "> " sprintf("%.3f", last) " (none)"
      s2 = c2 ? sprintf("; RMS > 0.01 h from %.3f", c2) : ""
      err = cr ? sprintf("%+.0f%%", 100*(cr/0.35 - 1)) : "-"
      printf "| %s, mu_f = mu_s | creasing strain | 0.35 | - | %s%s | %s | - |\n", name, s, s2, err
    }' "$R/$1.csv"
}
echo "| case | quantity | predicted (incompressible) | predicted (plane-strain moduli, K = 5 unless stated) | measured | error vs incompressible | error vs plane-strain moduli |"
echo "|---|---|---|---|---|---|---|"
[ -f "$R/r10.csv" ] && row r10 10
[ -f "$R/r30.csv" ] && row r30 30
[ -f "$R/r30slow.csv" ] && row r30slow 30
[ -f "$R/r30k2.csv" ] && row r30k2 30 2
[ -f "$R/r30s2.csv" ] && row r30s2 30
[ -f "$R/r1.csv" ] && crease r1
exit 0
