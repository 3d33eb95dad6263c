# A 2D run's deposit along the profile. Run by lsph-post --plots, which
# writes these variables to deposit_vars.gp beside the picture:
#   profile  table: s, terrain z, deposit top z (NaN where none), thickness
#   out      the PNG to write
#   title_text, figures_text   the title's two lines: the state and why the
#            run stopped; the deposit's length and volume with their definitions
set terminal pngcairo size 1000,500 noenhanced font ',10'
set output out
set title title_text."\n".figures_text
set xlabel 'distance along the profile (m)'
set ylabel 'elevation (m)'
set key top right box opaque
set grid
plot profile using 1:3:2 with filledcurves lc rgb '#d95f0e' fs solid 0.7 title 'deposit', \
     profile using 1:2 with lines lw 1.5 lc rgb '#404040' title 'terrain'
