set terminal pngcairo size 900,500 noenhanced font ',11'
set output 'morris_absorbed_fraction.png'

set title 'Morris mu* (sorted): absorbed_fraction' noenhanced
set xlabel 'mu* of absorbed_fraction per full range of the parameter [-]' noenhanced
set ytics noenhanced
set yrange [-0.6:5.6]
set grid xtics
set yzeroaxis lt -1 lw 1.5
set key outside bottom center horizontal
plot 'morris_absorbed_fraction.dat' using ($2/2):($0+0):(0):2:($0+-0.4):($0+0.4):ytic(1) with boxxyerror fs solid 0.7 border -1 lc 1 title 'mu*', 'morris_absorbed_fraction.dat' using 2:($0+0):3:4 with xerrorbars pt 7 ps 0.4 lw 1.5 lc rgb 'black' title '95 % interval'
