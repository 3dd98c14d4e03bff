set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'sobol_absorbed_fraction.png'

set title 'Sobol indices: absorbed_fraction'
set ylabel 'index [-]'
set style data histograms
set style histogram errorbars gap 2 lw 1
set style fill solid 0.7 border -1
set boxwidth 0.9
set xtics rotate by -30 noenhanced
set grid ytics
set yrange [0:*]
set key top right
plot 'sobol_absorbed_fraction.dat' using 2:3:4:xtic(1) title 'first order S1', 'sobol_absorbed_fraction.dat' using 5:6:7 title 'total ST'
