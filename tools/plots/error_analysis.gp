# The thesis's error analysis (sec. 5.2, Fig. 5.1-5.3), redrawn from the CSV
# files of `turf error-analysis --out-dir DIR`. Run by `make plots`:
#   gnuplot -e "dir='build/plots'; out='build/figures'" tools/plots/error_analysis.gp
set datafile separator ","
set terminal pngcairo size 900,560 font "DejaVu Sans,11"
set grid
set key top left
set xlabel "distance of the point seen at the image centre [mm]"
set ylabel "|error of y_r| [mm]"
set xrange [0:3000]

set output out."/fig5_1_pixel.png"
set title "Fig. 5.1: one pixel lower at the image centre (p = r = 0, legs 80/75/125 mm)"
set yrange [0:600]
plot dir."/fig5_1_pinhole.csv" index 0 using 2:3 with lines lw 2 title "pinhole model (default)", \
     dir."/fig5_1_thesis.csv" index 0 using 2:3 with lines lw 2 title "model as printed", \
     0.1*x with lines dt 2 lc rgb "gray40" title "10% of the distance"

# At the image centre u = v = 0: the camera model plays no part.
do for [fig in "5_2 5_3"] {
  set output out."/fig".fig."_legs.png"
  if (fig eq "5_2") {
    set title "Fig. 5.2: right front leg dh lower, left rear leg dh higher than the table (image centre)"
  } else {
    set title "Fig. 5.3: both front legs dh lower than the table (image centre)"
  }
  set yrange [0:800]
  plot for [i=0:3] dir."/fig".fig.".csv" index i using 2:3 with lines lw 2 \
         title sprintf("dh = %s mm", word("1 2 3 5", i+1)), \
       0.1*x with lines dt 2 lc rgb "gray40" title "10% of the distance"
}
