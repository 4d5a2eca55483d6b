# Closed-tank dam break figures: energy history and surge front. gnuplot -e "R='results'" closedTank.gp
set terminal pngcairo size 900,600 font ",11"
set datafile separator ","
set datafile commentschars "#"
set grid
set output R."/closedTank_energy.png"
set title "Closed-tank dam break (Koshizuka and Oka, L/40): energy per unit depth"
set xlabel "t [s]"
set ylabel "energy [J/m]"
set key top right
plot R."/closedTank.csv" using 1:8 every ::1 with lines lw 2 title "kinetic", \
     R."/closedTank.csv" using 1:9 every ::1 with lines lw 2 title "potential", \
     R."/closedTank.csv" using 1:10 every ::1 with lines lw 2 title "total"
set output R."/closedTank_front.png"
set title "Closed-tank dam break: surge front (far wall at Z = 4)"
set xlabel "T = t sqrt(2g/L)"
set ylabel "Z = z/L"
set key top left
set xrange [0:4]
set yrange [1:4.2]
plot "reference/experiment/koshizuka-oka-1996.csv" using 1:2 every ::1 with points pt 5 ps 1.2 title "Koshizuka and Oka 1996", \
     "reference/openfoam/results/front_N50.csv" using 2:4 every ::1 with lines lw 3 lc rgb "black" title "interFoam, open tank, 50 cells per a", \
     R."/closedTank.csv" using 2:4 every ::1 with lines lw 2 title "SPH, closed tank, L/40"
