# Tip displacement and energy histories of the oscillating-plate study.
# Usage: gnuplot -e "R='results'; list='5 10 20'; Ttheory=0.254" createGraphs.gp
set datafile separator ","
set terminal pngcairo size 900,560 noenhanced font ",11"
set key top right
set grid
set output R."/tipDisplacement.png"
set xlabel "t / T_theory"
set ylabel "tip displacement [m]"
set title sprintf("Oscillating plate: tip displacement (T_theory = %.4f s)", Ttheory)
plot for [n in list] R."/plateTip_H".n.".csv" every ::1 using ($1/Ttheory):2 with lines lw 2 title "H/dx = ".n, \
     0 with lines lc "black" dt 2 notitle
set output R."/energy.png"
set key below maxrows 3
set ylabel "energy [J/m]"
set title "Oscillating plate: kinetic, elastic and total energy"
plot for [n in list] R."/solidEnergy_H".n.".csv" every ::1 using ($1/Ttheory):5 with lines lw 1 title "kinetic, H/dx = ".n, \
     for [n in list] R."/solidEnergy_H".n.".csv" every ::1 using ($1/Ttheory):8 with lines lw 1 dt 2 title "elastic, H/dx = ".n, \
     for [n in list] R."/solidEnergy_H".n.".csv" every ::1 using ($1/Ttheory):9 with lines lw 3 title "total, H/dx = ".n
