set terminal pngcairo size 900,680 noenhanced font ',11'
set output 'tornado_local_absorbed_fraction.png'

set title 'Local sensitivity of absorbed_fraction (impact)' noenhanced
set xlabel 'd ln absorbed_fraction / d ln p [-]' noenhanced
set ytics noenhanced
set yrange [-0.6:8.6]
set grid xtics
set yzeroaxis lt -1 lw 1.5
unset key
plot 'tornado_local_absorbed_fraction.dat' using ($2/2):($0+0):(0):2:($0+-0.4):($0+0.4):ytic(1) with boxxyerror fs solid 0.7 border -1 lc 1 title 'd ln y / d ln p'
