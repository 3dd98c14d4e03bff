set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'tradeoffs_stroke.png'
set datafile separator ','
set datafile columnheaders
set title 'Best worst-case absorbed fraction against the stroke limit'
set xlabel 'stroke limit [mm]'
set ylabel 'worst-case absorbed fraction [-]'
set grid
set key outside right top
plot 'tradeoffs_stroke.csv' using (column(1)):(column(2)) with linespoints lw 1.5 pt 7 title 'fixed threshold', \
     'tradeoffs_stroke.csv' using (column(1)):(column(3)) with linespoints lw 1.5 pt 5 title 'adaptive threshold'
