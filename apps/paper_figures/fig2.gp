# Fig. 2 of the paper: a(N) and the removed volume (1-gamma)W(N) against N
# (log scale) for the four cases, the closed-form limits a_inf and
# (1-gamma)W_inf as horizontal lines (they do not depend on gamma).
# gnuplot -e "data='DIR'" -e "out='fig2.png'" fig2.gp   (DIR: paper_figures output)
if (!exists("data")) data = "."
if (!exists("out")) out = "fig2.png"
load data."/vars.gp"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 900,820 enhanced font "DejaVu Sans,11" linewidth 1.5
} else {
  set terminal png size 900,820 enhanced font "DejaVu Sans,11" linewidth 2
}
set output out
set encoding utf8

# case, colour, dash, title
array cname[4] = ["g0_q0788", "g05_q0788", "g0_q310", "g05_q310"]
array ccol[4] = ["#1f4e9c", "#6fa8dc", "#b22222", "#f08080"]
array cdash[4] = [1, 2, 1, 2]
array ctit[4]
ctit[1] = "Q̄ = 0.788·10^{-6} (Q*/(μP) = 0.875), γ = 0"
ctit[2] = "Q̄ = 0.788·10^{-6} (Q*/(μP) = 0.875), γ = 0.5"
ctit[3] = "Q̄ = 0.31·10^{-5} (Q*/(μP) = 0.509), γ = 0"
ctit[4] = "Q̄ = 0.31·10^{-5} (Q*/(μP) = 0.509), γ = 0.5"

set multiplot layout 2,1 title "Fig. 2: contact half-width and removed volume, P̄ = 0.631·10^{-5}, K̄_w = 0.0495, n = ".nodes font ",12"
set logscale x
set xrange [1:1e6]
set format x "10^{%T}"
set grid xtics mxtics ytics lc rgb "#dddddd"
set xlabel "N (cycles)"
set key at graph 0.02, graph 0.8 left top samplen 3 spacing 1.15 font ",10" opaque box lc rgb "#bbbbbb"

set ylabel "10^3 a(N)/R"
set yrange [4.9:6.5]
set label 1 sprintf("a_∞ = %.4f·10^{-3}", ainf_g0_q0788*1e3) at 1.5, ainf_g0_q0788*1e3 offset 0,0.6 font ",10"
set label 2 sprintf("a_∞ = %.4f·10^{-3}", ainf_g0_q310*1e3) at 1.5, ainf_g0_q310*1e3 offset 0,0.6 font ",10"
set label 3 sprintf("a(0) = %.4f·10^{-3} (closed form)", a0_g0_q310*1e3) at 1.5, a0_g0_q310*1e3 offset 0,0.6 font ",10"
plot for [i=1:4] data."/history_".cname[i].".dat" using 1:($2*1e3) with lines lw 1.6 dt cdash[i] lc rgb ccol[i] title ctit[i], \
     ainf_g0_q0788*1e3 with lines dt 3 lw 1.2 lc rgb "#1f4e9c" notitle, \
     ainf_g0_q310*1e3 with lines dt 3 lw 1.2 lc rgb "#b22222" notitle
unset label 1
unset label 2
unset label 3

set ylabel "10^9 (1-γ) W(N)/R^2  (W one-sided)"
set yrange [0:10]
set label 1 sprintf("(1-γ)W_∞ = %.3f·10^{-9}", Wrinf_g0_q0788*1e9) at 1.5, Wrinf_g0_q0788*1e9 offset 0,0.6 font ",10"
set label 2 sprintf("(1-γ)W_∞ = %.3f·10^{-9}", Wrinf_g0_q310*1e9) at 1.5, Wrinf_g0_q310*1e9 offset 0,0.6 font ",10"
plot for [i=1:4] data."/history_".cname[i].".dat" using 1:($3*1e9) with lines lw 1.6 dt cdash[i] lc rgb ccol[i] title ctit[i], \
     Wrinf_g0_q0788*1e9 with lines dt 3 lw 1.2 lc rgb "#1f4e9c" notitle, \
     Wrinf_g0_q310*1e9 with lines dt 3 lw 1.2 lc rgb "#b22222" notitle
unset multiplot
