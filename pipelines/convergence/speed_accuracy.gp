# Called by speed_accuracy.sh (which states the panels and the references):
#   gnuplot -e "grid='..'; fine='..'; slab='..'; out='..'; ref_vol=..; ref_gix=..;
#               ref_fold=..; how_vol='..'; how_gix='..'; how_fold='..'" speed_accuracy.gp
# Columns of the run tables as written by collect.sh: 2 family, 3 hi_mm,
# 4 spacing, 13 cpu34_s, 20 volume34, 21 gi34, 22 fold34.
set terminal pngcairo size 1400,1000 font "sans,11"
set output out
set datafile separator ","
set logscale xy
set format y "10^{%L}"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set pointsize 1.3
set yrange [1e-3:3]
# Hi 2.48 mm rows of `file` whose family matches the regular expression f
# (the dt-scale and density variations also take the 0.05 mesh they vary
# from), by cost.
sel(file, f) = sprintf("< awk -F, 'NR > 1 { gsub(/\"/, \"\"); if ($3 == 2.48 && ($2 ~ /%s/ || (\"%s\" ~ /^(dt-scale|density)/ && $2 == \"spacing\" && $4 == 0.05))) print }' %s | sort -t, -k13,13g", f, f, file)
# Relative error of measure k (1 volume, 2 GI - 1, 3 B4+B5+B6) of a row.
val(k) = k == 1 ? column(20) : k == 2 ? column(21) - 1 : column(22)
ref(k) = k == 1 ? ref_vol : k == 2 ? ref_gix : ref_fold
err(k) = (e = abs(val(k) - ref(k)) / abs(ref(k)), e > 0 ? e : NaN)
# Pareto front of all Hi 2.48 mm runs of both tables on measure k: sorted by
# cost, keep each run that is more accurate than every cheaper one.
front(k) = sprintf("< awk -F, -v k=%d -v r=%.10g 'FNR > 1 { gsub(/\"/, \"\"); if ($3 != 2.48) next; v = k == 1 ? $20 : k == 2 ? $21 - 1 : $22; e = (v - r) / r; if (e < 0) e = -e; if (e > 0) print $13 \",\" e }' %s %s | sort -t, -g | awk -F, 'NR == 1 || $2 < m { m = $2; print }'", k, ref(k), grid, fine)
set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 2 lw 2 lc rgb "#d62728"
set label 1 "5%" at graph 0.01, first 0.06 tc rgb "#d62728"
set multiplot layout 2,2 title "Error against cost: the default brain at 34 GW, Hi 2.48 mm (panels 1-3), the slab (panel 4)" font "sans,14"
set xlabel "CPU seconds, mesh-prep + grow 22 -> 34 GW (1 thread)"
set key bottom left box opaque samplen 2 font "sans,9"
do for [k=1:3] {
  how = k == 1 ? how_vol : k == 2 ? how_gix : how_fold
  set title sprintf("%s: error against the %s estimate %.4g", k == 1 ? "brain volume (ml)" : k == 2 ? "GI - 1" : "B4+B5+B6 (N = 1500)", how eq "Richardson" ? "Richardson" : "finest-mesh", ref(k))
  set ylabel "relative error"
  plot sel(grid, "^spacing$") using 13:(err(k)) with linespoints lw 1.5 dt 2 pt 6 lc rgb "#1f77b4" title "spacing ladder, dt-scale 1 (issue 7, Xeon)", \
       sel(grid, "^dt-scale") using 13:(err(k)) with linespoints lw 1.5 pt 5 lc rgb "#ff7f0e" title "dt-scale 0.5-3, 0.05 mesh (issue 7)", \
       sel(grid, "^density") using 13:(err(k)) with linespoints lw 1.5 pt 9 lc rgb "#8c564b" title "mass scaling, 0.05 mesh (issue 7)", \
       sel(fine, "^spacing dt-scale 3") using 13:(err(k)) with linespoints lw 2.5 pt 7 lc rgb "#2ca02c" title "spacing ladder, dt-scale 3 + sub-steps (issue 13)", \
       sel(fine, "^spacing$") using 13:(err(k)) with points pt 13 ps 1.8 lc rgb "black" title "dt-scale 1 checks (issue 13)", \
       front(k) using 1:2 with steps lw 3 lc rgb "#555555" title "Pareto front"
}
# Panel 4: the slab's element options. The largest |error| (%) of onset and
# wavelength (grown film) at ratios 10 and 30, against both scans' CPU s.
set datafile separator "\t"
set title "slab: worst of onset and wavelength errors at ratios 10 and 30"
set xlabel "CPU seconds, onset scans at ratios 10 and 30"
set ylabel "largest relative error"
set key top right box opaque samplen 2 font "sans,9"
worst(re) = sprintf("< awk -F'\\t' 'NR > 1 && $1 ~ /%s/ { a = $4 < 0 ? -$4 : $4; b = $7 < 0 ? -$7 : $7; w = a > b ? a : b; if (w > m[$1]) m[$1] = w; c[$1] += $10 } END { for (k in c) print k \"\\t\" c[k] \"\\t\" m[k] / 100 }' %s | sort -t'\t' -k2,2g", re, slab)
slabfront = sprintf("< awk -F'\\t' 'NR > 1 { a = $4 < 0 ? -$4 : $4; b = $7 < 0 ? -$7 : $7; w = a > b ? a : b; if (w > m[$1]) m[$1] = w; c[$1] += $10 } END { for (k in c) print c[k] \"\\t\" m[k] / 100 }' %s | sort -g | awk -F'\\t' 'NR == 1 || $2 < m { m = $2; print }'", slab)
plot worst("^p1_l[0-9]+_c8$") using 2:3 with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "linear, 8 cells per half wave: 1, 2, 4 film layers", \
     worst("^p1_l4_c") using 2:3 with linespoints lw 2 pt 5 lc rgb "#2ca02c" title "linear, 4 layers: 8, 16, 32 cells", \
     worst("^p1_l8_c16$") using 2:3 with points pt 9 ps 1.8 lc rgb "#9467bd" title "linear, 8 layers, 16 cells", \
     worst("^p2_l[0-9]+_c8$") using 2:3 with linespoints lw 2 pt 11 lc rgb "#d62728" title "10-node (P2/P0), 8 cells: 1, 2 layers", \
     worst("^p2_l2_c16$") using 2:3 with points pt 13 ps 1.8 lc rgb "#ff7f0e" title "10-node, 2 layers, 16 cells", \
     worst(".") using 2:3:1 with labels noenhanced offset 0,0.9 font "sans,8" notitle, \
     slabfront using 1:2 with steps lw 3 lc rgb "#555555" title "Pareto front"
unset multiplot
