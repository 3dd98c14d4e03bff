set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_ref_vs_energy.png'
set datafile separator ','
set datafile columnheaders
set title 'Optimal force_ref against impact energy'
set xlabel 'impact energy 1/2 M v0^2 [J]'
set ylabel 'force_ref [N]'
set grid
set autoscale xfix
set key outside bottom center horizontal
plot 'thresholds.csv' using (column(3)):(column(6)) with points lw 1.5 pt 7 ps 1.2 title 'optimal force_ref', \
     'ideal_force.csv' using (column(1)):(column(2)) with lines lw 1.5 title 'ideal M v0^2 / (2 stroke_limit)'
