# Drawn by `cliphud bench frame`: run `gnuplot frame.gp` in this folder.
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
0 0.00000 3679.20789
1 0.00000 4635.04169
2 0.00000 6044.39924
3 0.00000 6414.19284
4 0.00000 6419.54453
EOD
$p1 << EOD
0 3679.20789 3865.05507
1 4635.04169 4829.12189
2 6044.39924 6279.19522
3 6414.19284 6604.39906
4 6419.54453 6605.51907
EOD
$p2 << EOD
0 3865.05507 4001.40962
1 4829.12189 4944.16409
2 6279.19522 6420.78306
3 6604.39906 6749.84148
4 6605.51907 6740.58986
EOD
$p3 << EOD
0 4001.40962 4112.62271
1 4944.16409 5058.08394
2 6420.78306 6544.91717
3 6749.84148 6857.84645
4 6740.58986 6847.71839
EOD
$p4 << EOD
0 4112.62271 4172.89071
1 5058.08394 5127.30340
2 6544.91717 6624.37634
3 6857.84645 6922.29820
4 6847.71839 6906.81974
EOD
$p5 << EOD
0 4172.89071 4227.09269
1 5127.30340 5183.14443
2 6624.37634 6699.49479
3 6922.29820 6981.95723
4 6906.81974 6964.21630
EOD
$p6 << EOD
0 4227.09269 4240.04711
1 5183.14443 5197.82478
2 6699.49479 6715.52492
3 6981.95723 6995.43455
4 6964.21630 6977.02510
EOD
$p7 << EOD
0 4240.04711 4242.81711
1 5197.82478 5201.46419
2 6715.52492 6724.40099
3 6995.43455 7006.08518
4 6977.02510 6993.35701
EOD
plot $p0 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'forward', \
     $p1 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-resolve', \
     $p2 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'shadow-cascades', \
     $p3 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-trace', \
     $p4 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-composite', \
     $p5 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'hiz-build', \
     $p6 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'tonemap', \
     $p7 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'other passes'
