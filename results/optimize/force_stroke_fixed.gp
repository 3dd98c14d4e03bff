set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_stroke_fixed.png'
set datafile separator ','
set datafile columnheaders
set title 'Force-stroke curves, fixed threshold (M = 3 kg)'
set xlabel 'stroke z [mm]'
set ylabel 'force F_e [N]'
set grid
set key outside right top
set xrange [0:94.5]
set arrow from first 90, graph 0 to first 90, graph 1 nohead dt 2 lw 2 lc rgb 'black' front
set label 'stroke limit 90 mm' at first 90, graph 0.96 right offset -0.8, 0 front
plot 'curves/fixed_0.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc rgb '#1b9e77' title '1 m/s', \
     'curves/fixed_1.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc rgb '#d95f02' title '1.5 m/s', \
     'curves/fixed_2.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc rgb '#7570b3' title '2 m/s', \
     'curves/fixed_3.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc rgb '#e7298a' title '2.5 m/s', \
     'curves/fixed_4.csv' using (column('z [m]')*1000):(column('F_e [N]')) with lines lw 1.5 lc rgb '#66a61e' title '3 m/s'
