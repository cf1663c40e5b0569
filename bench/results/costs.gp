# overcast-bench --costs: GPU ms per frame against resolution and coverage (costs.csv).
set datafile separator ','
set grid
set key top left
set terminal pngcairo size 1400,500 font ',9'
set output 'bench/results/costs.png'
set multiplot layout 1,2
set logscale xy
set xlabel 'pixels'
set ylabel 'GPU ms per frame'
set title 'resolution (cumulus, noon)'
plot for [m in 'every-pixel quarter-res interleave=2 balanced'] 'bench/results/costs.csv' using (strcol(1) eq 'resolution' && strcol(2) eq m ? $4 : 1/0):7 with linespoints title m
unset logscale x
set xlabel 'coverage'
set title 'coverage, 320x180'
plot for [m in 'every-pixel quarter-res interleave=2 balanced'] 'bench/results/costs.csv' using (strcol(1) eq 'coverage' && strcol(2) eq m ? $4 : 1/0):7 with linespoints title m
unset multiplot
