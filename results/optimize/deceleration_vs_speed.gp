set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'deceleration_vs_speed.png'
set datafile separator ','
set datafile columnheaders
set title 'Peak deceleration against impact speed'
set xlabel 'impact speed [m/s]'
set ylabel 'peak deceleration [g]'
set grid
set autoscale xfix
set key outside right top
set yrange [0:20.20059394289635]
set label 'deceleration limit 15 g' at graph 0.02, first 15.000000000000002 offset 0, 0.8 front
plot 'speeds.csv' using (column('speed [m/s]')):(column('fixed_deceleration [m/s^2]')*0.10197162129779283) with linespoints lw 1.5 title 'fixed threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('adaptive_deceleration [m/s^2]')*0.10197162129779283) with linespoints lw 1.5 title 'adaptive threshold', \
     'speeds.csv' using (column('speed [m/s]')):(column('paper_deceleration [m/s^2]')*0.10197162129779283) with linespoints lw 1.5 title 'paper device, 600 N', \
     'speeds.csv' using (column('speed [m/s]')):(column('ideal_deceleration [m/s^2]')*0.10197162129779283) with lines lw 1.5 dt 3 lc rgb 'gray40' title 'ideal v^2/(2 s_lim)', \
     'speeds.csv' using (column('speed [m/s]')):(column('limit_deceleration [m/s^2]')*0.10197162129779283) with lines lw 1.5 dt 2 lc rgb 'black' title 'deceleration limit 15 g'
