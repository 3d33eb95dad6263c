# Kinetic energy (and peak particle speed) against time. Run by lsph-post
# --plots, which writes these variables to energy_vars.gp beside the picture:
#   series     table: time, kinetic energy, max speed, ... (see motion.gp)
#   has_speed  1 when the run recorded max_speed
#   out        the PNG to write
#   title_text what the picture shows and why the run stopped
set terminal pngcairo size 900,500 noenhanced font ',10'
set output out
set datafile missing 'NaN'
set title title_text
set grid
set key top right box opaque
set xlabel 'time (s)'
set ylabel 'kinetic energy (J)'
set format y '%.2g'
if (has_speed) {
  set y2label 'max speed: the fastest particle (m/s)'
  set y2tics
  set ytics nomirror
  plot series using 1:2 with lines lw 2 title 'kinetic energy', \
       series using 1:3 axes x1y2 with lines lw 1 dt 2 title 'max speed (fastest particle)'
} else {
  plot series using 1:2 with lines lw 2 title 'kinetic energy'
}
