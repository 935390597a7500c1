# results/validation/wrinkles.png: RMS top displacement against film strain
# per case (predicted onsets marked), and the top profiles of the last states.
# gnuplot -e "R='results/validation'" pipelines/validation/wrinkles.gp
set terminal pngcairo size 1400,1000 font "DejaVu Sans,13"
set output R.'/wrinkles.png'
set datafile separator ','
set multiplot layout 2,1
h = 0.04
nu(m) = (15 - 2*m) / (2*(15 + m))
eb(m) = 2*m / (1 - nu(m))
ep(r) = 0.25*(3*eb(1.0/r)/eb(1.0))**(2.0/3)
set title 'Top-surface displacement RMS against film compressive strain 1 - 1/g (A = imperfection amplitude)'
set xlabel 'film compressive strain 1 - 1/g'
set ylabel 'RMS of w / h  (h = 0.04)'
set logscale y
set format y '10^{%L}'
set key bottom right
set grid
set xrange [0:0.5]
set arrow 1 from 0.112,graph 0 to 0.112,graph 1 nohead dt 2 lc rgb '#1f77b4'
set arrow 2 from ep(10),graph 0 to ep(10),graph 1 nohead dt 3 lc rgb '#1f77b4'
set arrow 3 from 0.0538,graph 0 to 0.0538,graph 1 nohead dt 2 lc rgb '#d62728'
set arrow 4 from ep(30),graph 0 to ep(30),graph 1 nohead dt 3 lc rgb '#d62728'
set arrow 5 from 0.35,graph 0 to 0.35,graph 1 nohead dt 2 lc rgb '#2ca02c'
set label 1 'dashed: incompressible prediction; dotted: plane-strain moduli with K = 5' at graph 0.02, graph 0.95
plot R.'/r10.csv' every ::1 using 5:($6/h) with linespoints pt 7 ps 0.8 lc rgb '#1f77b4' title 'mu_f/mu_s = 10', \
     R.'/r30.csv' every ::1 using 5:($6/h) with linespoints pt 5 ps 0.8 lc rgb '#d62728' title 'mu_f/mu_s = 30', \
     R.'/r30slow.csv' every ::1 using 5:($6/h) with linespoints pt 4 ps 0.8 lc rgb '#ff7f0e' title 'mu_f/mu_s = 30, half loading rate', \
     R.'/r30k2.csv' every ::1 using 5:($6/h) with linespoints pt 6 ps 0.8 lc rgb '#9467bd' title 'mu_f/mu_s = 30, K = 2', \
     R.'/r30s2.csv' every ::1 using 5:($6/h) with linespoints pt 8 ps 0.8 lc rgb '#8c564b' title 'mu_f/mu_s = 30, seed 2', \
     R.'/r1.csv'  every ::1 using 5:($6/0.06) with linespoints pt 9 ps 0.8 lc rgb '#2ca02c' title 'mu_f = mu_s (RMS / 0.06)', \
     1e-4/h with lines dt 4 lc rgb 'black' title 'A / h'
unset arrow; unset label; unset logscale y; set format y '%g'
set title 'Top profile of the last state: vertical displacement w about its mean, against reference x'
set xlabel 'reference x / Lx'
set ylabel '(w - mean w) / h'
set xrange [0:1]
set key top left
set autoscale y
stats R.'/r10_profile.csv' every ::1 using 4 name 'A10' nooutput
stats R.'/r30_profile.csv' every ::1 using 4 name 'A30' nooutput
stats R.'/r1_profile.csv' every ::1 using 4 name 'A1' nooutput
plot R.'/r10_profile.csv' every ::1 using ($1/2.40):(($4-A10_mean)/h) with lines lw 2 lc rgb '#1f77b4' title 'mu_f/mu_s = 10', \
     R.'/r30_profile.csv' every ::1 using ($1/2.16):(($4-A30_mean)/h) with lines lw 2 lc rgb '#d62728' title 'mu_f/mu_s = 30', \
     R.'/r1_profile.csv'  every ::1 using ($1/1.20):(($4-A1_mean)/0.06) with lines lw 2 lc rgb '#2ca02c' title 'mu_f = mu_s (/ 0.06)'
unset multiplot
