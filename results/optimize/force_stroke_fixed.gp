set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_stroke_fixed.png'
set datafile separator ','
set datafile columnheaders
set title 'Force-stroke curves, fixed threshold (M = 3 kg)'
set xlabel 'stroke z [mm]'
set ylabel 'force F_e [N]'
set grid
set autoscale xfix
set key top right
plot 'curves/fixed_0.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '1 m/s', \
     'curves/fixed_1.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '1.5 m/s', \
     'curves/fixed_2.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '2 m/s', \
     'curves/fixed_3.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '2.5 m/s', \
     'curves/fixed_4.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '3 m/s'
