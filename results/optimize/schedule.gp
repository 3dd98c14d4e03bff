set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'schedule.png'
set datafile separator ','
set datafile columnheaders
set title 'Force threshold against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'force_ref [N]'
set grid
set autoscale xfix
set key outside right top
plot 'speeds.csv' using (column('speed [m/s]')):(column('adaptive_force_ref [N]')) with linespoints lw 1.5 title 'adaptive schedule', \
     'speeds.csv' using (column('speed [m/s]')):(column('fixed_force_ref [N]')) with lines lw 1.5 title 'fixed threshold'
