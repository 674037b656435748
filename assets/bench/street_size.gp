# Frame time against the street's size, llvmpipe: `gnuplot street_size.gp` in this folder.
# Data: `cliphud bench frame --scene street_Lm.glb ... --sizes 1920x1080 --objects 0 --msaa 1
# --frames 6` (street_llvmpipe.csv) over streets from scripts/make_street --length L
# --buildings 0.4L --vehicles 2L --lamps L; columns: million triangles, frame ms, forward ms,
# shadow-cascades ms, main-thread CPU ms, length m.
set terminal pngcairo size 1000,620 font 'Sans,11'
set output 'street_size.png'
set title "Street size against frame time, 1920x1080, llvmpipe (2 vCPU AMD EPYC), glFinish clock" noenhanced
set xlabel 'million triangles in the scene (125 m to 2 km of street)'
set ylabel 'ms per frame'
set logscale x
set grid
set key left top
$d << EOD
0.388 6048.7 5322.6 175.4 245.8 125
0.774 7735.5 6898.6 272.2 380.9 250
1.546 7211.1 6358.4 362.2 532.6 500
3.091 9440.6 8203.1 687.2 1220.6 1000
6.180 9088.0 7507.7 1184.2 2001.2 2000
EOD
plot $d using 1:2 with linespoints lw 2 pt 7 title 'whole frame', \
     $d using 1:3 with linespoints lw 2 pt 5 title 'forward pass', \
     $d using 1:4 with linespoints lw 2 pt 9 title 'shadow-cascades pass', \
     $d using 1:5 with linespoints lw 2 pt 11 title 'main-thread CPU (llvmpipe runs vertex work there)', \
     $d using 1:2:(sprintf('%s m', stringcolumn(6))) with labels offset 0,1 notitle
