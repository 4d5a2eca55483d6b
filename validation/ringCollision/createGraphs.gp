# Ring collision: energy histories, ring centres and velocities, and picture sequences.
# Usage: gnuplot -e "R='results'; list='asOn asOff'; full=1" createGraphs.gp
set datafile separator ","
set terminal pngcairo size 1000,600 noenhanced font ",11"
set grid
set key outside right
label(n) = (n eq "asOn" ? "artificial stress on" : "artificial stress off")
set output R."/energy.png"
set xlabel "t [us]"
set ylabel "energy [J/m]"
set title "Ring collision: kinetic, elastic (strain) and total energy"
plot for [n in list] R."/solidEnergy_".n.".csv" every ::1 using ($1*1e6):5 with lines lw 2 title "kinetic, ".label(n), \
     for [n in list] R."/solidEnergy_".n.".csv" every ::1 using ($1*1e6):8 with lines lw 2 dt 2 title "elastic, ".label(n), \
     for [n in list] R."/solidEnergy_".n.".csv" every ::1 using ($1*1e6):9 with lines lw 3 title "total, ".label(n)
set output R."/centres.png"
set multiplot layout 2,1
set ylabel "centre x [m]"
set title "Ring centres and velocities (ring 0 left, ring 1 right)"
plot for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):2 with lines lw 2 title "ring 0, ".label(n), \
     for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):8 with lines lw 2 title "ring 1, ".label(n)
set ylabel "centre Ux [m/s]"
set title ""
plot for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):4 with lines lw 2 title "ring 0, ".label(n), \
     for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):10 with lines lw 2 title "ring 1, ".label(n)
unset multiplot
set output R."/clusters.png"
set ylabel "clusters per ring (1.5 dx links)"
set title "Fracture indicator"
plot for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):6 with steps lw 2 title "ring 0, ".label(n), \
     for [n in list] R."/bodies_".n.".csv" every ::1 using ($1*1e6):12 with steps lw 2 dt 2 title "ring 1, ".label(n)
if (full) {
    set terminal pngcairo size 1600,820 noenhanced font ",10"
    unset grid
    set size ratio -1
    set cbrange [0:2e6]
    set palette rgbformulae 22,13,-31
    set xrange [-0.09:0.09]
    set yrange [-0.065:0.065]
    unset key
    unset xlabel
    unset ylabel
    do for [n in list] {
        set output R."/sequence_".n.".png"
        set multiplot layout 2,4 title "Ring collision, ".label(n).": particles coloured by von Mises stress [Pa] (0 to 2 MPa)"
        do for [k in "0 5 10 15 20 25 30 35"] {
            f = R."/snapshot_".n."_".k.".csv"
            set title sprintf("t = %d us", int(k) * 10)
            plot f every ::1 using 1:2:4 with points pt 7 ps 0.25 palette
        }
        unset multiplot
    }
}
