# Dam-break figures: surge front Z(T) (experiments as points, interFoam and SPH as lines) and
# the energy history of the finest run. Call: gnuplot -e "R='results'; list='25 50 100'" createGraphs.gp
set terminal pngcairo size 900,600 font ",11"
set datafile separator ","
set datafile commentschars "#"
set grid
set output R."/front.png"
set title "Dam break (Martin and Moyce column): surge front"
set xlabel "T = t sqrt(2g/a)"
set ylabel "Z = z/a"
set key top left
set xrange [0:3.2]
plot "reference/experiment/martin-moyce-1952-n2-2.csv" using 1:2 every ::1 with points pt 7 ps 1.2 title "Martin and Moyce 1952", \
     "reference/experiment/koshizuka-oka-1996.csv" using 1:2 every ::1 with points pt 5 ps 1.2 title "Koshizuka and Oka 1996", \
     "reference/openfoam/results/front_N50.csv" using 2:4 every ::1 with lines lw 3 lc rgb "black" title "interFoam, 50 cells per a", \
     for [n in list] R."/damBreak_a".n.".csv" using 2:4 every ::1 with lines lw 2 title "SPH, a/".n
set output R."/energy.png"
set title "Dam break: energy per unit depth (finest SPH run)"
set ylabel "energy [J/m]"
set key top right
last = word(list, words(list))
plot R."/damBreak_a".last.".csv" using 2:8 every ::1 with lines lw 2 title "kinetic", \
     R."/damBreak_a".last.".csv" using 2:9 every ::1 with lines lw 2 title "potential", \
     R."/damBreak_a".last.".csv" using 2:10 every ::1 with lines lw 2 title "total"
