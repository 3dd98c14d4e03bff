set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'stroke_vs_speed.png'
set datafile separator ','
set datafile columnheaders
set title 'Stroke used against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'stroke used [mm]'
set grid
set autoscale xfix
set key top right
plot 'speeds.csv' using (column('speed')):(column('fixed_stroke_mm')) with linespoints lw 1.5 title 'fixed threshold', \
     'speeds.csv' using (column('speed')):(column('adaptive_stroke_mm')) with linespoints lw 1.5 title 'adaptive threshold', \
     'speeds.csv' using (column('speed')):(column('paper_stroke_mm')) with linespoints lw 1.5 title 'paper device, 600 N', \
     'speeds.csv' using (column('speed')):(column('limit_stroke_mm')) with lines lw 1.5 title 'limit'
