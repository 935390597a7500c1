# gnuplot results/bench/spangy_lanczos.gp (from the repository root)
set terminal pngcairo size 1100,560 font ",10"
set output "results/bench/spangy_lanczos.png"
set title "spangy on lh.gii (40,962 vertices), N = 1500, --threads 2: wall seconds by phase\n2-vCPU AMD EPYC VM (avx2, avx512f), 2026-12-24, means of two alternating rounds"
set style data histograms
set style histogram rowstacked
set style fill solid 0.8 border -1
set boxwidth 0.6
set ylabel "wall s"
set yrange [0:45]
set key top right
set xtics font ",9"
set bmargin 6
set xrange [-0.6:4.6]
plot "results/bench/spangy_lanczos.dat" using 2:xtic(1) title "factorisations (all shifts)", \
     "" using 3 title "eigen-solve (Lanczos runs, two workers)", \
     "" using 4 title "curvature, assembly, pinch check, spectrum", \
     "" using 0:($5 + 1.2):(sprintf("%.1f s", $5)) with labels notitle
