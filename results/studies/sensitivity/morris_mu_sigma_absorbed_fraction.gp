set terminal pngcairo size 900,650 noenhanced font ',11'
set output 'morris_mu_sigma_absorbed_fraction.png'

set title 'Morris mu* and sigma: absorbed_fraction' noenhanced
set xlabel 'mu*, absorbed_fraction per full range of the parameter [-]' noenhanced
set ylabel 'sigma, absorbed_fraction per full range of the parameter [-]' noenhanced
set xrange [0:0.7564708800728484]
set yrange [0:0.20294641379610628]
set grid
set key outside bottom center horizontal
plot x with lines dt 2 lc rgb 'gray40' title 'sigma = mu*', 'morris_mu_sigma_absorbed_fraction.dat' using 2:5:3:4 with xerrorbars pt 7 ps 1.5 lc rgb '#1f5fa8' title 'mu* with its 95 % interval', 'morris_mu_sigma_absorbed_fraction.dat' using 2:($5+$6*0.006494285241475402):1 with labels left offset 1,0 noenhanced font ',10' notitle
