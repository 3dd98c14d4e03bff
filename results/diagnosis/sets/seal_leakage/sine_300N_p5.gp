set terminal pngcairo size 1400,1620 noenhanced font ',11'
set output 'sine_300N_p5.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [0:1.1500000000000001]
set multiplot layout 6,2 title 'sine_300N_p5.csv: model lines under the measured points (left), residuals model - measured with mismatch windows shaded (right)'
unset object
set ylabel 'F [N]'
plot 'traces/sine_300N_p5_F.csv' using 1:($3*1) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/sine_300N_p5_F.csv' using 1:($5*1) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/sine_300N_p5_F.csv' using 1:($2*1) every 2 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 0.839, graph 0 to 1.1500000000000001, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 0, graph 0 to 0.834, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set ylabel 'residual F [N]'
plot 'traces/sine_300N_p5_F.csv' using 1:($6*1) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/sine_300N_p5_F.csv' using 1:($7*1) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_C [kPa]'
plot 'traces/sine_300N_p5_p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/sine_300N_p5_p_C.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/sine_300N_p5_p_C.csv' using 1:($2*0.001) every 2 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 0.034, graph 0 to 0.833, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 0.841, graph 0 to 1.1500000000000001, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set ylabel 'residual p_C [kPa]'
plot 'traces/sine_300N_p5_p_C.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/sine_300N_p5_p_C.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_D [kPa]'
plot 'traces/sine_300N_p5_p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/sine_300N_p5_p_D.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/sine_300N_p5_p_D.csv' using 1:($2*0.001) every 2 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 0.839, graph 0 to 1.1500000000000001, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 0.014, graph 0 to 0.835, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set ylabel 'residual p_D [kPa]'
plot 'traces/sine_300N_p5_p_D.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/sine_300N_p5_p_D.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'T_C [K]'
plot 'traces/sine_300N_p5_T_C.csv' using 1:($3*1) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/sine_300N_p5_T_C.csv' using 1:($5*1) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/sine_300N_p5_T_C.csv' using 1:($2*1) with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 0, graph 0 to 0.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 0.76, graph 0 to 1.1500000000000001, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set ylabel 'residual T_C [K]'
plot 'traces/sine_300N_p5_T_C.csv' using 1:($6*1) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/sine_300N_p5_T_C.csv' using 1:($7*1) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'T_D [K]'
plot 'traces/sine_300N_p5_T_D.csv' using 1:($3*1) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/sine_300N_p5_T_D.csv' using 1:($5*1) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/sine_300N_p5_T_D.csv' using 1:($2*1) with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 0.28, graph 0 to 1.1500000000000001, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 0, graph 0 to 0.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set ylabel 'residual T_D [K]'
plot 'traces/sine_300N_p5_T_D.csv' using 1:($6*1) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/sine_300N_p5_T_D.csv' using 1:($7*1) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set xlabel 't [s]'
set ylabel 'z [mm]'
plot 'traces/sine_300N_p5_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/sine_300N_p5_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', 'traces/sine_300N_p5_valve.csv' using 1:2 with steps lw 1.2 lc rgb '#000000' title 'recorded valve command'
set autoscale y
set ytics autofreq
unset multiplot
