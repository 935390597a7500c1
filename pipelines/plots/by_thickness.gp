# Plots one column of table.csv against GA, one curve per initial thickness.
# gnuplot -e "table='t.csv'; out='o.png'; col=6; ylab='GI'; his='0.74 1.48'; logy=0" by_thickness.gp
set terminal pngcairo size 900,600 font ",12"
set output out
set datafile separator ","
set key top left
set grid
set xlabel "gestational age (weeks)"
set ylabel ylab
if (logy) set logscale y
plot for [h in his] table using 2:(abs($1 - h) < 1e-6 ? column(col) : NaN) \
     with linespoints lw 2 pt 7 title sprintf("Hi = %s mm", h)
