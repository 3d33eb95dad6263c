# Front and rear of the mass against time: travel (top) and speed (bottom).
# Run by lsph-post --plots, which sets:
#   series   table: time, kinetic energy, max speed, front travel, rear travel,
#            front speed, rear speed (NaN where the run recorded none)
#   has_front, has_rear  1 when the run recorded that end
#   out      the PNG to write
set terminal pngcairo size 900,800 enhanced font ',10'
set output out
set datafile missing 'NaN'
set multiplot layout 2,1 title 'front and rear of the mass'
set grid
set key top left box opaque
set xlabel 'time (s)'
set ylabel 'travel (m)'
if (has_front && has_rear) {
  plot series using 1:4 with lines lw 2 title 'front', \
       series using 1:5 with lines lw 2 title 'rear'
} else {
  if (has_front) { plot series using 1:4 with lines lw 2 title 'front' } \
  else { plot series using 1:5 with lines lw 2 title 'rear' }
}
set ylabel 'speed (m/s)'
if (has_front && has_rear) {
  plot series using 1:6 with lines lw 2 title 'front', \
       series using 1:7 with lines lw 2 title 'rear'
} else {
  if (has_front) { plot series using 1:6 with lines lw 2 title 'front' } \
  else { plot series using 1:7 with lines lw 2 title 'rear' }
}
unset multiplot
