# Couette start-up profiles (as the seed paper's Fig. 1): SPH layer means as points, the
# analytic series as lines, OpenFOAM at the same resolution as crosses.
# Call: gnuplot -e "datafile='...'; reffile='...'; N=40; out='...png'" createGraphs.gp
set terminal pngcairo size 900,650 font ",11"
set output out
set datafile separator ","
set key outside right top
set xlabel "u / U_0"
set ylabel "y / width"
set title sprintf("Couette start-up, Re = 0.5, %d particles across: SPH (points), analytic (lines), OpenFOAM (x)", N)
set grid
U0 = 1.25e-4; L = 4e-3
times = "1 2 4 8 16"
plot for [t in times] datafile using ($1 == t+0 ? $3/U0 : 1/0):($2/L) with points pt 7 ps 0.6 title sprintf("t = %s s", t), \
     for [t in times] datafile using ($1 == t+0 ? $4/U0 : 1/0):($2/L) with lines lc rgb "black" notitle, \
     for [t in times] reffile using ($1 == t+0 ? $3/U0 : 1/0):($2/L) every 2 with points pt 2 ps 0.8 lc rgb "gray40" notitle
