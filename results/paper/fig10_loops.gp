set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig10_loops.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 10: sine, a = 0.04 m, p_init 0.5 MPa, CTRL 300 N'
set xlabel 'z [mm]'
set ylabel 'F_e [N]'
set grid
set autoscale xfix
set key below
plot 'fig10_sine_v0.25.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 1 title 'v = 0.25 m/s, f = 0.995 Hz', \
     'fig10_sine_v0.50.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 2 title 'v = 0.50 m/s, f = 1.989 Hz'
