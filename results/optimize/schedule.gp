set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'schedule.png'
set datafile separator ','
set datafile columnheaders
set title 'Force threshold against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'force_ref [N]'
set grid
set autoscale xfix
set key top right
plot 'speeds.csv' using (column('speed')):(column('adaptive_force_ref')) with linespoints lw 1.5 title 'adaptive schedule', \
     'speeds.csv' using (column('speed')):(column('fixed_force_ref')) with lines lw 1.5 title 'fixed threshold'
