# Poiseuille profiles (as the seed paper's Fig. 2): left, the start-up at Re = 5 (SPH points,
# analytic lines); right, u / u_max at steady state (t = 16 s) for Re = 0.5, 5, 50 with
# OpenFOAM at the same resolution. Call: gnuplot -e "N=40; R='results'; out='results/profiles_N40.png'" createGraphs.gp
set terminal pngcairo size 1300,600 font ",11"
set output out
set datafile separator ","
set multiplot layout 1,2
L = 4e-3
set grid
set ylabel "y / width"
set xlabel "u / u_{max}"
set key bottom right
set title sprintf("Start-up, Re = 5, %d particles across: SPH (points), analytic (lines)", N)
f5 = sprintf("%s/Re5profiles_N%d.csv", R, N)
umax5 = 1.25e-3
times = "1 2 4 8 16"
plot for [t in times] f5 using ($1 == t+0 ? $3/umax5 : 1/0):($2/L) with points pt 7 ps 0.6 title sprintf("t = %s s", t), \
     for [t in times] f5 using ($1 == t+0 ? $4/umax5 : 1/0):($2/L) with lines lc rgb "black" notitle
set title sprintf("Steady state, t = 16 s, %d particles across", N)
set key bottom center
plot for [re in "0.5 5 50"] sprintf("%s/Re%sprofiles_N%d.csv", R, re, N) using ($1 == 16 ? $3/(re*1e-6/L) : 1/0):($2/L) with points pt 7 ps 0.7 title sprintf("SPH Re = %s", re), \
     for [re in "0.5 5 50"] sprintf("reference/openfoam/results/profile_Re%s_N%d.csv", re, N) using ($1 == 16 ? $3/(re*1e-6/L) : 1/0):($2/L) every 2 with points pt 2 ps 0.9 lc rgb "gray40" title sprintf("OpenFOAM Re = %s", re), \
     sprintf("%s/Re5profiles_N%d.csv", R, N) using ($1 == 16 ? $4/umax5 : 1/0):($2/L) with lines lc rgb "black" title "analytic"
unset multiplot
