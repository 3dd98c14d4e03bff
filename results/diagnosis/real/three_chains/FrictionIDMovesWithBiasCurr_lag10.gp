set terminal pngcairo size 1400,840 noenhanced font ',11'
set output 'FrictionIDMovesWithBiasCurr_lag10.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [0.2:400]
set multiplot layout 3,2 title 'FrictionIDMovesWithBiasCurr_lag10.csv: model lines under the measured points (left), residuals model - measured with mismatch windows shaded (right)'
unset object
set ylabel 'p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_C.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_C.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 372.48, graph 0 to 378.78, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 358.44, graph 0 to 365.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 344.24, graph 0 to 351.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 351.48, graph 0 to 358.42, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 330.22, graph 0 to 337.16, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 365.52, graph 0 to 372.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 337.18, graph 0 to 344.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 378.8, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 322.76, graph 0 to 330.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 307.4, graph 0 to 315.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 290.64, graph 0 to 299.7, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 272.2, graph 0 to 282.28, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 315.52, graph 0 to 322.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 251.28, graph 0 to 262.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 299.72, graph 0 to 307.38, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 225.94, graph 0 to 240.08, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 282.3, graph 0 to 290.62, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 67.32, graph 0 to 95.84, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 191.86, graph 0 to 211.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 262.78, graph 0 to 272.16, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 240.1, graph 0 to 251.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 40.92, graph 0 to 67.28, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 211.76, graph 0 to 225.92, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 171.54, graph 0 to 191.84, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 160.44, graph 0 to 171.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 95.86, graph 0 to 160.34, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 24.86, graph 0 to 40.6, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 18.62, graph 0 to 24.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 14.76, graph 0 to 18.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 12.22, graph 0 to 14.28, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 3.9, graph 0 to 4.4, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 7, graph 0 to 7.34, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 9.58, graph 0 to 9.92, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 5.4, graph 0 to 6, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 384.02, graph 0 to 396.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 36 rect from 342.44, graph 0 to 344.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 37 rect from 328.14, graph 0 to 331.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 38 rect from 313.24, graph 0 to 316.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 39 rect from 356.7, graph 0 to 358.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 40 rect from 297.26, graph 0 to 301.12, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 41 rect from 370.74, graph 0 to 372.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 42 rect from 279.96, graph 0 to 283.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 43 rect from 260.76, graph 0 to 264.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 44 rect from 139.14, graph 0 to 184, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 45 rect from 286.76, graph 0 to 295.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 303.54, graph 0 to 311.62, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 268.12, graph 0 to 277, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 318.98, graph 0 to 326.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 0.82, graph 0 to 60, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 197.18, graph 0 to 210.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 246.76, graph 0 to 256.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 333.4, graph 0 to 340.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 347.16, graph 0 to 354.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 238.4, graph 0 to 241.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 220.38, graph 0 to 231.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 361.16, graph 0 to 368.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 375.04, graph 0 to 381.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 73.56, graph 0 to 84.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 60.18, graph 0 to 73.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 344.72, graph 0 to 345.42, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 85.52, graph 0 to 95.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 184.22, graph 0 to 197.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 212.74, graph 0 to 220.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 95.86, graph 0 to 119.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 358.98, graph 0 to 359.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 231.24, graph 0 to 238.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 373.06, graph 0 to 373.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 241.38, graph 0 to 246.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 264.2, graph 0 to 268.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 396.64, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 210.2, graph 0 to 211.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 119.54, graph 0 to 138.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 283.74, graph 0 to 286.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 359.54, graph 0 to 361.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 256.42, graph 0 to 260.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 373.52, graph 0 to 375, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 368.34, graph 0 to 370.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 331.48, graph 0 to 333.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 316.88, graph 0 to 318.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 345.46, graph 0 to 347.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 301.16, graph 0 to 303.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 354.46, graph 0 to 356.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 277.08, graph 0 to 279.92, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 381.84, graph 0 to 384, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 295.36, graph 0 to 297.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 85.14, graph 0 to 85.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 340.7, graph 0 to 341.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 341.66, graph 0 to 342.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 311.68, graph 0 to 313.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 326.64, graph 0 to 327.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 212.18, graph 0 to 212.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 327.54, graph 0 to 327.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_p_C.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_C.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_D.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_D.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 315.2, graph 0 to 323.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 329.92, graph 0 to 337.44, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 372.26, graph 0 to 379.04, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 299.42, graph 0 to 307.7, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 343.96, graph 0 to 351.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 358.18, graph 0 to 365.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 282.02, graph 0 to 290.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 262.52, graph 0 to 274.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 239.88, graph 0 to 255.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 211.58, graph 0 to 232.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 46.14, graph 0 to 78.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 171.4, graph 0 to 203.06, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 95.52, graph 0 to 157.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 379.06, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 365.78, graph 0 to 370.7, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 351.76, graph 0 to 356.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 337.46, graph 0 to 342.38, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 323.04, graph 0 to 328.36, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 307.72, graph 0 to 313.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 291.7, graph 0 to 299.38, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 274.52, graph 0 to 282, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 255.3, graph 0 to 262.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 232.58, graph 0 to 239.84, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 203.12, graph 0 to 211.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 78.78, graph 0 to 95.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 157.88, graph 0 to 171.38, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 291, graph 0 to 291.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 370.96, graph 0 to 372.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 357.16, graph 0 to 358.16, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 328.38, graph 0 to 329.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 342.42, graph 0 to 343.12, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 343.2, graph 0 to 343.94, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 314.46, graph 0 to 315.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 356.62, graph 0 to 357.1, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 313.7, graph 0 to 314.36, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 36 rect from 329.34, graph 0 to 329.88, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 37 rect from 41.86, graph 0 to 43.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 38 rect from 43.8, graph 0 to 44.94, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 39 rect from 40.88, graph 0 to 41.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 40 rect from 40.14, graph 0 to 40.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 41 rect from 45.02, graph 0 to 45.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 42 rect from 27.92, graph 0 to 28.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 43 rect from 43.18, graph 0 to 43.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 44 rect from 13.48, graph 0 to 13.84, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 45 rect from 287.42, graph 0 to 289.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 304.24, graph 0 to 306.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 363.34, graph 0 to 375.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 0.88, graph 0 to 66.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 268.72, graph 0 to 271.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 349.42, graph 0 to 351.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 319.56, graph 0 to 321.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 351.98, graph 0 to 361.52, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 333.9, graph 0 to 335.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 247.12, graph 0 to 250.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 347.62, graph 0 to 349.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 377.22, graph 0 to 379.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 340.04, graph 0 to 347.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 375.38, graph 0 to 377.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 326.08, graph 0 to 333.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 361.6, graph 0 to 363.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 335.74, graph 0 to 337.42, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 321.54, graph 0 to 322.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 190.02, graph 0 to 219.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 277.22, graph 0 to 287.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 311.28, graph 0 to 319.52, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 379.42, graph 0 to 385.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 98.98, graph 0 to 130.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 256.84, graph 0 to 268.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 219.36, graph 0 to 224.56, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 295.08, graph 0 to 304.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 306.34, graph 0 to 307.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 224.62, graph 0 to 247.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 385.7, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 289.66, graph 0 to 290.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 250.22, graph 0 to 251.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 291.24, graph 0 to 292.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 251.64, graph 0 to 254.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 271.32, graph 0 to 272.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 308.1, graph 0 to 309.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 272.68, graph 0 to 274.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 323.5, graph 0 to 324.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 66.36, graph 0 to 73.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 178.48, graph 0 to 189.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 307.64, graph 0 to 308.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 323.02, graph 0 to 323.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 290.84, graph 0 to 291.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 131.9, graph 0 to 141.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 167.48, graph 0 to 178.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 337.46, graph 0 to 337.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 337.88, graph 0 to 339.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 80.98, graph 0 to 86.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 147.88, graph 0 to 167.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 93 rect from 272.36, graph 0 to 272.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 94 rect from 379.1, graph 0 to 379.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 95 rect from 87.62, graph 0 to 97.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 96 rect from 309.5, graph 0 to 311.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 97 rect from 292.92, graph 0 to 295, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 98 rect from 275.02, graph 0 to 277.02, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 99 rect from 74.4, graph 0 to 80.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 100 rect from 324.7, graph 0 to 325.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 101 rect from 255.24, graph 0 to 256.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 102 rect from 131.04, graph 0 to 131.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 103 rect from 131.58, graph 0 to 131.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 104 rect from 339.2, graph 0 to 339.92, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 105 rect from 87, graph 0 to 87.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 106 rect from 145.56, graph 0 to 147.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 107 rect from 142.76, graph 0 to 144.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 108 rect from 141.68, graph 0 to 142.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_p_D.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag10_p_D.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set xlabel 't [s]'
set ylabel 'z [mm]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/FrictionIDMovesWithBiasCurr_lag10_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', keyentry title '(no valve command recorded)'
set autoscale y
set ytics autofreq
unset multiplot
