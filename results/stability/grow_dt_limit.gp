set terminal pngcairo size 900,620 font ",11"
set output "grow_dt_limit.png"
set logscale xy
set xlabel "measured largest stable --dt-scale (22 -> 26 GW; cube grid 22 -> 30 GW)"
set ylabel "grow's dt-scale estimate and refusal bound"
set key left top
set grid
set xrange [0.5:20]
set yrange [1e-5:60]
set format y "%g"
set format x "%g"
plot x w l lc rgb "black" t "y = measured limit", \
  "grow_dt_limit.dat" u 4:8 w p pt 9 ps 1.6 lc rgb "#d62728" t "refusal bound (grow exits 1 above it)", \
  "" u 4:7 w p pt 7 ps 1.4 lc rgb "#1f77b4" t "estimate (grow warns above it)", \
  "" u 4:9 w p pt 6 ps 1.2 lc rgb "#7f7f7f" t "nodal CFL dt-scale h_{node}/(0.05 a sqrt((K+4{/Symbol m}/3)/K))", \
  "" u 4:(17.46*$2) w p pt 1 ps 1.2 lc rgb "#2ca02c" t "element CFL dt-scale 17.5 h_{min}/a"
