set terminal pngcairo size 1100,450 font ",10"
set termoption noenhanced
set output 'elements.png'
set multiplot layout 1,2
set datafile separator "\t"
set xlabel 'CPU seconds (3 wavelengths, all runs)'
set logscale x
set grid
set key top right
set ylabel 'onset strain error vs plane-strain theory (%)'
plot '< grep ^r10 elements_table_r.tsv' u 8:3 w p pt 7 ps 1.5 t 'ratio 10', '' u 8:3:(substr(stringcolumn(1),5,20)) w labels offset 0,1 notitle, \
     '< grep ^r30 elements_table_r.tsv' u 8:3 w p pt 5 ps 1.5 t 'ratio 30', '' u 8:3:(substr(stringcolumn(1),5,20)) w labels offset 0,-1 notitle, 0 lc 0 notitle, 5 dt 2 lc 0 notitle, -5 dt 2 lc 0 notitle
set ylabel 'wavelength error (%) (scan 0.85-1.2 x theory; 19.9 = scan edge)'
plot '< grep ^r10 elements_table_r.tsv' u 8:5 w p pt 7 ps 1.5 t 'ratio 10', '' u 8:5:(substr(stringcolumn(1),5,20)) w labels offset 0,1 notitle, \
     '< grep ^r30 elements_table_r.tsv' u 8:5 w p pt 5 ps 1.5 t 'ratio 30', '' u 8:5:(substr(stringcolumn(1),5,20)) w labels offset 0,-1 notitle, 5 dt 2 lc 0 notitle, -5 dt 2 lc 0 notitle
