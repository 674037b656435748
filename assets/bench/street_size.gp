# Frame time against the street's size, llvmpipe: `gnuplot street_size.gp` in this folder.
# Data: `cliphud bench frame --scene street_Lm.glb ... --sizes 1920x1080 --objects 0 --msaa 1
# --frames 5` over streets from scripts/make_street --length L --buildings 0.4L --vehicles 2L
# --lamps L, in one run: with levels of detail (street_llvmpipe.csv) and with every object at
# its finest level, --set render.lod=false (street_llvmpipe_finest_levels.csv). Columns:
# million triangles in the scene (finest levels); with levels: frame, forward, main-thread CPU
# ms, million triangles drawn; finest: frame, forward, main-thread CPU ms, million triangles
# drawn; length m.
set terminal pngcairo size 1000,640 font 'Sans,11'
set output 'street_size.png'
set title "Street size against frame time, 1920x1080, llvmpipe (2 vCPU), glFinish clock" noenhanced
set xlabel 'million triangles in the scene (125 m to 2 km of street)'
set ylabel 'ms per frame'
set y2label 'million triangles drawn'
set y2tics
set ytics nomirror
set logscale x
set grid
set key left top
set yrange [0:9500]
set y2range [0:9.5]
$d << EOD
0.388 3930.8 3410.4 187.3 0.177 3945.3 3466.7 143.2 0.336 125
0.774 4575.8 4105.1 70.8 0.211 4750.1 4269.0 157.4 0.719 250
1.546 5086.7 4605.4 81.0 0.269 5440.1 4910.6 255.7 1.488 500
3.091 5637.9 5151.9 88.6 0.351 6332.3 5733.5 462.2 3.032 1000
6.180 5988.3 5489.8 107.8 0.513 6790.5 6212.5 806.0 6.088 2000
EOD
plot $d using 1:2 with linespoints lw 2 pt 7 lc rgb '#6a3d9a' title 'whole frame', \
     $d using 1:6 with linespoints lw 1 dt 2 pt 6 lc rgb '#6a3d9a' title 'whole frame, finest levels only', \
     $d using 1:3 with linespoints lw 2 pt 5 lc rgb '#1b9e77' title 'forward pass', \
     $d using 1:4 with linespoints lw 2 pt 11 lc rgb '#d95f02' title 'main-thread CPU (llvmpipe shades vertices there)', \
     $d using 1:8 with linespoints lw 1 dt 2 pt 10 lc rgb '#d95f02' title 'main-thread CPU, finest levels only', \
     $d using 1:5 axes x1y2 with linespoints lw 2 pt 9 lc rgb '#e7298a' title 'triangles drawn (right axis)', \
     $d using 1:9 axes x1y2 with linespoints lw 1 dt 2 pt 8 lc rgb '#e7298a' title 'triangles drawn, finest levels only (right axis)', \
     $d using 1:2:(sprintf('%s m', stringcolumn(10))) with labels offset 0,1 notitle
