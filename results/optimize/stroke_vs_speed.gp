set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'stroke_vs_speed.png'
set datafile separator ','
set datafile columnheaders
set title 'Stroke used against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'stroke used [mm]'
set grid
set autoscale xfix
set key outside right top
set yrange [0:103.49999999999999]
set label 'stroke limit 90 mm' at graph 0.02, first 90 offset 0, 0.8 front
plot 'speeds.csv' using (column('speed [m/s]')):(column('fixed_stroke [m]')*1000) with linespoints lw 1.5 title 'fixed threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('adaptive_stroke [m]')*1000) with linespoints lw 1.5 title 'adaptive threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('paper_stroke [m]')*1000) with linespoints lw 1.5 title 'paper device, 600 N', \
     'speeds.csv' using (column('speed [m/s]')):(column('limit_stroke [m]')*1000) with lines lw 1.5 dt 2 lc rgb 'black' title 'stroke limit 90 mm'
