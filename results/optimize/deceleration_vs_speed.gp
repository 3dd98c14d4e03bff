set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'deceleration_vs_speed.png'
set datafile separator ','
set datafile columnheaders
set title 'Peak deceleration against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'peak deceleration [g]'
set grid
set autoscale xfix
set key top right
plot 'speeds.csv' using (column('speed')):(column('fixed_deceleration_g')) with linespoints lw 1.5 title 'fixed threshold', \
     'speeds.csv' using (column('speed')):(column('adaptive_deceleration_g')) with linespoints lw 1.5 title 'adaptive threshold', \
     'speeds.csv' using (column('speed')):(column('paper_deceleration_g')) with linespoints lw 1.5 title 'paper device, 600 N', \
     'speeds.csv' using (column('speed')):(column('ideal_deceleration_g')) with lines lw 1.5 title 'ideal v^2/(2 s_lim)', \
     'speeds.csv' using (column('speed')):(column('limit_deceleration_g')) with lines lw 1.5 title 'limit'
