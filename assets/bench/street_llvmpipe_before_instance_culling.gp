# Drawn by `cliphud bench frame`: run `gnuplot frame.gp` in this folder.
set terminal pngcairo size 1300,330 font 'Sans,10'
set output 'street_llvmpipe_before_instance_culling.png'
set title "Where the frame's time goes, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock" noenhanced
set xlabel 'ms per frame (the seven passes that take the most, then the rest)'
set key outside right top noenhanced
set grid x
set xrange [0:*]
set yrange [4.6:-0.6]
set style fill solid 0.85 border -1
set ytics ("street_125m 1920x1080, 0 objects, msaa 1" 0, "street_250m 1920x1080, 0 objects, msaa 1" 1, "street_500m 1920x1080, 0 objects, msaa 1" 2, "street_1000m 1920x1080, 0 objects, msaa 1" 3, "street_2000m 1920x1080, 0 objects, msaa 1" 4) noenhanced font ',8'
$p0 << EOD
0 0.00000 5322.55546
1 0.00000 6898.55128
2 0.00000 6358.40122
3 0.00000 8203.09280
4 0.00000 7507.71048
EOD
$p1 << EOD
0 5322.55546 5497.91539
1 6898.55128 7170.78542
2 6358.40122 6720.61005
3 8203.09280 8890.30188
4 7507.71048 8691.95195
EOD
$p2 << EOD
0 5497.91539 5735.10969
1 7170.78542 7408.42136
2 6720.61005 6914.19303
3 8890.30188 9127.97027
4 8691.95195 8911.57729
EOD
$p3 << EOD
0 5735.10969 5861.88638
1 7408.42136 7530.43610
2 6914.19303 7030.95045
3 9127.97027 9253.36645
4 8911.57729 9041.95438
EOD
$p4 << EOD
0 5861.88638 5948.08955
1 7530.43610 7615.77234
2 7030.95045 7116.53475
3 9253.36645 9331.18791
4 9041.95438 9111.92913
EOD
$p5 << EOD
0 5948.08955 6028.22160
1 7615.77234 7696.23780
2 7116.53475 7192.28105
3 9331.18791 9407.50629
4 9111.92913 9197.32668
EOD
$p6 << EOD
0 6028.22160 6045.51180
1 7696.23780 7715.78333
2 7192.28105 7209.35298
3 9407.50629 9423.94605
4 9197.32668 9214.19338
EOD
$p7 << EOD
0 6045.51180 6049.22774
1 7715.78333 7720.94742
2 7209.35298 7217.06147
3 9423.94605 9436.81267
4 9214.19338 9237.30681
EOD
plot $p0 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'forward', \
     $p1 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'shadow-cascades', \
     $p2 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-resolve', \
     $p3 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-trace', \
     $p4 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'hiz-build', \
     $p5 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-composite', \
     $p6 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'tonemap', \
     $p7 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'other passes'
