# Drawn by `cliphud bench shadows`: run `gnuplot shadows.gp` in this folder.
set terminal pngcairo size 1200,760 font 'Sans,11'
set output 'shadows.png'
set title "Sun shadows: error against time, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock, 640x360" noenhanced
set xlabel 'shadow passes + forward pass, ms (log scale)'
set ylabel 'mean error x100 vs ray-cast reference (log scale)'
set logscale xy
set grid
set key outside right top noenhanced
$filter1 << EOD
41.4962 0.7993
36.1523 0.6538
36.3684 0.5361
37.2296 0.5116
40.2187 0.5084
39.4111 0.4953
45.6815 0.4508
46.8256 0.4410
53.3268 0.4489
74.4292 0.4485
72.1900 0.4353
82.3403 0.4247
80.5664 0.4108
128.8749 0.4215
177.3839 0.4266
229.4095 0.4189
EOD
$filter3 << EOD
42.3842 1.1751
44.6267 0.8608
43.9652 0.6968
47.2156 0.6130
46.2526 0.7230
47.9810 0.5993
55.1337 0.4864
57.3554 0.4660
63.9002 0.5114
82.5210 0.4823
78.6614 0.4319
91.2760 0.4155
85.1173 0.3967
135.4166 0.4203
186.8494 0.4160
246.2125 0.4070
EOD
$filter5 << EOD
41.6194 1.5082
43.2241 1.0947
43.5262 0.8972
51.0845 0.7712
43.3577 0.9643
47.7815 0.7243
52.4817 0.5981
60.4232 0.5419
61.1340 0.6383
65.2183 0.5552
80.1286 0.4647
97.0475 0.4431
85.3105 0.4498
141.9836 0.4512
190.0453 0.4204
239.8033 0.4086
EOD
$front << EOD
36.1523 0.6538 "512/2/1"
36.3684 0.5361 "512/3/1"
37.2296 0.5116 "512/4/1"
39.4111 0.4953 "1024/2/1"
45.6815 0.4508 "1024/3/1"
46.8256 0.4410 "1024/4/1"
72.1900 0.4353 "2048/3/1"
78.6614 0.4319 "2048/3/3"
80.5664 0.4108 "4096/1/1"
85.1173 0.3967 "4096/1/3"
EOD
set label 1 'labels: map size/cascades/filter' at graph 0.02, graph 0.04 tc rgb 'grey30'
plot $filter1 using 1:2 with points pt 5 ps 1.4 title 'filter 1', \
     $filter3 using 1:2 with points pt 7 ps 1.4 title 'filter 3', \
     $filter5 using 1:2 with points pt 9 ps 1.4 title 'filter 5', \
     $front using 1:2 with linespoints lw 2 lc rgb 'black' pt 6 ps 2.2 title 'Pareto front', \
     $front using 1:2:3 with labels offset 0.8,0.8 left font ',8' notitle
