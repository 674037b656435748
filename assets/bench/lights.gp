# Drawn by `cliphud bench lights`: run `gnuplot lights.gp` in this folder.
set terminal pngcairo size 1000,640 font 'Sans,11'
set output 'lights.png'
set title "Frame time against lamps, llvmpipe (LLVM 15.0.6, 256 bits), glfinish-steady-clock, 640x360" noenhanced
set xlabel 'lamps along the road (log scale)'
set ylabel 'frame time, ms (log scale)'
set logscale xy
set grid
set key left top noenhanced
$clustered << EOD
16 75.8735 0.7041
256 83.1795 2.6987
1024 53.7390 1.9902
4096 45.5906 1.4493
EOD
$plain << EOD
16 132.5800 0.0010
256 973.5575 0.0010
1024 4539.1198 0.0010
4096 21358.6975 0.0010
EOD
plot $clustered using 1:2 with linespoints lw 2 pt 7 title 'clustered (light-cull + forward + rest)', \
     $plain using 1:2 with linespoints lw 2 pt 5 title 'plain loop over every light', \
     $clustered using 1:3 with linespoints lw 1 dt 2 pt 6 title 'light-cull pass alone'
