set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_stroke_adaptive.png'
set datafile separator ','
set datafile columnheaders
set title 'Force-stroke curves, adaptive threshold (M = 3 kg)'
set xlabel 'stroke z [mm]'
set ylabel 'force F_e [N]'
set grid
set autoscale xfix
set key top right
plot 'curves/adaptive_0.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '1 m/s', \
     'curves/adaptive_1.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '1.5 m/s', \
     'curves/adaptive_2.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '2 m/s', \
     'curves/adaptive_3.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '2.5 m/s', \
     'curves/adaptive_4.csv' using (column('z')*1000):(column('F_e')) with lines lw 1.5 title '3 m/s'
