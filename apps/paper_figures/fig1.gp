# Fig. 1 of the paper: p(x,N) (top) and w(x,N) (bottom) for gamma = 0 (left)
# and gamma = 0.5 (right), Q_bar = 0.31e-5, N from 0 through the running-in,
# the asymptotic p_inf (5.1) and w_inf (5.7) dashed.
# gnuplot -e "data='DIR'" -e "out='fig1.png'" fig1.gp   (DIR: paper_figures output)
if (!exists("data")) data = "."
if (!exists("out")) out = "fig1.png"
load data."/vars.gp"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 900,820 enhanced font "DejaVu Sans,11" linewidth 1.5
} else {
  set terminal png size 900,820 enhanced font "DejaVu Sans,11" linewidth 2
}
set output out
set encoding utf8

array col[6] = ["#000000", "#1f77b4", "#2ca02c", "#ff7f0e", "#d62728", "#9467bd"]
array lab[6] = ["0", "10^3", "10^4", "3·10^4", "10^5", "10^6"]
cs = cs_g0_q310
ai = ainf_g0_q310

set multiplot layout 2,2 title "Fig. 1: pressure and wear, Q̄ = 0.31·10^{-5} (Q*/(μP) = 0.509), P̄ = 0.631·10^{-5}, K̄_w = 0.0495, n = ".nodes font ",12"
set xrange [-ai*1e3:ai*1e3]
set xtics 1
set mxtics 2
set grid xtics ytics lc rgb "#dddddd"
set xlabel "10^3 x/R"
set style arrow 1 nohead dt 3 lc rgb "#888888" lw 1

# pressure
set yrange [0:2.6]
set ylabel "10^3 p̄ = 10^3·2p/(πE*)"
set key top center maxrows 3 samplen 2.5 spacing 1.1 font ",10" opaque box lc rgb "#bbbbbb" title "N" width -1
do for [g in "g0_q310 g05_q310"] {
  set title (g eq 'g0_q310' ? "γ = 0 (all wear particles removed)" : "γ = 0.5 (third body: κ̄ = 1.1, k̄_t = 0.57)")
  unset arrow
  set arrow from -cs*1e3, graph 0 to -cs*1e3, graph 1 as 1
  set arrow from cs*1e3, graph 0 to cs*1e3, graph 1 as 1
  set label 1 "-c*" at -cs*1e3, graph 0.04 offset 0.4,0 font ",10" tc rgb "#555555"
  set label 2 "c*" at cs*1e3, graph 0.04 offset -2.2,0 font ",10" tc rgb "#555555"
  set label 3 "p → ∞ at ±c* as N → ∞ (clipped)" at graph 0.5, graph 0.6 center font ",9" tc rgb "#555555"
  plot for [i=1:6] data."/profiles_".g.".dat" index (i-1) using ($1*1e3):($2*1e3) \
         with lines lw 1.2 lc rgb col[i] title lab[i], \
       data."/asymptotic_".g.".dat" using ($1*1e3):($2*1e3) with lines dt 2 lw 1.4 lc rgb "#000000" title "∞ (5.1)"
}
unset label 1
unset label 3

# wear: the right slip zone only (w is even, and 0 for |x| < c*)
set xrange [(cs - 0.15*(ai - cs))*1e3:ai*1e3]
set xtics 0.25
set mxtics 5
set yrange [0:3.2]
set ylabel "10^6 w̄ = 10^6 w/R"
set key top center maxrows 2 samplen 2.5 spacing 1.1 font ",10" opaque box lc rgb "#bbbbbb" title "N" width -1
do for [g in "g0_q310 g05_q310"] {
  set title (g eq 'g0_q310' ? "γ = 0: wear in the slip zone c* < x < a(N)" : "γ = 0.5: wear in the slip zone c* < x < a(N)")
  unset arrow
  set arrow from cs*1e3, graph 0 to cs*1e3, graph 1 as 1
  set label 2 "c*" at cs*1e3, graph 0.04 offset -2.2,0 font ",10" tc rgb "#555555"
  plot for [i=2:6] data."/profiles_".g.".dat" index (i-1) using ($1*1e3):($3*1e6) \
         with lines lw 1.2 lc rgb col[i] title lab[i], \
       data."/asymptotic_".g.".dat" using ($1*1e3):($3*1e6) with lines dt 2 lw 1.4 lc rgb "#000000" title "∞ (5.7)"
}
unset multiplot
