# Drawn by `cliphud bench ibl`: run `gnuplot ibl.gp` in this folder.
set terminal pngcairo size 1200,760 font 'Sans,11'
set output 'ibl.png'
set title "IBL prefilter: specular error against time, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock" noenhanced
set xlabel 'prefilter time, ms (log scale)'
set ylabel 'specular log RMSE x100 vs Monte Carlo reference (log scale)'
set logscale xy
set grid
set key outside right top noenhanced
$all0 << EOD
70.7559 95.5922
94.5216 81.3950
117.1437 65.3528
140.8947 48.9713
232.5272 36.4509
448.3360 25.4443
679.0335 20.2250
61.8147 51.1508
326.5233 47.4257
1184.1723 22.4209
72.4302 66.8024
86.1962 53.2372
113.1668 50.6811
155.7707 50.7199
278.2379 48.9713
422.0538 25.4443
EOD
$front0 << EOD
61.8147 51.1508 "64/64/6"
113.1668 50.6811 "64/128/5"
140.8947 48.9713 "64/128/6"
232.5272 36.4509 "128/128/6"
422.0538 25.4443 "256/128/6"
679.0335 20.2250 "512/128/6"
EOD
$all1 << EOD
17.7071 12.0627
21.5657 9.1929
29.5213 6.0885
71.3881 3.5859
116.5113 2.3160
276.1316 1.5968
618.2569 1.1733
20.0082 3.9109
280.1480 3.5194
1121.2692 1.5198
14.9145 6.3625
58.9285 3.9985
74.4656 3.7262
66.8913 4.4110
162.8419 3.5859
362.9162 1.5968
EOD
$front1 << EOD
14.9145 6.3625 "32/64/6"
20.0082 3.9109 "64/64/6"
71.3881 3.5859 "64/128/6"
116.5113 2.3160 "128/128/6"
276.1316 1.5968 "256/128/6"
618.2569 1.1733 "512/128/6"
EOD
set label 1 'labels: samples/face/mips' at graph 0.02, graph 0.04 tc rgb 'grey30'
plot $all0 using 1:2 with points pt 5 ps 1.4 title 'sun', \
     $front0 using 1:2 with linespoints lw 2 dt 1 lc rgb 'black' pt 6 ps 2.2 title 'sun Pareto front', \
     $front0 using 1:2:3 with labels offset 0.8,0.8 left font ',8' notitle, \
     $all1 using 1:2 with points pt 7 ps 1.4 title 'sky', \
     $front1 using 1:2 with linespoints lw 2 dt 2 lc rgb 'black' pt 6 ps 2.2 title 'sky Pareto front', \
     $front1 using 1:2:3 with labels offset 0.8,0.8 left font ',8' notitle
