set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'absorbed_vs_speed.png'
set datafile separator ','
set datafile columnheaders
set title 'Absorbed fraction against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'absorbed fraction [-]'
set grid
set autoscale xfix
set key outside right top
set yrange [0:1.05]
plot 'speeds.csv' using (column('speed [m/s]')):(column('fixed_absorbed [-]')) with linespoints lw 1.5 title 'fixed threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('adaptive_absorbed [-]')) with linespoints lw 1.5 title 'adaptive threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('paper_absorbed [-]')) with linespoints lw 1.5 title 'paper device, 600 N'
