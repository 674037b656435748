# Frame time against the street's size, llvmpipe: `gnuplot street_size.gp` in this folder.
# Data: `cliphud bench frame --scene street_Lm.glb ... --sizes 1920x1080 --objects 0 --msaa 1
# --frames 6` over streets from scripts/make_street --length L --buildings 0.4L --vehicles 2L
# --lamps L, with per-instance culling (street_llvmpipe.csv) and before it
# (street_llvmpipe_before_instance_culling.csv). Columns: million triangles; with culling:
# frame, forward, shadow-cascades, main-thread CPU ms; before: frame, shadow-cascades,
# main-thread CPU ms; length m.
set terminal pngcairo size 1000,640 font 'Sans,11'
set output 'street_size.png'
set title "Street size against frame time, 1920x1080, llvmpipe (2 vCPU AMD EPYC), glFinish clock" noenhanced
set xlabel 'million triangles in the scene (125 m to 2 km of street)'
set ylabel 'ms per frame'
set logscale x
set grid
set key left top
$d << EOD
0.388 4238.0 3679.2 136.4 228.0 6048.7 175.4 245.8 125
0.774 5210.2 4635.0 115.0 171.6 7735.5 272.2 380.9 250
1.546 6722.9 6044.4 141.6 321.3 7211.1 362.2 532.6 500
3.091 6994.4 6414.2 145.4 528.6 9440.6 687.2 1220.6 1000
6.180 7001.4 6419.5 135.1 767.8 9088.0 1184.2 2001.2 2000
EOD
plot $d using 1:2 with linespoints lw 2 pt 7 lc rgb '#6a3d9a' title 'whole frame', \
     $d using 1:6 with linespoints lw 1 dt 2 pt 6 lc rgb '#6a3d9a' title 'whole frame, before per-instance culling', \
     $d using 1:3 with linespoints lw 2 pt 5 lc rgb '#1b9e77' title 'forward pass', \
     $d using 1:4 with linespoints lw 2 pt 9 lc rgb '#e7298a' title 'shadow-cascades pass', \
     $d using 1:7 with linespoints lw 1 dt 2 pt 8 lc rgb '#e7298a' title 'shadow-cascades, before', \
     $d using 1:5 with linespoints lw 2 pt 11 lc rgb '#d95f02' title 'main-thread CPU (llvmpipe runs vertex work there)', \
     $d using 1:8 with linespoints lw 1 dt 2 pt 10 lc rgb '#d95f02' title 'main-thread CPU, before', \
     $d using 1:2:(sprintf('%s m', stringcolumn(9))) with labels offset 0,1 notitle
