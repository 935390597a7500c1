# Element technology on the slab: error against cost (results/validation/ELEMENTS.md).
# Run in results/validation after elements_table.sh wrote elements_table.tsv:
#   gnuplot ../../pipelines/validation/elements.gp
set terminal pngcairo size 1200,480 font ",10"
set termoption noenhanced
set output 'elements.png'
set multiplot layout 1,2 title "Slab onset (sharp film, mirror cell, K = 5): error against CPU seconds of a 3-wavelength scan; p1 = linear tets, p2 = 10-node, l = film layers, c = cells per half wave"
set datafile separator "\t"
set xlabel 'CPU seconds (3 wavelengths, all runs)'
set logscale x
set grid
set key top right
set object 1 rect from graph 0, first -5 to graph 1, first 5 fillcolor rgb "#e8f4e8" fillstyle solid noborder behind
r10 = "< awk -F'\t' '$2 == 10' elements_table.tsv"
r30 = "< awk -F'\t' '$2 == 30' elements_table.tsv"
set ylabel 'onset strain error vs plane-strain theory (%)'
plot r10 u 10:4 w p pt 7 ps 1.5 t 'ratio 10', r10 u 10:4:1 w labels offset 0,1 notitle, \
     r30 u 10:4 w p pt 5 ps 1.5 t 'ratio 30', r30 u 10:4:1 w labels offset 0,-1 notitle, 0 lc 0 notitle
set ylabel 'wavelength error vs theory with the grown film h/(1-eps) (%)'
plot r10 u 10:7 w p pt 7 ps 1.5 t 'ratio 10', r10 u 10:7:1 w labels offset 0,1 notitle, \
     r30 u 10:7 w p pt 5 ps 1.5 t 'ratio 30', r30 u 10:7:1 w labels offset 0,-1 notitle, 0 lc 0 notitle
unset multiplot
