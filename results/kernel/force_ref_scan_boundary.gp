set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_ref_scan_boundary.png'
set datafile separator ','
set datafile columnheaders
set title 'at the valve-opening boundary F* (lines: fast path, points: CVODE)'
set xlabel 'force_ref - F* [N]'
set ylabel 'absorbed fraction [-]'
set grid
set autoscale xfix
set key outside
plot 'force_ref_scan_boundary.csv' using (column(1)):(column(2)) with lines lw 1.5 lc rgb '#440154' title '1 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(3)) with lines lw 1.5 lc rgb '#402a70' title '1.5 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(4)) with lines lw 1.5 lc rgb '#3b528b' title '2 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(5)) with lines lw 1.5 lc rgb '#2e728c' title '2.5 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(6)) with lines lw 1.5 lc rgb '#21918c' title '3 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(7)) with lines lw 1.5 lc rgb '#40ad77' title '3.5 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(8)) with lines lw 1.5 lc rgb '#5ec962' title '4 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(9)) with lines lw 1.5 lc rgb '#93c43b' title '4.5 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(10)) with lines lw 1.5 lc rgb '#c8be14' title '5 m/s', \
     'force_ref_scan_boundary.csv' using (column(1)):(column(11)) with points lw 1.5 lc rgb '#440154' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(12)) with points lw 1.5 lc rgb '#402a70' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(13)) with points lw 1.5 lc rgb '#3b528b' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(14)) with points lw 1.5 lc rgb '#2e728c' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(15)) with points lw 1.5 lc rgb '#21918c' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(16)) with points lw 1.5 lc rgb '#40ad77' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(17)) with points lw 1.5 lc rgb '#5ec962' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(18)) with points lw 1.5 lc rgb '#93c43b' pt 7 ps 0.4 notitle, \
     'force_ref_scan_boundary.csv' using (column(1)):(column(19)) with points lw 1.5 lc rgb '#c8be14' pt 7 ps 0.4 notitle
