# gnuplot -e "grid='runs.csv'; fine='fine/runs.csv'; out='fine/ladder_values.png'" ladder_values.gp
# The measures themselves (not errors against a finest run) against the
# CPU seconds of each run, so that ladders of different settings and
# binaries can share one chart: the issue-7 grid (dt-scale 1) and the
# issue-13 ladders (dt-scale 3 with adaptive sub-steps, and the dt-scale 1
# checks), one curve per thickness and ladder. A converging ladder flattens
# to the right. Columns as written by collect.sh.
set terminal pngcairo size 1400,560 font "sans,11"
set output out
set datafile separator ","
set logscale x
set grid xtics ytics mxtics lc rgb "#dddddd"
set xlabel "CPU seconds, mesh-prep + grow 22 -> 34 GW (1 thread)"
set pointsize 1.3
set key top left box opaque samplen 2 font "sans,10"
# rows of thickness h and a family matching the regular expression f, by cost
sel(file, h, f) = sprintf("< awk -F, 'NR > 1 { gsub(/\"/, \"\"); if ($3 == %s && $2 ~ /%s/) print }' %s | sort -t, -k13,13g", h, f, file)
his = "1.48 2.48 2.98 5.96"
colours = "#9467bd #2ca02c #ff7f0e #1f77b4"
set multiplot layout 1,2 title "Default brain at 34 GW: measure against cost, spacing ladders" font "sans,14"
do for [k=1:2] {
  set title (k == 1 ? "GI - 1 (excess area)" : "folding power B4+B5+B6 (N = 1500)")
  set ylabel (k == 1 ? "GI - 1" : "B4+B5+B6")
  plot for [i=1:4] sel(grid, word(his, i), "^spacing$") using 13:(k == 1 ? $21 - 1 : $22) \
         with linespoints lw 1.5 dt 2 pt 6 lc rgb word(colours, i) title sprintf("Hi %s, dt-scale 1 (issue 7 grid)", word(his, i)), \
       for [i=1:4] sel(fine, word(his, i), "^spacing dt-scale") using 13:(k == 1 ? $21 - 1 : $22) \
         with linespoints lw 2.5 pt 7 lc rgb word(colours, i) title sprintf("Hi %s, dt-scale 3 ladder", word(his, i)), \
       sel(fine, "2.48", "^spacing$") using 13:(k == 1 ? $21 - 1 : $22) \
         with points pt 5 ps 1.8 lc rgb "black" title "Hi 2.48, dt-scale 1 checks"
}
unset multiplot
