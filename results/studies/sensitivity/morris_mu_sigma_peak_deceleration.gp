set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'morris_mu_sigma_peak_deceleration.png'

set title 'Morris mu* and sigma: peak_deceleration' noenhanced
set xlabel 'mu*, peak_deceleration per full range of the parameter [g]' noenhanced
set ylabel 'sigma, peak_deceleration per full range of the parameter [g]' noenhanced
set xrange [0:16.20434703841226]
set yrange [0:2.050829136280417]
set grid
set key outside bottom center horizontal
plot x with lines dt 2 lc rgb 'gray40' title 'sigma = mu*', 'morris_mu_sigma_peak_deceleration.dat' using 2:5:3:4 with xerrorbars pt 7 ps 1.5 lc rgb '#1f5fa8' title 'mu* with its 95 % interval', 'morris_mu_sigma_peak_deceleration.dat' using 2:($5+$6*0.06562653236097335):1 with labels left offset 1,0 noenhanced font ',10' notitle
