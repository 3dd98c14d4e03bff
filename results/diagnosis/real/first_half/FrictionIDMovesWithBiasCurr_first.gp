set terminal pngcairo size 1400,840 noenhanced font ',11'
set output 'FrictionIDMovesWithBiasCurr_first.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [0:199.98]
set multiplot layout 3,2 title 'FrictionIDMovesWithBiasCurr_first.csv: model lines under the measured points (left), residuals model - measured with mismatch windows shaded (right)'
unset object
set ylabel 'p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_first_p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_first_p_C.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_first_p_C.csv' using 1:($2*0.001) every 17 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 77.62, graph 0 to 96.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 44.94, graph 0 to 77.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 171.58, graph 0 to 199.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 162.28, graph 0 to 171.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 96.56, graph 0 to 162.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 24.66, graph 0 to 40.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 18.42, graph 0 to 23.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 43.68, graph 0 to 44.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 41.76, graph 0 to 43.34, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 14.56, graph 0 to 17.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 12.12, graph 0 to 14.08, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 40.9, graph 0 to 41.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 6.84, graph 0 to 7.14, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 9.4, graph 0 to 9.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 3.7, graph 0 to 4.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 5.3, graph 0 to 5.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 81.9, graph 0 to 97.66, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 18 rect from 59.8, graph 0 to 75.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 19 rect from 183.54, graph 0 to 199.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 20 rect from 0.58, graph 0 to 59.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 21 rect from 171.64, graph 0 to 183.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 22 rect from 141.06, graph 0 to 165.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 23 rect from 117.42, graph 0 to 140.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 24 rect from 165.42, graph 0 to 171.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 25 rect from 97.74, graph 0 to 116.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 26 rect from 75.94, graph 0 to 81.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 27 rect from 199.18, graph 0 to 199.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_first_p_C.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_first_p_C.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_first_p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_first_p_D.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_first_p_D.csv' using 1:($2*0.001) every 17 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 47.5, graph 0 to 80.36, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 171.44, graph 0 to 199.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 95.56, graph 0 to 159.9, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 80.42, graph 0 to 95.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 160, graph 0 to 171.4, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 40.64, graph 0 to 41.6, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 41.82, graph 0 to 42.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 46.08, graph 0 to 47.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 44.78, graph 0 to 45.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 43.74, graph 0 to 44.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 42.88, graph 0 to 43.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 40.08, graph 0 to 40.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 27.72, graph 0 to 28.1, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 13.32, graph 0 to 13.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 9.28, graph 0 to 9.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 50.78, graph 0 to 64.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 17 rect from 189.92, graph 0 to 199.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 18 rect from 161.84, graph 0 to 181.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 19 rect from 77.62, graph 0 to 104.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 20 rect from 104.86, graph 0 to 125.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 21 rect from 131.68, graph 0 to 133.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 22 rect from 67.08, graph 0 to 67.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 23 rect from 66.26, graph 0 to 67.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 24 rect from 65.68, graph 0 to 66.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 25 rect from 127.18, graph 0 to 131.46, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 26 rect from 149.08, graph 0 to 160.42, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 27 rect from 186, graph 0 to 189.46, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 28 rect from 189.48, graph 0 to 189.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 29 rect from 64.3, graph 0 to 65.66, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 30 rect from 67.64, graph 0 to 73.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 31 rect from 1.12, graph 0 to 47.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 32 rect from 47.84, graph 0 to 50.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 33 rect from 133.92, graph 0 to 141.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 34 rect from 181.42, graph 0 to 185.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 35 rect from 141.9, graph 0 to 148.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 36 rect from 77.3, graph 0 to 77.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 37 rect from 74.38, graph 0 to 76.46, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 38 rect from 125.52, graph 0 to 126.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 39 rect from 160.86, graph 0 to 161.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 40 rect from 148.4, graph 0 to 148.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_first_p_D.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_first_p_D.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set xlabel 't [s]'
set ylabel 'z [mm]'
plot 'traces/FrictionIDMovesWithBiasCurr_first_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/FrictionIDMovesWithBiasCurr_first_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', keyentry title '(no valve command recorded)'
set autoscale y
set ytics autofreq
unset multiplot
