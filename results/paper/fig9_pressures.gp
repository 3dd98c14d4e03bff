set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig9_pressures.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 9: energy vs constant-polytropic, sine 0.5 m/s, p_init 0.5 MPa, CTRL 300 N'
set xlabel 't [s]'
set ylabel 'p [MPa, absolute]'
set grid
set autoscale xfix
set key outside right top
plot 'fig9_energy.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 1 title 'p_C, energy', \
     'fig9_energy.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 1 dt 2 title 'p_D, energy', \
     'fig9_polytropic_n1.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 2 title 'p_C, polytropic n=1', \
     'fig9_polytropic_n1.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 2 dt 2 title 'p_D, polytropic n=1', \
     'fig9_polytropic_kappa.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 3 title 'p_C, polytropic n=1.39946', \
     'fig9_polytropic_kappa.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 3 dt 2 title 'p_D, polytropic n=1.39946'
