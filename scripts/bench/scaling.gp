# The chart of scripts/bench/scaling.sh: fluid particle-steps per second
# (the step loop) and peak resident memory per fluid particle against the
# fluid count, medians of the runs, the runs as points. gnuplot -e "dir='DIR'"
set terminal pngcairo size 900,700 font ",10"
set output dir.'/performance-scaling.png'
set datafile separator "\t"
set multiplot layout 2,1 title "lsph-run, 3D dam break: cost and memory against the problem size"
set logscale x
set format x "10^{%L}"
set grid
set key top right
set xrange [5e3:2e6]
set ylabel "fluid particle-steps / s"
set key bottom right
set yrange [0:*]
plot dir.'/summary.tsv' every ::1 using 2:5 with linespoints lw 2 pt 7 title 'median', \
     dir.'/scaling.tsv' every ::1 using 2:8 with points pt 6 lc rgb '#888888' title 'runs'
set ylabel "peak RSS / fluid particle (bytes)"
set key top right
set xlabel "fluid particles"
set y2label "peak RSS (MiB)"
set logscale y2
set y2tics
set ytics nomirror
plot dir.'/summary.tsv' every ::1 using 2:9 with linespoints lw 2 pt 7 title 'bytes a fluid particle (left)', \
     dir.'/summary.tsv' every ::1 using 2:7 axes x1y2 with linespoints lw 1 pt 5 dt 2 title 'peak RSS, MiB (right)', \
     dir.'/fit.tsv' every ::1 using 1:2 axes x1y2 with lines lw 1 lc rgb '#cc3333' title 'fit a + b fluid + c boundary, MiB (right)', \
     dir.'/summary.tsv' every ::1 using 2:10 axes x1y2 with points pt 4 ps 1.5 title 'dry-run estimate, MiB (right)'
unset multiplot
