set terminal pngcairo size 1100,520 noenhanced font ',11'
set output 'replay.png'
set datafile separator ','
set datafile columnheaders
set grid
set key below
set multiplot layout 2,1 title 'FrictionIDMovesWithBiasCurr_second.csv replayed on results/diagnosis/real/first_half/calibrated.toml'
set xlabel 't [s]'
set ylabel 'p_C [kPa]'
plot 'traces/p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'model (RMSE 4.49 kPa)', 'traces/p_C.csv' using 1:($2*0.001) with points pt 7 ps 0.3 lc rgb '#d62728' title 'measured'
set xlabel 't [s]'
set ylabel 'p_D [kPa]'
plot 'traces/p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'model (RMSE 4.55 kPa)', 'traces/p_D.csv' using 1:($2*0.001) with points pt 7 ps 0.3 lc rgb '#d62728' title 'measured'
unset multiplot
