set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'morris_stroke_used.png'

set title 'Morris: stroke_used'
set ylabel 'stroke_used per parameter range'
set style data histograms
set style histogram errorbars gap 2 lw 1
set style fill solid 0.7 border -1
set boxwidth 0.9
set xtics rotate by -30 noenhanced
set grid ytics
set yrange [0:*]
set key top right
plot 'morris_stroke_used.dat' using 2:3:4:xtic(1) title 'mu*', 'morris_stroke_used.dat' using 5:6:7 title 'sigma'
