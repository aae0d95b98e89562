# restitution.gp -- doc/figures/restitution.png: the restitution coefficient
# of two 1 um spheres against impact speed, measured by adem-collide, beside
# the undamped head-on theory e = (1 - v_c^2/v^2)^(1/2) (doc/03-damping.md).
#
#   bench/collide_restitution.sh build /tmp/collide
#   gnuplot -e "dir='/tmp/collide'" doc/figures/restitution.gp
#
# (run from the top of the source tree; writes doc/figures/restitution.png)
if (!exists("dir")) dir = "bench/out/collide"
if (!exists("out")) out = "doc/figures/restitution.png"
set terminal pngcairo size 900,620 font "DejaVu Sans,11"
set output out
set datafile separator ","
set key autotitle columnhead
set logscale x
set xrange [0.5:10]
set yrange [-0.02:1.05]
set xtics (0.5, 1, 2, 3, 5, 10)
set grid lc rgb "#dddddd"
set xlabel "impact speed  v / v_c   (two 1 µm spheres: v_c = 0.461 m/s)"
set ylabel "restitution coefficient  e_n"
set key below box maxrows 3 width -2
theory(x) = x > 1 ? sqrt(1 - 1/(x*x)) : 0
set samples 2000
plot theory(x) title "theory, undamped: e = (1 - v_c^2/v^2)^{1/2}" lw 2 lc rgb "#222222", \
     dir."/undamped_T1000.csv" using 5:7 title "undamped, dt = T/1000" with points pt 7 ps 0.9 lc rgb "#1f77b4", \
     dir."/undamped_T50.csv" using 5:7 title "undamped, dt = T/50 (the default)" with points pt 6 ps 1.3 lc rgb "#ff7f0e", \
     dir."/damped.csv" using 5:7 title "two spheres, defaults: α_n = 0.4, μ_f = 0.3" with linespoints pt 5 ps 0.8 lc rgb "#2ca02c", \
     dir."/wall.csv" using 5:7 title "sphere on the wall, defaults (v_c of that pair)" with linespoints pt 9 ps 0.9 dt 2 lc rgb "#9467bd"
