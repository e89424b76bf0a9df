# Fig. 3 of the paper: the surface stress sigma_xx(x, N) (4.10) for several N
# at Q_bar = 0.31e-5, gamma = 0, and the asymptotic sigma_inf (5.6) dashed.
# mu = 0.5 (the paper does not give it). Q* acts towards +x.
# gnuplot -e "data='DIR'" -e "out='fig3.png'" fig3.gp   (DIR: paper_figures output)
if (!exists("data")) data = "."
if (!exists("out")) out = "fig3.png"
load data."/vars.gp"
if (strstrt(GPVAL_TERMINALS, "pngcairo") > 0) {
  set terminal pngcairo size 900,600 enhanced font "DejaVu Sans,11" linewidth 1.5
} else {
  set terminal png size 900,600 enhanced font "DejaVu Sans,11" linewidth 2
}
set output out
set encoding utf8

array col[6] = ["#000000", "#1f77b4", "#2ca02c", "#ff7f0e", "#d62728", "#9467bd"]
array lab[6] = ["0", "10^3", "10^4", "3·10^4", "10^5", "10^6"]
cs = cs_g0_q310
ai = ainf_g0_q310
a0 = a0_g0_q310

set title "Fig. 3: surface stress σ_{xx}(x, N), Q̄ = 0.31·10^{-5}, γ = 0, μ = 0.5 (assumed; not given in the paper), n = ".nodes font ",12"
set xrange [-1.5*ai*1e3:1.5*ai*1e3]
set yrange [-1.6:2.6]
set xtics 1
set mxtics 2
set grid xtics ytics lc rgb "#dddddd"
set xlabel "10^3 x/R"
set ylabel "10^3 σ̄_{xx} = 10^3·2σ_{xx}/(πE*)   (tension > 0)"
set key top right maxrows 4 samplen 2.5 spacing 1.1 font ",10" opaque box lc rgb "#bbbbbb" title "N" width -1
set style arrow 1 nohead dt 3 lc rgb "#888888" lw 1
set arrow from -cs*1e3, graph 0 to -cs*1e3, graph 1 as 1
set arrow from cs*1e3, graph 0 to cs*1e3, graph 1 as 1
set arrow from -a0*1e3, graph 0 to -a0*1e3, graph 1 as 1
set label 1 "-c*" at -cs*1e3, graph 0.04 offset 0.4,0 font ",10" tc rgb "#555555"
set label 2 "c*" at cs*1e3, graph 0.04 offset -2.2,0 font ",10" tc rgb "#555555"
set label 3 "-a(0)" at -a0*1e3, graph 0.04 offset -4.2,0 font ",10" tc rgb "#555555"
set label 4 "σ_{xx} → ±∞ at ±c* as N → ∞\n(curves clipped)" at graph 0.02, graph 0.3 left font ",10" tc rgb "#555555"
plot for [i=1:6] data."/sigma_g0_q310.dat" index (i-1) using ($1*1e3):($2*1e3) \
       with lines lw 1.2 lc rgb col[i] title lab[i], \
     data."/sigma_inf_g0_q310.dat" using ($1*1e3):($2*1e3) with lines dt 2 lw 1.4 lc rgb "#000000" title "∞ (5.6)"
