# Periodic-hill figures. Call: gnuplot -e "R='results'; Re='100'; list='10 15 20'" createGraphs.gp
#   profiles_Re<Re>.png     the classic figure: x/h + u/U_b at the ten stations, OpenFOAM as black
#                           lines, SPH per resolution in colour, the hill outline
#   lowerWall_Re<Re>.png    lower-wall shear tau_w / (rho U_b^2): OpenFOAM against the SPH estimate
#   history_Re<Re>.png      bulk velocity at the crest and driving force against time (finest run)
#   convergence_Re<Re>.png  the three errors against resolution (log-log)
set terminal pngcairo size 1400,560 font ",11"
set datafile separator ","
set grid
last = word(list, words(list))
ref = "reference/openfoam/results/profiles_Re".Re."_200x100.csv"
# a blank line between stations, so that lines do not join them
split(f) = "< awk -F, 'NR > 1 && $1 != prev { print \"\" } NR > 1 { print; prev = $1 }' ".f
set output R."/profiles_Re".Re.".png"
set title "Periodic hill, Re_h = ".Re.": u/U_b profiles (x/h + u/U_b)"
set xlabel "x/h + u/U_b"
set ylabel "y/h"
set xrange [-0.2:9.6]
set yrange [0:3.1]
set key outside right
plot R."/lowerWall_Re".Re."_n".last.".csv" using 1:2 every ::1 with filledcurves y1=0 lc rgb "#cccccc" title "hill", \
     split(ref) using ($1 + $3):2 with lines lw 2.5 lc rgb "black" title "OpenFOAM simpleFoam 200x100", \
     for [n in list] split(R."/profiles_Re".Re."_n".n.".csv") using ($1 + $3):2 with lines lw 1.5 title "SPH, h/".n
set output R."/lowerWall_Re".Re.".png"
set title "Periodic hill, Re_h = ".Re.": lower-wall shear (positive = attached)"
set xlabel "x/h"
set ylabel "tau_w / (rho U_b^2)"
set xrange [0:9]
set autoscale y
plot "reference/openfoam/results/wall_Re".Re."_200x100.csv" using 1:2 every ::1 with lines lw 2.5 lc rgb "black" title "OpenFOAM 200x100", \
     for [n in list] R."/lowerWall_Re".Re."_n".n.".csv" using 1:4 every ::1 with lines lw 1.5 title "SPH, h/".n." (nu u_t / delta)", \
     0 with lines lc rgb "gray" notitle
set terminal pngcairo size 900,560 font ",11"
set output R."/history_Re".Re.".png"
set autoscale x   # the whole run (the plots above fix x to the channel)
set title "Periodic hill, Re_h = ".Re.", h/".last.": steady state"
set xlabel "t U_b / h"
set ylabel "crest bulk velocity / U_b"
set y2label "driving force h / U_b^2"
set y2tics
set ytics nomirror
set autoscale y
set autoscale y2
plot R."/bulkVelocity_Re".Re."_n".last.".csv" using 1:5 every ::1 with lines lw 2 title "crest bulk velocity (SPH interpolation)", \
     R."/bulkVelocity_Re".Re."_n".last.".csv" using 1:4 every ::1 with lines lw 1 title "volume-averaged (controlled)", \
     R."/bulkVelocity_Re".Re."_n".last.".csv" using 1:3 every ::1 axes x1y2 with lines lw 2 title "force"
unset y2label
unset y2tics
set ytics mirror
set output R."/convergence_Re".Re.".png"
set title "Periodic hill, Re_h = ".Re.": SPH against OpenFOAM 200x100"
set xlabel "particles per hill height"
set ylabel "error"
set logscale xy
set xrange [*:*]
set autoscale y
plot R."/summary_Re".Re.".csv" using 2:8 every ::1 with linespoints lw 2 pt 7 title "profile RMS |U - U_ref| / U_b", \
     R."/summary_Re".Re.".csv" using 2:10 every ::1 with linespoints lw 2 pt 5 title "separation |dx| / h", \
     R."/summary_Re".Re.".csv" using 2:12 every ::1 with linespoints lw 2 pt 9 title "reattachment relative"
