set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'history.png'
set datafile separator ','
set datafile columnheaders
set title 'Optimiser history (merit = objective - 10 violation, clipped at -1; best: feasible)'
set xlabel 'evaluation'
set ylabel 'objective [-]'
set grid
set autoscale xfix
set key top right
plot 'history_fixed.csv' using (column('evaluation')):(column('merit')) with points lw 1.5 title 'fixed: each evaluation', \
     'history_fixed.csv' using (column('evaluation')):(column('best')) with lines lw 1.5 title 'fixed: best feasible', \
     'history_adaptive.csv' using (column('evaluation')):(column('merit')) with points lw 1.5 title 'adaptive: each evaluation', \
     'history_adaptive.csv' using (column('evaluation')):(column('best')) with lines lw 1.5 title 'adaptive: best feasible'
