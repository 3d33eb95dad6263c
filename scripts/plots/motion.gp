# Front and rear of the mass against time: travel (top) and speed (bottom).
# Run by lsph-post --plots, which writes these variables to motion_vars.gp
# beside the picture:
#   series   table: time, kinetic energy, max speed, front travel, rear travel,
#            front speed, rear speed (NaN where the run recorded none)
#   has_front, has_rear  1 when the run recorded that end
#   out      the PNG to write
#   title_text   what the picture shows and why the run stopped
#   travel_text, travel_note   the direction travel and speed are measured
#            along, and what it is
#   travel_label, speed_label   the panels' y labels
#   front_key, rear_key, front_speed_key, rear_speed_key   the key's entries
set terminal pngcairo size 1000,850 noenhanced font ',10'
set output out
set datafile missing 'NaN'
set multiplot layout 2,1 title title_text."\n".travel_text."\n".travel_note font ',11'
set grid
# keys where the curves seldom are: travel grows from 0 (top left free),
# speeds fall off at the end (top right free)
set key top left reverse Left box opaque
# headroom above the curves for the key
set offsets 0, 0, graph 0.25, 0
set xlabel 'time (s)'
set ylabel travel_label
set xzeroaxis lt -1 lw 1
if (has_front && has_rear) {
  plot series using 1:4 with lines lw 2 title front_key, \
       series using 1:5 with lines lw 2 title rear_key
} else {
  if (has_front) { plot series using 1:4 with lines lw 2 title front_key } \
  else { plot series using 1:5 with lines lw 2 title rear_key }
}
set ylabel speed_label
set key top right noreverse Right box opaque
if (has_front && has_rear) {
  plot series using 1:6 with lines lw 2 title front_speed_key, \
       series using 1:7 with lines lw 2 title rear_speed_key
} else {
  if (has_front) { plot series using 1:6 with lines lw 2 title front_speed_key } \
  else { plot series using 1:7 with lines lw 2 title rear_speed_key }
}
unset multiplot
