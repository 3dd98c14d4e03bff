set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig11_pressures.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 11: triangle 0.25 m/s, a = 0.04 m, p_init 0.3 MPa'
set xlabel 't [s]'
set ylabel 'p [MPa, absolute]'
set grid
set autoscale xfix
set key outside right top
plot 'fig11_ctrl100.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 1 title 'p_C, CTRL 100 N', \
     'fig11_ctrl100.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 1 dt 2 title 'p_D, CTRL 100 N', \
     'fig11_ctrl200.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 2 title 'p_C, CTRL 200 N', \
     'fig11_ctrl200.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 2 dt 2 title 'p_D, CTRL 200 N', \
     'fig11_ctrl300.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 3 title 'p_C, CTRL 300 N', \
     'fig11_ctrl300.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 3 dt 2 title 'p_D, CTRL 300 N', \
     'fig11_ctrl400.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 4 title 'p_C, CTRL 400 N', \
     'fig11_ctrl400.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 4 dt 2 title 'p_D, CTRL 400 N', \
     'fig11_ctrl500.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 5 title 'p_C, CTRL 500 N', \
     'fig11_ctrl500.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 5 dt 2 title 'p_D, CTRL 500 N'
