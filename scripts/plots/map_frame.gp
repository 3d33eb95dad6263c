# A north-up map's scale bar and north arrow, loaded by deposit.gp and
# probability.gp (the maps of lsph-post and lsph-ensemble), which set:
#   scale_m, scale_x, scale_y, scale_label   the scale bar: length (m),
#            left end (CRS coordinates), its label
#   north_text, north_note     what the north arrow points to, and where
#            true north lies from it
# It uses objects 1-2, arrows 1-4 and labels 3-5 and 7.
# the scale bar: a black bar over a white one, its length written above
set object 1 rectangle from scale_x - 0.06 * scale_m, scale_y - 0.08 * scale_m \
  to scale_x + 1.06 * scale_m, scale_y + 0.28 * scale_m front \
  fillcolor rgb 'white' fillstyle solid 0.8 noborder
set arrow 1 from scale_x, scale_y to scale_x + scale_m, scale_y nohead lw 4 lc rgb 'black' front
set arrow 2 from scale_x, scale_y to scale_x, scale_y + 0.06 * scale_m nohead lw 2 front
set arrow 3 from scale_x + scale_m, scale_y to scale_x + scale_m, scale_y + 0.06 * scale_m nohead lw 2 front
set label 3 scale_label at scale_x + 0.5 * scale_m, scale_y + 0.16 * scale_m center front font ',11'
# the north arrow (the map is north-up on the CRS's grid)
set object 2 rectangle from graph 0.015, graph 0.765 to graph 0.115, graph 0.97 front \
  fillcolor rgb 'white' fillstyle solid 0.8 noborder
set arrow 4 from graph 0.065, graph 0.82 to graph 0.065, graph 0.92 head filled size \
  screen 0.015, 25 lw 3 lc rgb 'black' front
set label 4 'N' at graph 0.065, graph 0.945 center front font ',14'
set label 5 north_text at graph 0.065, graph 0.805 center front font ',8'
set label 7 north_note at graph 0.065, graph 0.78 center front font ',8'
