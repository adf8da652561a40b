# Thesis Fig. 5.20 for `turf simulate return`: the final true x of 500 runs
# under each condition, in 50 mm bins, from DIR/return-CONDITION-OBSERVE-500/final_x.csv.
# Run by `make experiments`:
#   gnuplot -e "dir='build/experiments'; observe='model'; out='build/figures'" tools/plots/return_histogram.gp
set datafile separator ","
set terminal pngcairo size 1000,520 font "DejaVu Sans,11" noenhanced
set output out."/return_histogram_".observe.".png"
set title "return to the own penalty line (x = 950): final x of 500 runs, observe ".observe." (cf. thesis Fig. 5.20)"
set xlabel "final true x [mm] (bins of 50 mm)"
set ylabel "runs"
set grid
set key top left
set xrange [-200:1450]
set yrange [0:*]
set style fill solid 0.5 noborder
set boxwidth 11
set arrow from 900, graph 0 to 900, graph 1 nohead dt 2
set arrow from 1000, graph 0 to 1000, graph 1 nohead dt 2
bin(x) = 50 * floor((x + 25) / 50)
file(c) = dir."/return-".c."-".observe."-500/final_x.csv"
plot file("dead-reckoning") skip 1 using (bin($2) - 18):(1) smooth frequency with boxes lc rgb "#7f7f7f" title "dead reckoning", \
     file("landmarks") skip 1 using (bin($2) - 6):(1) smooth frequency with boxes lc rgb "#2ca02c" title "landmarks", \
     file("lines") skip 1 using (bin($2) + 6):(1) smooth frequency with boxes lc rgb "#1f77b4" title "walls/lines", \
     file("both") skip 1 using (bin($2) + 18):(1) smooth frequency with boxes lc rgb "#d62728" title "both"
