set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig9_loops.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 9: energy vs constant-polytropic, sine 0.5 m/s, p_init 0.5 MPa, CTRL 300 N'
set xlabel 'z [mm]'
set ylabel 'F_e [N]'
set grid
set autoscale xfix
set key below
plot 'fig9_energy.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 1 title 'energy', \
     'fig9_polytropic_n1.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 2 title 'polytropic n=1', \
     'fig9_polytropic_kappa.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc 3 title 'polytropic n=1.39946'
