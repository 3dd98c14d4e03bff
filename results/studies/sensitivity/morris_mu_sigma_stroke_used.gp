set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'morris_mu_sigma_stroke_used.png'

set title 'Morris mu* and sigma: stroke_used' noenhanced
set xlabel 'mu*, stroke_used per full range of the parameter [mm]' noenhanced
set ylabel 'sigma, stroke_used per full range of the parameter [mm]' noenhanced
set xrange [0:22.698553286546353]
set yrange [0:2.2064680575362248]
set grid
set key outside bottom center horizontal
plot x with lines dt 2 lc rgb 'gray40' title 'sigma = mu*', 'morris_mu_sigma_stroke_used.dat' using 2:5:3:4 with xerrorbars pt 7 ps 1.5 lc rgb '#1f5fa8' title 'mu* with its 95 % interval', 'morris_mu_sigma_stroke_used.dat' using 2:($5+$6*0.0706069778411592):1 with labels left offset 1,0 noenhanced font ',10' notitle
