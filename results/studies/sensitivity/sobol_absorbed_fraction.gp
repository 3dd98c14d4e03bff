set terminal pngcairo size 900,500 noenhanced font ',11'
set output 'sobol_absorbed_fraction.png'

set title 'Sobol indices (sorted by ST): absorbed_fraction' noenhanced
set xlabel 'index of the variance of absorbed_fraction [-]' noenhanced
set ytics noenhanced
set yrange [-0.6:5.6]
set grid xtics
set yzeroaxis lt -1 lw 1.5
set key outside bottom center horizontal
plot 'sobol_absorbed_fraction.dat' using ($2/2):($0+-0.2):(0):2:($0+-0.4):($0+0):ytic(1) with boxxyerror fs solid 0.7 border -1 lc 1 title 'total ST', 'sobol_absorbed_fraction.dat' using 2:($0+-0.2):3:4 with xerrorbars pt 7 ps 0.4 lw 1.5 lc rgb 'black' title '95 % interval', 'sobol_absorbed_fraction.dat' using ($5/2):($0+0.20000000000000007):(0):5:($0+5.551115123125783e-17):($0+0.4000000000000001) with boxxyerror fs solid 0.7 border -1 lc 2 title 'first order S1', 'sobol_absorbed_fraction.dat' using 5:($0+0.20000000000000007):6:7 with xerrorbars pt 7 ps 0.4 lw 1.5 lc rgb 'black' notitle
