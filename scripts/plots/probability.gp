# An ensemble's probability map over a hillshade of the terrain, with the
# release areas, the members counted, the CRS, a scale bar and a north
# arrow. Run by lsph-ensemble products --plots, which writes these variables
# to NAME_vars.gp beside the picture (gnuplot -e "load 'NAME_vars.gp'" this
# script redraws it from that folder):
#   map      table: x, y, hillshade (0-255), probability (0-1, NaN where no
#            member reached), a blank line after each grid row
#   release  table: x, y of the release areas' rings, a blank line between
#   has_release  0: no release drawn (none could be read)
#   out      the PNG to write
#   title_text, figures_text   the title's two lines: what the probability
#            is of; the members it counts
#   cb_text, release_key, shade_key   the colour bar's label, the key's entries
#   note1_text, note2_text     the footnote's lines
#   crs_text                   the CRS's name and EPSG code
#   png_height                 the picture's height (pixels; 1100 wide)
#   and the scale bar's and north arrow's variables (map_frame.gp)
set terminal pngcairo size 1100, png_height noenhanced font ',10'
set output out
set title title_text."\n".figures_text font ',11'
set size ratio -1
set xlabel 'easting (m)    '.crs_text
set ylabel 'northing (m)'
set format x '%.0f'
set format y '%.0f'
set xtics rotate by 30 right
set cblabel cb_text
set cbrange [0:1]
set cbtics 0.1
# ten classes of 0.1, light to dark
set palette maxcolors 10
set palette defined (0 '#ffffcc', 0.3 '#fd8d3c', 0.6 '#e31a1c', 1 '#4a0032')
set key top right box opaque samplen 2
set bmargin 8
# the footnote, 20 pixels a line from the bottom
set label 1 note1_text at screen 0.02, screen 35.0 / png_height left font ',9'
set label 2 note2_text at screen 0.02, screen 15.0 / png_height left font ',9'
# the scale bar and the north arrow: map_frame.gp, beside this script
here = ARG0[1:0]
do for [i = 1:strlen(ARG0)] { if (ARG0[i:i] eq '/') { here = ARG0[1:i] } }
load here.'map_frame.gp'
# NaN cells stay in the table as points (drawn empty), as in deposit.gp;
# the release's dashes on a white casing, to show on the dark classes
set autoscale fix
shade(c) = strcol(c) eq 'nan' ? 255 : column(c)
plot map using 1:2:(shade(3)):(shade(3)):(shade(3)) with rgbimage notitle, \
     map using 1:2:4 with image notitle, \
     keyentry with boxes fillcolor rgb '#a0a0a0' fillstyle solid title shade_key, \
     release using 1:2 with lines lw 4 lc rgb 'white' notitle, \
     release using 1:2 with lines lw 2 dt 2 lc rgb '#006d2c' \
       title (has_release ? release_key : 'release: not drawn (its file could not be read)')
