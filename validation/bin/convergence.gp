# Convergence of a channel validation: time-mean RMS error and steady max error of SPH and
# OpenFOAM against particles (cells) across the channel, log-log, with a slope-2 guide.
# Call: gnuplot -e "summary='results/summary.csv'; out='results/convergence.png'" convergence.gp
set terminal pngcairo size 800,600 font ",11"
set output out
set datafile separator ","
set logscale xy
set xlabel "particles (cells) across the channel"
set ylabel "error / reference speed"
set key top right
set title name
set grid
set xrange [15:100]
plot summary using 1:8 every ::1 with linespoints pt 7 title "SPH, time-mean RMS", \
     summary using 1:6 every ::1 with linespoints pt 5 title "SPH, steady max", \
     summary using 1:12 every ::1 with linespoints pt 6 title "OpenFOAM, time-mean RMS", \
     summary using 1:10 every ::1 with linespoints pt 4 title "OpenFOAM, steady max", \
     0.5/x**2 with lines dt 2 lc rgb "gray" title "slope -2"
