# Drawn by `cliphud bench frame`: run `gnuplot street_llvmpipe.gp` in this folder.
set terminal pngcairo size 1300,330 font 'Sans,10'
set output 'street_llvmpipe.png'
set title "Where the frame's time goes, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock" noenhanced
set xlabel 'ms per frame (the seven passes that take the most, then the rest)'
set key outside right top noenhanced
set grid x
set xrange [0:*]
set yrange [4.6:-0.6]
set style fill solid 0.85 border -1
set ytics ("street_125m 1920x1080, 0 objects, msaa 1" 0, "street_250m 1920x1080, 0 objects, msaa 1" 1, "street_500m 1920x1080, 0 objects, msaa 1" 2, "street_1000m 1920x1080, 0 objects, msaa 1" 3, "street_2000m 1920x1080, 0 objects, msaa 1" 4) noenhanced font ',8'
$p0 << EOD
0 0.00000 3410.42760
1 0.00000 4105.06570
2 0.00000 4605.39351
3 0.00000 5151.91094
4 0.00000 5489.75854
EOD
$p1 << EOD
0 3410.42760 3617.92322
1 4105.06570 4316.72884
2 4605.39351 4820.12519
3 5151.91094 5368.60157
4 5489.75854 5710.70519
EOD
$p2 << EOD
0 3617.92322 3714.02632
1 4316.72884 4416.11694
2 4820.12519 4923.08453
3 5368.60157 5470.35294
4 5710.70519 5815.62058
EOD
$p3 << EOD
0 3714.02632 3814.16558
1 4416.11694 4497.80103
2 4923.08453 5007.74501
3 5470.35294 5557.02311
4 5815.62058 5901.05824
EOD
$p4 << EOD
0 3814.16558 3871.56534
1 4497.80103 4555.07012
2 5007.74501 5066.53184
3 5557.02311 5619.77750
4 5901.05824 5958.15877
EOD
$p5 << EOD
0 3871.56534 3883.46293
1 4555.07012 4569.09300
2 5066.53184 5080.27968
3 5619.77750 5631.42061
4 5958.15877 5970.10978
EOD
$p6 << EOD
0 3883.46293 3885.27290
1 4569.09300 4571.76461
2 5080.27968 5084.52879
3 5631.42061 5640.18084
4 5970.10978 5983.95785
EOD
$p7 << EOD
0 3885.27290 3886.14607
1 4571.76461 4572.80521
2 5084.52879 5085.48975
3 5640.18084 5641.19217
4 5983.95785 5984.87780
EOD
plot $p0 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'forward', \
     $p1 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-composite', \
     $p2 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-trace', \
     $p3 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'shadow-cascades', \
     $p4 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'hiz-build', \
     $p5 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'tonemap', \
     $p6 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'light-cull', \
     $p7 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'other passes'
