set terminal pngcairo size 1100,1020 noenhanced font ',11'
set output 'replay.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [200:400]
set multiplot layout 4,1 title 'FrictionIDMovesWithBiasCurr_second.csv replayed on results/diagnosis/real/first_half/calibrated.toml'
set ylabel 'p_C [kPa]'
plot 'traces/p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'model (RMSE 3.621 kPa)', 'traces/p_C.csv' using 1:($2*0.001) every 17 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set ylabel 'p_D [kPa]'
plot 'traces/p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'model (RMSE 3.015 kPa)', 'traces/p_D.csv' using 1:($2*0.001) every 17 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
unset xlabel
set ylabel 'z [mm]'
plot 'traces/replay_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/replay_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', keyentry title '(no valve command recorded)'
set autoscale y
set ytics autofreq
unset multiplot
