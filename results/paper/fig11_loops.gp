set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig11_loops.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 11: triangle 0.25 m/s, a = 0.04 m, p_init 0.3 MPa'
set xlabel 'z [mm]'
set ylabel 'F_e [N]'
set grid
set autoscale xfix
set key below
plot 'fig11_ctrl100.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 1 title 'CTRL 100 N', \
     'fig11_ctrl200.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 2 title 'CTRL 200 N', \
     'fig11_ctrl300.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 3 title 'CTRL 300 N', \
     'fig11_ctrl400.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 4 title 'CTRL 400 N', \
     'fig11_ctrl500.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 5 title 'CTRL 500 N'
