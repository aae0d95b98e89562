# jkr_curve.gp -- doc/figures/jkr_curve.png: the dimensionless JKR curve
# (SI eq. S4) with its stable and unstable branches, the make-break cycle
# whose area is the energy lost, 0.935503 F_C delta_C, and the knots of
# adem's look-up table on top (doc/02-jkr-contact.md).
#
#   build/tools/adem-table --csv /tmp/jkr_table.csv
#   gnuplot -e "table='/tmp/jkr_table.csv'" doc/figures/jkr_curve.gp
#
# (run from the top of the source tree; writes doc/figures/jkr_curve.png)
if (!exists("table")) table = "/tmp/jkr_table.csv"
if (!exists("out")) out = "doc/figures/jkr_curve.png"
set terminal pngcairo size 900,600 font "DejaVu Sans,11"
set output out
set datafile separator ","
c6 = 6.0**(1.0/3)
d(x) = c6 * (2*x*x - 4.0/3*sqrt(x))
F(x) = 4*x**3 - 4*x**1.5
x_sep = 6.0**(-2.0/3)
x_touch = (2.0/3)**(2.0/3)
x_tension = 2.0**(-2.0/3)
set parametric
set trange [0:1.45]
set samples 2000
set xrange [-1.6:3.2]
set yrange [-1.25:3.0]
set grid lc rgb "#e4e4e4"
set xzeroaxis lt 1 lc rgb "#888888"
set yzeroaxis lt 1 lc rgb "#888888"
set xlabel "overlap  δ / δ_C"
set ylabel "elastic-adhesive force  F_{ne} / F_C   (> 0 repulsive)"
set key top left box opaque
set label 1 "first touch (0, -8/9)" at 0.08, -0.80 front
set label 2 "maximum tension (-0.481, -1)" at -0.46, -1.12
set label 3 "separation\n(-1, -5/9)" at -1.58, -0.66 front
set label 4 "zero load (1.211, 0)" at 1.25, -0.12
set label 5 "area = 0.935503 F_C δ_C" at -0.88, -0.62 front font ",10"
set arrow 1 from 0, 0 to 0, -8.0/9 lw 2 lc rgb "#d62728" head filled size screen 0.015,20
set arrow 2 from -1, -5.0/9 to -1, 0 lw 2 lc rgb "#d62728" head filled size screen 0.015,20
plot sample \
  [t=x_sep:1.45] "+" using (d($1) <= 0 ? d($1) : 1/0):(F($1)) with filledcurves y1=0 lc rgb "#f6b3b3" title "lost in one make-break cycle", \
  [t=0:x_sep] d(t), (t <= x_sep ? F(t) : 1/0) with lines dt (8,6) lw 2 lc rgb "#8c8c8c" title "unstable branch (x < 6^{-2/3})", \
  [t=0:1.45] d(t), (t >= x_sep ? F(t) : 1/0) with lines lw 2.5 lc rgb "#1f3f7f" title "stable branch: S4, x = a/a_0 ≥ 6^{-2/3}", \
  table every 12 using 1:2 with points pt 7 ps 0.6 lc rgb "#ff7f0e" title "adem's table (every 12th knot)", \
  "-" using 1:2 with points pt 5 ps 1.1 lc rgb "#000000" title "reference points"
0,-0.888888888888889
-0.480749856769136,-1
-1,-0.555555555555556
1.21141372855476,0
e
