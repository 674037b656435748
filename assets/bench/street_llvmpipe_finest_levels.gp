# Drawn by `cliphud bench frame`: run `gnuplot street_llvmpipe_finest_levels.gp` in this folder.
set terminal pngcairo size 1300,330 font 'Sans,10'
set output 'street_llvmpipe_finest_levels.png'
set title "Where the frame's time goes, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock" noenhanced
set xlabel 'ms per frame (the seven passes that take the most, then the rest)'
set key outside right top noenhanced
set grid x
set xrange [0:*]
set yrange [4.6:-0.6]
set style fill solid 0.85 border -1
set ytics ("street_125m 1920x1080, 0 objects, msaa 1" 0, "street_250m 1920x1080, 0 objects, msaa 1" 1, "street_500m 1920x1080, 0 objects, msaa 1" 2, "street_1000m 1920x1080, 0 objects, msaa 1" 3, "street_2000m 1920x1080, 0 objects, msaa 1" 4) noenhanced font ',8'
$p0 << EOD
0 0.00000 3466.65722
1 0.00000 4268.99899
2 0.00000 4910.59256
3 0.00000 5733.48944
4 0.00000 6212.53323
EOD
$p1 << EOD
0 3466.65722 3671.85327
1 4268.99899 4477.54757
2 4910.59256 5128.39098
3 5733.48944 6028.87641
4 6212.53323 6433.10504
EOD
$p2 << EOD
0 3671.85327 3762.86077
1 4477.54757 4579.84739
2 5128.39098 5243.95783
3 6028.87641 6151.22848
4 6433.10504 6567.57433
EOD
$p3 << EOD
0 3762.86077 3860.27634
1 4579.84739 4677.87872
2 5243.95783 5349.61989
3 6151.22848 6258.35162
4 6567.57433 6673.50806
EOD
$p4 << EOD
0 3860.27634 3919.12172
1 4677.87872 4735.14322
2 5349.61989 5411.03762
3 6258.35162 6319.02271
4 6673.50806 6738.77762
EOD
$p5 << EOD
0 3919.12172 3930.96607
1 4735.14322 4746.99924
2 5411.03762 5422.99211
3 6319.02271 6332.16592
4 6738.77762 6750.44686
EOD
$p6 << EOD
0 3930.96607 3933.95089
1 4746.99924 4749.69826
2 5422.99211 5427.35190
3 6332.16592 6340.10336
4 6750.44686 6764.41468
EOD
$p7 << EOD
0 3933.95089 3934.79229
1 4749.69826 4750.64903
2 5427.35190 5428.62891
3 6340.10336 6341.78762
4 6764.41468 6765.99488
EOD
plot $p0 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'forward', \
     $p1 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-composite', \
     $p2 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'shadow-cascades', \
     $p3 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'ssr-trace', \
     $p4 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'hiz-build', \
     $p5 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'tonemap', \
     $p6 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'light-cull', \
     $p7 using (($2+$3)/2):1:2:3:($1-0.36):($1+0.36) with boxxyerror title 'other passes'
