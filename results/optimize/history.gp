set terminal pngcairo size 900,800 noenhanced font ',11'
set output 'history.png'
set datafile separator ','
set datafile columnheaders
set multiplot layout 2,1 title 'Optimiser history (min_absorbed objective; evaluations in run order)'
set grid
set key outside right top
set lmargin 12
set rmargin at screen 0.72
set logscale x
set offsets 0, 0, graph 0.05, 0
set xrange [1:3947]
set xlabel 'evaluation [-] (log)'
set ylabel 'objective [-]'
set title 'feasible evaluations (points) and the best feasible design so far (line)'
plot 'history_fixed.csv' using (column('evaluation [-]')):(column('violation [-]') == 0 ? column('objective [-]') : 1/0) with points pt 7 ps 0.5 lc rgb '#6baed6' title 'fixed: feasible', \
     'history_adaptive.csv' using (column('evaluation [-]')):(column('violation [-]') == 0 ? column('objective [-]') : 1/0) with points pt 7 ps 0.5 lc rgb '#fc9272' title 'adaptive: feasible', \
     'history_fixed.csv' using (column('evaluation [-]')):(column('best_feasible [-]') == 1 ? column('best_objective [-]') : 1/0) with steps lw 2.5 lc rgb '#08306b' title 'fixed: best so far', \
     'history_adaptive.csv' using (column('evaluation [-]')):(column('best_feasible [-]') == 1 ? column('best_objective [-]') : 1/0) with steps lw 2.5 lc rgb '#a50f15' title 'adaptive: best so far'
set title 'infeasible evaluations: their constraint violation (sum over the speeds)'
set ylabel 'violation [-]'
set logscale y
plot 'history_fixed.csv' using (column('evaluation [-]')):(column('violation [-]') > 0 ? column('violation [-]') : 1/0) with points pt 7 ps 0.5 lc rgb '#6baed6' title 'fixed: infeasible', \
     'history_adaptive.csv' using (column('evaluation [-]')):(column('violation [-]') > 0 ? column('violation [-]') : 1/0) with points pt 7 ps 0.5 lc rgb '#fc9272' title 'adaptive: infeasible'
unset multiplot
