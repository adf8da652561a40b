# The thesis's robot-distance experiment (sec. 5.3.2, Fig. 5.9: mean and sd
# of the measured distance against the true one) from the CSV files of
# `turf robots-experiment --csv FILE`, both foot rules, both corpora.
# Run by `make accuracy`:
#   gnuplot -e "dir='build/accuracy'; out='build/figures'" tools/plots/accuracy_robots.gp
# Columns: 1 distance_mm, 9 truth_mean (|contact_robot_mm| of the views with
# the robot found), 10 measured_mean, 11 measured_sd, 12 error_mean, 13 error_sd.
set datafile separator ","
set datafile missing "-"
set terminal pngcairo size 1400,560 font "DejaVu Sans,11" noenhanced
set grid
set key top left
set xlabel "true distance |contact_robot_mm| [mm]"
set xrange [0:1100]
noisy_pixel = dir."/robots-corpus-pixel.csv"
noisy_edge = dir."/robots-corpus-edge.csv"
clean_pixel = dir."/robots-corpus-clean-pixel.csv"
clean_edge = dir."/robots-corpus-clean-edge.csv"

set output out."/accuracy_robots.png"
set multiplot layout 1,2 title "Robot distance (robot_ahead, 42 views per distance; views where the robot was found; bars: sd)"

set title "measured distance: mean and sd (thesis Fig. 5.9)"
set ylabel "measured distance [mm]"
set yrange [0:1200]
set samples 200
# Each series shifted a little along x so that its bars do not hide the others'.
plot x with lines lw 1 lc rgb "black" title "measured = true", \
     [100:1100] 1.1*x with lines lw 1 dt 2 lc rgb "gray40" title "+-10%", \
     [100:1100] 0.9*x with lines lw 1 dt 2 lc rgb "gray40" notitle, \
     noisy_pixel skip 1 using ($9-15):10:11 with yerrorlines lw 2 pt 7 lc rgb "#d62728" title "pixel rule (thesis), thesis-like noise", \
     noisy_edge skip 1 using ($9-5):10:11 with yerrorlines lw 2 pt 5 lc rgb "#1f77b4" title "edge rule, thesis-like noise", \
     clean_pixel skip 1 using ($9+5):10:11 with yerrorlines lw 1 dt 3 pt 6 lc rgb "#d62728" title "pixel rule, clean", \
     clean_edge skip 1 using ($9+15):10:11 with yerrorlines lw 1 dt 3 pt 4 lc rgb "#1f77b4" title "edge rule, clean"

set title "error: measured - true"
set ylabel "error [mm]"
set yrange [-150:300]
set key top right
plot 0 with lines lc rgb "black" notitle, \
     [100:1100] 0.1*x with lines lw 1 dt 2 lc rgb "gray40" title "+-10%", \
     [100:1100] -0.1*x with lines lw 1 dt 2 lc rgb "gray40" notitle, \
     noisy_pixel skip 1 using 9:13 with linespoints lw 2 pt 7 lc rgb "#d62728" title "sd, pixel rule, noise", \
     noisy_edge skip 1 using 9:13 with linespoints lw 2 pt 5 lc rgb "#1f77b4" title "sd, edge rule, noise", \
     clean_pixel skip 1 using 9:13 with linespoints lw 1 dt 3 pt 6 lc rgb "#d62728" title "sd, pixel rule, clean", \
     clean_edge skip 1 using 9:13 with linespoints lw 1 dt 3 pt 4 lc rgb "#1f77b4" title "sd, edge rule, clean", \
     noisy_pixel skip 1 using 9:12 with points pt 9 ps 1.5 lc rgb "#d62728" title "mean, pixel rule, noise", \
     noisy_edge skip 1 using 9:12 with points pt 11 ps 1.5 lc rgb "#1f77b4" title "mean, edge rule, noise", \
     clean_pixel skip 1 using 9:12 with points pt 8 ps 1.5 lc rgb "#d62728" title "mean, pixel rule, clean", \
     clean_edge skip 1 using 9:12 with points pt 10 ps 1.5 lc rgb "#1f77b4" title "mean, edge rule, clean"
unset multiplot
