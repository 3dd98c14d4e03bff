set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig12_loops.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 12: triangle 0.25 m/s, a = 0.04 m, p_init 0.5 MPa'
set xlabel 'z [mm]'
set ylabel 'F_e [N]'
set grid
set autoscale xfix
set key below
plot 'fig12_ctrl100.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 1 title 'CTRL 100 N', \
     'fig12_ctrl200.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 2 title 'CTRL 200 N', \
     'fig12_ctrl300.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 3 title 'CTRL 300 N', \
     'fig12_ctrl400.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 4 title 'CTRL 400 N', \
     'fig12_ctrl500.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 5 title 'CTRL 500 N'
