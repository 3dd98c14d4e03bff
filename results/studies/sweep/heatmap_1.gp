set terminal pngcairo size 900,700 noenhanced font ',11'
set output 'heatmap_1.png'

set datafile missing '?'
set table 'heatmap_1_boundary.dat'
set contour base
set cntrparam levels discrete 0.5
unset surface
splot 'heatmap_1.dat' using 1:2:4 notitle
unset table
unset contour
set surface
set view map
set title 'peak_deceleration at test.speed = 3'
set xlabel 'initial.pressure [Pa]'
set ylabel 'device.valve_area [m^2]'
set cblabel 'peak_deceleration [SI]'
set key outside bottom center
plot 'heatmap_1.dat' using 1:2:3 with image notitle, 'heatmap_1_boundary.dat' using 1:2 with lines lw 3 lc rgb 'white' title 'feasible boundary', 'heatmap_1.dat' using 1:($4>0.5?$2:1/0) with points pt 7 ps 0.5 lc rgb 'black' title 'feasible points'
