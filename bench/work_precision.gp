# Work-precision of fw_advance (docs/work-precision.md): the relative error
# of a(N) (left) and W(N) (right), maximum over N = 1e3 ... 1e6, against the
# run time to N = 1e6, one row a case (the paper's four, the Hertz cylinder,
# two extreme partial slips); lines join the tolerances of one n,
# the symbols are the fixed-step runs (dN = 1 extrapolated from its horizon).
# gnuplot -e "data='DIR'" -e "out='work_precision.png'" work_precision.gp
#   (DIR: the output directory of work_precision)
if (!exists("data")) data = "."
if (!exists("out")) out = "work_precision.png"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 1000,2600 enhanced font "DejaVu Sans,10" linewidth 1.5
} else {
  set terminal png size 1000,2600 enhanced font "DejaVu Sans,10" linewidth 2
}
set output out
set encoding utf8

array cname[7] = ["g0_q310", "g0_q0788", "g05_q310", "g05_q0788", "hertz", \
                  "qr0.999999", "qr1e-3"]
array ctit[7] = ["Q̄ = 0.31·10^{-5}, γ = 0 (the paper's example)", \
                 "Q̄ = 0.788·10^{-6}, γ = 0", "Q̄ = 0.31·10^{-5}, γ = 0.5", \
                 "Q̄ = 0.788·10^{-6}, γ = 0.5", "Hertz cylinder (d̄ = 0)", \
                 "Q*/(μP) = 0.999999 (thin stick zone)", \
                 "Q*/(μP) = 10^{-3} (thin slip zone)"]
array ncol[5] = ["#9ecae1", "#6baed6", "#1f4e9c", "#08306b", "#000000"]
array nlab[5] = ["n = 50", "n = 100", "n = 200", "n = 400", "n = 800"]
array kcol[3] = ["#b22222", "#2e8b57", "#ff8c00"]
array kpt[3] = [5, 7, 9]
array klab[3] = ["dN = 1 (trapezoid), extrapolated", "fixed dN = 100, BDF2", \
                 "fixed dN = 100, trapezoid"]
array qname[2] = ["a(N)", "W(N)"]
array qcol[2] = [3, 4]

set multiplot layout 7,2 margins 0.08,0.97,0.025,0.94 spacing 0.09,0.045 title "fw\\_advance (BDF2): relative error, max over N = 10^3 … 10^6, against run time to N = 10^6" font ",11"
set logscale xy
set format x "10^{%T}"
set format y "10^{%T}"
set grid xtics ytics lc rgb "#dddddd"
set offsets 0, 0, graph 0.05, graph 0.05
set xlabel "run time, s (OPENBLAS\\_NUM\\_THREADS=1)"
set key vertical maxrows 3 font ",9" box lc rgb "#bbbbbb"
set key at screen 0.5, 0.97 center top
do for [i=1:7] {
  do for [q=1:2] {
    set title ctit[i]." — error of ".qname[q] font ",10"
    set ylabel "relative error of ".qname[q]
    f = data."/wp_".cname[i].".dat"
    fc = data."/wp_".cname[i]."_cmp.dat"
    if (i == 1 && q == 1) {
      plot for [k=0:4] f index k using 2:qcol[q] with linespoints pt 7 ps 0.7 lc rgb ncol[k+1] title nlab[k+1], \
           for [k=0:2] fc using ($1 == k ? $2 : NaN):qcol[q] with points pt kpt[k+1] ps 1.6 lc rgb kcol[k+1] title klab[k+1]
    } else {
      plot for [k=0:4] f index k using 2:qcol[q] with linespoints pt 7 ps 0.7 lc rgb ncol[k+1] notitle, \
           for [k=0:2] fc using ($1 == k ? $2 : NaN):qcol[q] with points pt kpt[k+1] ps 1.6 lc rgb kcol[k+1] notitle
    }
  }
}
unset multiplot
