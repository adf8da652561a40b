# Exp. 2 of the thesis (sec. 5.3.1, touch line 1 at zeta = 0, 100..1500 mm)
# from the CSV files of `turf lines-experiment exp2 --csv FILE`, with the
# thesis's noise regressions (4.3.12)-(4.3.13) beside our measured sd.
# Run by `make accuracy`:
#   gnuplot -e "dir='build/accuracy'; out='build/figures'" tools/plots/accuracy_exp2.gp
# Columns: 1 distance_mm, 7 lambda_error_mean, 8 lambda_sd, 12 zeta_error_mean,
# 13 zeta_sd, 20 nearest_lambda_error_sd, 22 nearest_zeta_error_sd.
set datafile separator ","
set datafile missing "-"
set terminal pngcairo size 1400,560 font "DejaVu Sans,11" noenhanced
set grid
set key top left
set xlabel "distance to touch line 1 [mm]"
set xrange [0:1600]
noisy = dir."/exp2-corpus-default.csv"
clean = dir."/exp2-corpus-clean-default.csv"
thesis_rules = dir."/exp2-corpus-thesis.csv"
sigma_lambda(l) = 0.0002*l**2 - 0.0869*l + 19.695
sigma_zeta(l) = 0.0000007*l**2 + 0.0007*l + 3.3993

set output out."/accuracy_exp2.png"
set multiplot layout 1,2 title "Exp. 2: touch line at zeta = 0 (42 views per distance; default rules unless noted)"

set title "lambda"
set ylabel "lambda [mm]"
set yrange [-100:400]
set samples 200
plot sigma_lambda(x) with lines lw 2 lc rgb "black" title "thesis sigma_lambda (4.3.12)", \
     noisy skip 1 using 1:8 with linespoints lw 2 pt 7 lc rgb "#d62728" title "sd, thesis-like noise", \
     noisy skip 1 using 1:20 with lines lw 1 dt 2 lc rgb "#d62728" title "sd, noise, no match threshold", \
     thesis_rules skip 1 using 1:8 with lines lw 1 dt 3 lc rgb "#ff7f0e" title "sd, noise, thesis rules", \
     clean skip 1 using 1:8 with linespoints lw 2 pt 5 lc rgb "#1f77b4" title "sd, clean", \
     noisy skip 1 using 1:7 with points pt 9 ps 1.5 lc rgb "#d62728" title "mean error, noise", \
     clean skip 1 using 1:7 with points pt 11 ps 1.5 lc rgb "#1f77b4" title "mean error, clean", \
     0 with lines lc rgb "gray40" notitle

set title "zeta"
set ylabel "zeta [deg]"
set yrange [-4:16]
plot sigma_zeta(x) with lines lw 2 lc rgb "black" title "thesis sigma_zeta (4.3.13)", \
     noisy skip 1 using 1:13 with linespoints lw 2 pt 7 lc rgb "#d62728" title "sd, thesis-like noise", \
     noisy skip 1 using 1:22 with lines lw 1 dt 2 lc rgb "#d62728" title "sd, noise, no match threshold", \
     thesis_rules skip 1 using 1:13 with lines lw 1 dt 3 lc rgb "#ff7f0e" title "sd, noise, thesis rules", \
     clean skip 1 using 1:13 with linespoints lw 2 pt 5 lc rgb "#1f77b4" title "sd, clean", \
     noisy skip 1 using 1:12 with points pt 9 ps 1.5 lc rgb "#d62728" title "mean error, noise", \
     clean skip 1 using 1:12 with points pt 11 ps 1.5 lc rgb "#1f77b4" title "mean error, clean", \
     0 with lines lc rgb "gray40" notitle
unset multiplot
