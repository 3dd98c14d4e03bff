set terminal pngcairo size 900,680 noenhanced font ',11'
set output 'tornado_local_stroke_used.png'

set title 'Local sensitivity of stroke_used (impact)' noenhanced
set xlabel 'd ln stroke_used / d ln p [-]' noenhanced
set ytics noenhanced
set yrange [-0.6:8.6]
set grid xtics
set yzeroaxis lt -1 lw 1.5
unset key
plot 'tornado_local_stroke_used.dat' using ($2/2):($0+0):(0):2:($0+-0.4):($0+0.4):ytic(1) with boxxyerror fs solid 0.7 border -1 lc 1 title 'd ln y / d ln p'
