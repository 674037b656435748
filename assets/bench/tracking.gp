# Drawn by `cliphud bench tracking`: run `gnuplot tracking.gp` in this folder.
set terminal pngcairo size 1200,520 font 'Sans,11'
set output 'tracking.png'
set multiplot layout 1,2 title "Timed feed at 60 fps, positions only, maxExtrapolation 1 s (jitter, 2 % loss)" noenhanced
set grid
set key right top noenhanced
set logscale y
set xlabel 'tracking.delay, s'
$r10 << EOD
0.000 0.17225 0.07068 38.287
0.025 0.13229 0.41430 35.826
0.050 0.09497 0.80751 33.400
0.100 0.03318 1.59828 26.918
0.150 0.01039 2.38916 26.813
0.200 0.01422 3.17991 26.694
EOD
$r20 << EOD
0.000 0.07333 0.03746 17.344
0.025 0.04014 0.41204 16.227
0.050 0.01132 0.80750 14.365
0.100 0.00290 1.59814 14.274
0.150 0.00290 2.38887 14.253
0.200 0.00290 3.17952 14.263
EOD
$r50 << EOD
0.000 0.02332 0.01955 10.555
0.025 0.00264 0.41143 7.361
0.050 0.00065 0.80683 5.775
0.100 0.00056 1.59762 5.767
0.150 0.00055 2.38835 5.754
0.200 0.00056 3.17901 5.801
EOD
$r100 << EOD
0.000 0.01079 0.01634 7.924
0.025 0.00030 0.41134 5.335
0.050 0.00018 0.80672 5.348
0.100 0.00017 1.59750 5.331
0.150 0.00017 2.38823 5.328
0.200 0.00017 3.17889 5.329
EOD
set ylabel 'p99 error at the shown time, m (log)'
set title 'interpolation / extrapolation error'
plot $r10 using 1:2 with linespoints lw 2 pt 7 title '10 Hz', \
     $r20 using 1:2 with linespoints lw 2 pt 7 title '20 Hz', \
     $r50 using 1:2 with linespoints lw 2 pt 7 title '50 Hz', \
     $r100 using 1:2 with linespoints lw 2 pt 7 title '100 Hz'
set ylabel 'p99 acceleration of the shown marker, m/s^2 (log)'
set title 'smoothness'
plot $r10 using 1:4 with linespoints lw 2 pt 7 title '10 Hz', \
     $r20 using 1:4 with linespoints lw 2 pt 7 title '20 Hz', \
     $r50 using 1:4 with linespoints lw 2 pt 7 title '50 Hz', \
     $r100 using 1:4 with linespoints lw 2 pt 7 title '100 Hz'
unset multiplot
