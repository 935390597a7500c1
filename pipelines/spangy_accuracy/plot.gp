# gnuplot -e "csv='spangy_accuracy.csv'; out='spangy_accuracy.png'" plot.gp
# Error against wall seconds on log axes; one curve per mesh, points labelled
# by N (the bump panel: by vertex count).
set terminal pngcairo size 1500,560 font "sans,11"
set output out
set datafile separator ","
set datafile columnheaders
set datafile missing ""
set logscale xy
set format y "10^{%L}"
set grid xtics ytics mxtics mytics lc rgb "#dddddd"
set xlabel "wall time of one spangy run (s, 2 threads)"
set key top right box opaque samplen 2
set pointsize 1.2
pick(name, c) = (strcol("mesh") eq name && column(c) > 0) ? column(c) : NaN
lbl(name, c) = (strcol("mesh") eq name && column(c) > 0) ? sprintf("%d", column("N")) : ""

set multiplot layout 1,3 margins 0.05,0.99,0.12,0.90 spacing 0.06,0

set title "unit icospheres: eigenvalue error\n|{/Symbol l}_{N-1} - l(l+1)| / l(l+1),  l = floor(sqrt(N-1))"
set ylabel "relative error"
set xrange [0.003:200]
set yrange [1e-4:1]
set key bottom right
plot for [s=2:6] csv using (pick(sprintf("ico-s%d", s), "err_lambda_top") == pick(sprintf("ico-s%d", s), "err_lambda_top") ? column("wall_s") : NaN):(pick(sprintf("ico-s%d", s), "err_lambda_top")) \
       with linespoints lw 2 pt 7 title sprintf("s=%d (%d vertices)", s, 10 * 4**s + 2), \
     for [s=2:6] csv using (column("wall_s")):(pick(sprintf("ico-s%d", s), "err_lambda_top")):(lbl(sprintf("ico-s%d", s), "err_lambda_top")) \
       with labels offset 0.6,0.6 font "sans,9" notitle

set key bottom left
set title "cortical surfaces: folding power B4+B5+B6 and B6\nrelative to the largest N that ran (lh: N=2500, slam: N=2000)"
set xrange [0.1:2000]
set yrange [1e-4:3]
plot csv using (pick("lh", "err_folding") == pick("lh", "err_folding") ? column("wall_s") : NaN):(pick("lh", "err_folding")) \
       with linespoints lw 2 pt 7 lc 1 title "lh.gii, 40962 v: B4+B5+B6", \
     csv using (pick("lh", "err_B6") == pick("lh", "err_B6") ? column("wall_s") : NaN):(pick("lh", "err_B6")) \
       with linespoints lw 2 dt 2 pt 6 lc 1 title "lh.gii: B6", \
     csv using (pick("slam_example_mesh", "err_folding") == pick("slam_example_mesh", "err_folding") ? column("wall_s") : NaN):(pick("slam_example_mesh", "err_folding")) \
       with linespoints lw 2 pt 5 lc 2 title "slam example, 2328 v: B4+B5+B6", \
     csv using (pick("slam_example_mesh", "err_B6") == pick("slam_example_mesh", "err_B6") ? column("wall_s") : NaN):(pick("slam_example_mesh", "err_B6")) \
       with linespoints lw 2 dt 2 pt 4 lc 2 title "slam example: B6", \
     csv using (column("wall_s")):(pick("lh", "err_folding")):(lbl("lh", "err_folding")) with labels offset 0.8,0.8 font "sans,9" notitle, \
     csv using (column("wall_s")):(pick("slam_example_mesh", "err_folding")):(lbl("slam_example_mesh", "err_folding")) with labels offset 0.8,0.8 font "sans,9" notitle

set title "icosphere r = 1 + 0.0005 Y_{16,0}, N=600, no clip: power of B4\nagainst first order theory and the finest mesh (s=6)"
set xrange [0.1:1000]
set yrange [1e-3:3]
set key bottom left
bump(c) = (strstrt(strcol("mesh"), "bump-") == 1 && column(c) > 0) ? column(c) : NaN
vl(c) = (strstrt(strcol("mesh"), "bump-") == 1 && column(c) > 0) ? sprintf("%d v", column("vertices")) : ""
plot csv using (column("wall_s")):(bump("err_bump_analytic")) with linespoints lw 2 pt 7 lc 3 title "vs E^2 (L(L+1)-2)^2/4", \
     csv using (column("wall_s")):(bump("err_bump_finest")) with linespoints lw 2 pt 5 lc 4 title "vs s=6", \
     csv using (column("wall_s")):(bump("err_bump_analytic")):(vl("err_bump_analytic")) with labels offset 0,-1.2 font "sans,9" notitle
unset multiplot
