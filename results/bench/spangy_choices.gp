set terminal pngcairo size 900,500 font ",10"
set output "results/bench/spangy_choices.png"
set title "spangy on lh.gii (40962 vertices), N = 400, one worker: CPU seconds by phase (loaded 2-core VM)"
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.6
set ylabel "CPU s (user + sys)"
set yrange [0:32]
set key top left
set xtics rotate by -20
plot "results/bench/spangy_choices.dat" using 2:xtic(1) title "shift-invert solves (CHOLMOD)", \
     "" using 3 title "ARPACK (re-orthogonalisation, restarts)", \
     "" using 4 title "factorisations, Ritz vectors, page faults, rest"
