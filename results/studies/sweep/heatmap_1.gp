set terminal pngcairo size 900,700 noenhanced font ',11'
set output 'heatmap_1.png'

# The feasible boundary: the 0.5 contour of the indicator status == ok on the grid.
set table 'heatmap_1_boundary.dat'
set contour base
set cntrparam levels discrete 0.5
unset surface
splot 'heatmap_1.dat' using 1:2:4 notitle
unset table
unset contour
set surface
set view map
set title 'peak_deceleration at test.speed = 3 m/s'
set xlabel 'initial.pressure [kPa]'
set ylabel 'device.valve_area [mm^2]'
set cblabel 'peak_deceleration [g]'
# One colour scale for every slice of the sweep (the speeds compared).
set cbrange [14.07951310724345:53.778450999419455]
set key outside bottom center horizontal
# viridis (perceptually uniform, readable in grey): the black lines stay visible.
set palette defined (0 '#440154', 0.25 '#3b528b', 0.5 '#21918c', 0.75 '#5ec962', 1 '#fde725')
set autoscale fix
plot 'heatmap_1.dat' using 1:2:3 with image notitle, 'heatmap_1.dat' using 1:2:(255):(255):(255):($4>0.5?0:150) with rgbalpha notitle, NaN with boxes fs solid 0.6 lc rgb '#d0d0d0' title 'infeasible (shaded)', 'heatmap_1_boundary.dat' using 1:2 with lines lw 5 lc rgb 'black' title 'feasible boundary', 'heatmap_1_boundary.dat' using 1:2 with lines lw 2 lc rgb 'white' notitle
