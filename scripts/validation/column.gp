# Granular column collapse: run-out and final height against the aspect
# ratio (log axes), lsph per spacing against Lube et al. 2005.
# gnuplot -e "datafile='column-runout.tsv'; outfile='x.png'; model='default options'; dps='0.0125 0.00625'" column.gp
# datafile: one block per spacing, coarse to fine, of: a runout height;
# dps: the spacings (m) of the blocks, in the same order; model: the runs'
# options, for the title.
set terminal pngcairo size 1200,550 font ",10"
set output outfile
set multiplot layout 1,2 title "Granular column collapse (2D, ".model.") against Lube et al. 2005"
set logscale xy
set xlabel "aspect ratio a = H0/L0"
set grid
set key top left
set xrange [0.3:12]
stats datafile using 1 nooutput
nb = STATS_blocks
colours = "#1f77b4 #ff7f0e #d62728 #2ca02c"
short(x) = x <= 1.8 ? 1.2 * x : 1/0
tall(x) = x >= 2.8 ? 1.9 * x**(2.0/3) : 1/0
hshort(x) = x <= 1.15 ? x : 1/0
htall(x) = x >= 1.15 ? x**0.4 : 1/0
set ylabel "run-out (L - L0)/L0"
set title "run-out"
plot short(x) lw 2 lc rgb "black" title "1.2 a (a <= 1.8)", \
     tall(x) lw 2 dt 2 lc rgb "black" title "1.9 a^{2/3} (a >= 2.8)", \
     for [i=0:nb-1] datafile index i using 1:2 with linespoints pt 7 ps 1.2 lc rgb word(colours, i + 1) \
       title "lsph, dp = " . word(dps, i + 1) . " m"
set ylabel "final height H/L0"
set title "final height at the wall"
plot hshort(x) lw 2 lc rgb "black" title "a (a <= 1.15)", \
     htall(x) lw 2 dt 2 lc rgb "black" title "a^{2/5} (a >= 1.15)", \
     for [i=0:nb-1] datafile index i using 1:3 with linespoints pt 7 ps 1.2 lc rgb word(colours, i + 1) \
       title "lsph, dp = " . word(dps, i + 1) . " m"
unset multiplot
