set terminal pngcairo size 900,600 noenhanced font ',11'
set output 'force_ref_scan.png'
set datafile separator ','
set datafile columnheaders
set title 'absorbed fraction against force_ref (fast path)'
set xlabel 'force_ref [N]'
set ylabel 'absorbed fraction [-]'
set grid
set autoscale xfix
set key outside
plot 'force_ref_scan_full.csv' using (column(1)):(column(2)) with lines lw 1.5 lc rgb '#440154' title '1 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(3)) with lines lw 1.5 lc rgb '#402a70' title '1.5 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(4)) with lines lw 1.5 lc rgb '#3b528b' title '2 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(5)) with lines lw 1.5 lc rgb '#2e728c' title '2.5 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(6)) with lines lw 1.5 lc rgb '#21918c' title '3 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(7)) with lines lw 1.5 lc rgb '#40ad77' title '3.5 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(8)) with lines lw 1.5 lc rgb '#5ec962' title '4 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(9)) with lines lw 1.5 lc rgb '#93c43b' title '4.5 m/s', \
     'force_ref_scan_full.csv' using (column(1)):(column(10)) with lines lw 1.5 lc rgb '#c8be14' title '5 m/s'
