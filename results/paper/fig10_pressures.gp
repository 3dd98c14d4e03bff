set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'fig10_pressures.png'
set datafile separator ','
set datafile columnheaders
set title 'Figure 10: sine, a = 0.04 m, p_init 0.5 MPa, CTRL 300 N'
set xlabel 't [s]'
set ylabel 'p [MPa, absolute]'
set grid
set autoscale xfix
set key outside right top
plot 'fig10_sine_v0.25.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 1 title 'p_C, v = 0.25 m/s, f = 0.995 Hz', \
     'fig10_sine_v0.25.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 1 dt 2 title 'p_D, v = 0.25 m/s, f = 0.995 Hz', \
     'fig10_sine_v0.50.csv' using (column('t [s]')):(column('p_C [Pa]')*1e-06) with lines lw 1.5 lc 2 title 'p_C, v = 0.50 m/s, f = 1.989 Hz', \
     'fig10_sine_v0.50.csv' using (column('t [s]')):(column('p_D [Pa]')*1e-06) with lines lw 1.5 lc 2 dt 2 title 'p_D, v = 0.50 m/s, f = 1.989 Hz'
