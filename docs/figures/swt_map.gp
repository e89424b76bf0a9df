# The SWT maps of the README's Fatigue section:
#   gnuplot -e "n0='punch_0.csv'; n1='punch_1e6.csv'; out='swt_map.png'" swt_map.gp
# (the CSVs of fretwear fatigue on examples/fatigue_grid_punch.csv).
set terminal pngcairo size 1000,420 font ",10"
set output out
set datafile separator ","
set multiplot layout 1,2 title "SWT (Pa) below the steel flat punch with rounded edges, Q*/(mu P) = 0.6"
set xlabel "x (mm)"
set ylabel "depth z (mm)"
set yrange [0.8:0]
set cbrange [0:1.3e5]
set palette rgbformulae 33,13,10
set title "N = 0"
plot n0 skip 1 using ($1*1e3):($2*1e3):($3 > 0 ? $3 : 0) with image notitle
set title "N = 10^6 (after the running-in)"
plot n1 skip 1 using ($1*1e3):($2*1e3):($3 > 0 ? $3 : 0) with image notitle
unset multiplot
