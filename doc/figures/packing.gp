# packing.gp -- draws doc/figures/packing.png from the CSV that packing.sh
# extracts (x_m, y_m, z_m, r_m, Z): the packing seen along +y, spheres as
# discs of their true radius, far ones drawn first, coloured by Z.
if (!exists("csv")) csv = "/tmp/packing.csv"
if (!exists("out")) out = "doc/figures/packing.png"
set terminal pngcairo size 700,760 font "DejaVu Sans,11"
set output out
set datafile separator ","
set size ratio -1
set xrange [0:20]
set yrange [0:19]
set xlabel "x (µm)"
set ylabel "z (µm)"
set cblabel "coordination number Z"
set cbrange [-0.5:6.5]
set cbtics 0,1,6
set palette maxcolors 7
set palette defined (0 "#bbbbbb", 1 "#4575b4", 2 "#91bfdb", 3 "#fee090", 4 "#fc8d59", 5 "#d73027", 6 "#7f0000")
set style fill solid 1.0 border lc rgb "#333333"
set title "300 spheres, r_p = 1 µm, U_0 = 0.5 m/s, w = 30 mJ/m^2 (side view)"
set arrow from 0,4 to 20,4 nohead dt 2 lw 1.5 lc rgb "#000000" front
# Far spheres (large y) first, so that near ones cover them.
plot "< sort -t, -k2 -g -r ".csv." | grep -v x_m" \
     using ($1*1e6):($3*1e6):($4*1e6):5 with circles lc palette notitle
