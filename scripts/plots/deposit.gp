# Deposit thickness over a hillshade of the terrain, with the deposit
# outline. Run by lsph-post --plots, which sets:
#   map      table: x, y, hillshade (0-255), thickness (m, NaN where none),
#            a blank line after each grid row
#   outline  table: x, y of the outline rings, a blank line between rings
#   out      the PNG to write
#   title_text
set terminal pngcairo size 1000,850 enhanced font ',10'
set output out
set title title_text
set size ratio -1
set xlabel 'easting (m)'
set ylabel 'northing (m)'
set format x '%.0f'
set format y '%.0f'
set xtics rotate by 30 right
set cblabel 'deposit thickness (m)'
set palette defined (0 '#fff7bc', 0.35 '#fec44f', 0.7 '#d95f0e', 1 '#7f2704')
set key top right box opaque
# NaN cells stay in the table as points (drawn empty): 'with image' needs
# the whole regular grid, and skipping them as missing shears the picture
set autoscale fix
plot map using 1:2:3:3:3 with rgbimage notitle, \
     map using 1:2:4 with image title 'thickness', \
     outline using 1:2 with lines lw 1.5 lc rgb '#0050b0' title 'outline (alpha shape)'
