# gnuplot -e "runs='runs.csv'; out='speed_accuracy.png'" speed_accuracy.gp
# Relative error at 34 GW against the CPU seconds of the run (mesh-prep and
# grow 22 -> 34 GW, one thread), log axes, one panel per measure. Curves: the
# spacing ladder of each thickness, and --dt-scale and --density (mass
# scaling) on the 0.05 mesh of Hi 2.48 mm (joined to their default point).
# Black line: Pareto front of the Hi 2.48 mm runs (no other run of that
# thickness is both cheaper and more accurate). The reference run of each
# thickness (error 0) is not drawn; dashed line: 5%.
set terminal pngcairo size 1400,1000 font "sans,11"
set output out
set datafile separator ","
set logscale xy
set format y "10^{%L}"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xlabel "CPU seconds, mesh-prep + grow 22 -> 34 GW (1 thread)"
set ylabel "relative error against the finest run"
set pointsize 1.3
set key bottom left box opaque samplen 2 font "sans,10"
set yrange [1e-4:3]
# rows of one family (awk strips the CSV quotes); $0 = family selector
sel(f, h) = sprintf("< awk -F, 'NR > 1 { gsub(/\"/, \"\"); if ($3 == %s && ($2 == \"%s\" || (\"%s\" != \"spacing\" && $4 == 0.05 && $2 == \"spacing\"))) print }' %s | sort -t, -k13,13g", h, f, f, runs)
# Pareto front of Hi 2.48 mm on error column c: sort by cost, keep falling errors
front(c) = sprintf("< awk -F, 'NR > 1 { gsub(/\"/, \"\"); if ($3 == 2.48 && $%d > 0) print $13 \",\" $%d }' %s | sort -t, -g | awk -F, 'NR == 1 || $2 < m { m = $2; print }'", c, c, runs)
set arrow 1 from graph 0, first 0.05 to graph 1, first 0.05 nohead dt 2 lw 2 lc rgb "#d62728"
set label 1 "5%" at graph 0.01, first 0.06 tc rgb "#d62728"
set multiplot layout 2,2 title "Default brain grown to 34 GW: error against cost" font "sans,14"
do for [k=1:4] {
  if (k == 4) {
    set label 2 "Hi 1.48 and 2.48 mm: their reference surfaces (GI 1.65-1.72)\nhold no band 6 with N = 1500 eigenpairs (B6 = 0), so no error" at graph 0.04, graph 0.5 front font "sans,10"
  }
  c = word("29 30 32 33", k) + 0
  set title sprintf("%s at 34 GW", k == 1 ? "brain volume" : k == 2 ? "GI" : k == 3 ? "folding power B4+B5+B6" : "B6 power")
  plot sel("spacing", "2.48") using 13:(column(c) > 0 ? column(c) : NaN) with linespoints lw 2 pt 7 lc rgb "#1f77b4" title "spacing, Hi 2.48", \
       sel("dt-scale", "2.48") using 13:(column(c) > 0 ? column(c) : NaN) with linespoints lw 2 pt 5 lc rgb "#ff7f0e" title "dt-scale (0.05 mesh)", \
       sel("density", "2.48") using 13:(column(c) > 0 ? column(c) : NaN) with linespoints lw 2 pt 9 lc rgb "#2ca02c" title "density (0.05 mesh)", \
       sel("spacing", "1.48") using 13:(column(c) > 0 ? column(c) : NaN) with linespoints lw 2 pt 11 lc rgb "#9467bd" title "spacing, Hi 1.48", \
       sel("spacing", "5.96") using 13:(column(c) > 0 ? column(c) : NaN) with linespoints lw 2 pt 13 lc rgb "#8c564b" title "spacing, Hi 5.96", \
       front(c) using 1:2 with steps lw 3 lc rgb "black" title "Pareto front (Hi 2.48)"
}
unset multiplot
