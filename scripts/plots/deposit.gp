# Deposit thickness over a hillshade of the terrain, with the deposit
# outline, the release's footprint, the figures, the CRS, a scale bar and a
# north arrow. Run by lsph-post --plots, which writes these variables to
# deposit_vars.gp beside the picture (gnuplot -e "load 'deposit_vars.gp'"
# this script redraws it from that folder):
#   map      table: x, y, hillshade (0-255), thickness (m, NaN where none),
#            a blank line after each grid row
#   outline  table: x, y of the deposit outline rings, a blank line between
#   release  table: the same for the release's footprint (the initial mass)
#   out      the PNG to write
#   title_text, figures_text   the title's two lines: the state and why the
#            run stopped; the deposit's area and volume, each with its definition
#   outline_key, release_key, shade_key   the key's entries
#   note1_text, note2_text, note3_text   the footnote's lines (the definitions)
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
set cblabel 'deposit thickness (m)'
set palette defined (0 '#fff7bc', 0.35 '#fec44f', 0.7 '#d95f0e', 1 '#7f2704')
set key top right box opaque samplen 2
set bmargin 8
# the footnote, 20 pixels a line from the bottom
set label 1 note1_text at screen 0.02, screen 55.0 / png_height left font ',9'
set label 2 note2_text at screen 0.02, screen 35.0 / png_height left font ',9'
set label 6 note3_text at screen 0.02, screen 15.0 / png_height left font ',9'
# the scale bar and the north arrow: map_frame.gp, beside this script
here = ARG0[1:0]
do for [i = 1:strlen(ARG0)] { if (ARG0[i:i] eq '/') { here = ARG0[1:i] } }
load here.'map_frame.gp'
# NaN cells stay in the table as points (drawn empty): 'with image' needs
# the whole regular grid, and skipping them as missing shears the picture
set autoscale fix
# cells with no terrain (hillshade nan) drawn white; a nan column is
# undefined before any expression sees it, so the text decides
shade(c) = strcol(c) eq 'nan' ? 255 : column(c)
plot map using 1:2:(shade(3)):(shade(3)):(shade(3)) with rgbimage notitle, \
     map using 1:2:4 with image notitle, \
     keyentry with boxes fillcolor rgb '#a0a0a0' fillstyle solid title shade_key, \
     release using 1:2 with lines lw 2 dt 2 lc rgb '#006d2c' title release_key, \
     outline using 1:2 with lines lw 1.5 lc rgb '#0050b0' title outline_key
