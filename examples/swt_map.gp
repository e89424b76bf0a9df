# A map of a critical-plane parameter below the contact, from the CSV of
#   fretwear fatigue CASE.ini --N N --points GRID.csv --out FILE.csv
# with GRID.csv a grid of points (x, z), as examples/fatigue_grid_*.csv:
#
#   gnuplot -e "file='punch_1e6.csv'" swt_map.gp
#
# writes punch_1e6.png. Variables (gnuplot -e "name='value'; ..."):
#   file    the CSV of fretwear fatigue (required)
#   file2   a second one, drawn beside it on the same colour scale
#           (e.g. the same grid at another N)
#   out     the PNG (default: file with .png for .csv)
#   column  the column mapped: swt (default), findley, fatemi_socie, or an
#           average of L: swt_point, swt_line, ... (values below 0, where
#           the criterion predicts no crack, are drawn as 0)
#   scale   the factor from the case's length unit to the axes' (default
#           1e3: m to mm, for SI cases; 1 for dimensionless ones)
#   unit    the axes' length unit (default mm; R for dimensionless cases)
#   cbscale the factor from the column's unit to the colour bar's
#           (default 1e-6, Pa to MPa, for swt, findley and their averages
#           in SI cases; 1 for fatemi_socie, a strain)
#   cbunit  the colour bar's unit (default MPa for swt and findley; none
#           for fatemi_socie; give cbscale=1; cbunit='pi E*/2' for a
#           dimensionless case's swt and findley)
#   cbmax   the top of the colour bar, in its unit (cbunit), e.g. cbmax=200
#           for 200 MPa: values above it are drawn in the top colour, so
#           that one large value (near the stick-slip boundary, say) does
#           not take the whole scale (default: the largest value, of both
#           files)
#   label   the title of the map of file (default: file's name), e.g.
#           label='N = 0'
#   label2  the same for file2, e.g. label2='N = 1e6'
#   title   the title over the maps (default: the column)
if (!exists("file")) {
  print "swt_map.gp: give the CSV, gnuplot -e \"file='x.csv'\" swt_map.gp"
  exit status 1
}
if (exists("cbmax") && !(cbmax > 0)) {
  print "swt_map.gp: cbmax must be > 0 (the top of the colour bar, in its unit)"
  exit status 1
}
if (!exists("out")) {
  out = (file[strlen(file)-3:] eq ".csv" ? file[1:strlen(file)-4] : file).".png"
}
if (!exists("column")) { column = "swt" }
if (!exists("scale")) { scale = 1e3 }
if (!exists("unit")) { unit = "mm" }
if (!exists("cbscale")) { cbscale = strstrt(column, "fatemi") > 0 ? 1 : 1e-6 }
if (!exists("cbunit")) { cbunit = strstrt(column, "fatemi") > 0 ? "" : "MPa" }
if (!exists("label")) { label = file }
if (exists("file2") && !exists("label2")) { label2 = file2 }
if (!exists("title")) { title = column }
set terminal pngcairo noenhanced size (exists("file2") ? 1100 : 600),440 font ",10"
set output out
set datafile separator ","
set datafile columnheaders
set xlabel "x (".unit.")"
set ylabel "depth z (".unit.")"
set yrange [*:*] reverse
set autoscale xfix
set autoscale yfix
set palette rgbformulae 33,13,10
# the label clear of the tick labels (up to 6 characters: "0.0012")
set cblabel column.(cbunit ne "" ? " (".cbunit.")" : "") offset 3,0
set format cb "%.3g"
set rmargin 15
positive(c) = column(c) > 0 ? cbscale * column(c) : 0
# one colour scale for both maps: the larger maximum
stats file using (positive(column)) nooutput
top = STATS_max
if (exists("file2")) {
  stats file2 using (positive(column)) nooutput
  top = STATS_max > top ? STATS_max : top
}
if (exists("cbmax")) { top = cbmax }
set cbrange [0:(top > 0 ? top : 1)]
set multiplot layout 1,(exists("file2") ? 2 : 1) title title
set title label
plot file using ($1*scale):($2*scale):(positive(column)) with image notitle
if (exists("file2")) {
  set title label2
  plot file2 using ($1*scale):($2*scale):(positive(column)) with image notitle
}
unset multiplot
