# Convergence of a channel validation study, log-log: SPH and OpenFOAM errors against particles
# (cells) across the channel: time-mean RMS over all written times, max at steady state, and max
# while the near-wall lattice is sheared by at most 1/8 (the smoothing-error regime).
# Call: gnuplot -e "summary='results/summary.csv'; out='results/convergence.png'; name='...'" convergence.gp
set terminal pngcairo size 850,600 font ",11"
set output out
set datafile separator ","
set logscale xy
set xtics (20, 40, 80)
set format y "%.0e"
set xlabel "particles (cells) across the channel"
set ylabel "error / reference speed"
set key outside right top
set title name
set grid
set xrange [16:100]
plot summary using 1:8 every ::1 with linespoints pt 7 lc 1 title "SPH, time-mean RMS", \
     summary using 1:6 every ::1 with linespoints pt 5 lc 2 title "SPH, steady max", \
     summary using 1:($14 > 0 ? $14 : 1/0) every ::1 with linespoints pt 9 lc 3 title "SPH, max, strain <= 1/8", \
     summary using 1:12 every ::1 with linespoints pt 6 lc 1 dt 2 title "OpenFOAM, time-mean RMS", \
     summary using 1:10 every ::1 with linespoints pt 4 lc 2 dt 2 title "OpenFOAM, steady max", \
     0.5/x**2 with lines dt 3 lc rgb "gray" title "slope -2"
