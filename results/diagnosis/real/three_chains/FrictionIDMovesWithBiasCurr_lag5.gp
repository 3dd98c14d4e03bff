set terminal pngcairo size 1400,840 noenhanced font ',11'
set output 'FrictionIDMovesWithBiasCurr_lag5.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [0.1:400]
set multiplot layout 3,2 title 'FrictionIDMovesWithBiasCurr_lag5.csv: model lines under the measured points (left), residuals model - measured with mismatch windows shaded (right)'
unset object
set ylabel 'p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_C.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_C.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 372.48, graph 0 to 378.78, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 358.44, graph 0 to 365.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 351.5, graph 0 to 358.42, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 337.2, graph 0 to 344.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 365.54, graph 0 to 372.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 378.82, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 322.78, graph 0 to 330.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 307.42, graph 0 to 315.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 290.66, graph 0 to 299.7, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 344.26, graph 0 to 351.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 272.2, graph 0 to 282.3, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 330.22, graph 0 to 337.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 251.28, graph 0 to 262.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 315.52, graph 0 to 322.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 225.96, graph 0 to 240.1, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 299.72, graph 0 to 307.4, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 75.32, graph 0 to 95.9, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 200.86, graph 0 to 211.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 282.32, graph 0 to 290.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 262.8, graph 0 to 272.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 240.12, graph 0 to 251.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 41.78, graph 0 to 75.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 211.76, graph 0 to 225.94, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 171.56, graph 0 to 200.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 161.3, graph 0 to 171.54, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 95.92, graph 0 to 161.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 24.76, graph 0 to 40.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 18.52, graph 0 to 24.08, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 14.66, graph 0 to 18.08, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 40.92, graph 0 to 41.44, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 12.2, graph 0 to 14.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 3.8, graph 0 to 4.3, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 6.9, graph 0 to 7.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 9.48, graph 0 to 9.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 5.3, graph 0 to 5.92, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 36 rect from 383.92, graph 0 to 396.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 37 rect from 342.34, graph 0 to 344.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 38 rect from 328.04, graph 0 to 331.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 39 rect from 313.14, graph 0 to 316.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 40 rect from 356.6, graph 0 to 358.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 41 rect from 297.14, graph 0 to 301.02, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 42 rect from 370.64, graph 0 to 372.66, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 43 rect from 279.86, graph 0 to 283.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 44 rect from 260.66, graph 0 to 264.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 45 rect from 139.04, graph 0 to 183.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 286.66, graph 0 to 295.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 303.44, graph 0 to 311.52, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 268.02, graph 0 to 276.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 318.88, graph 0 to 326.46, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 0.62, graph 0 to 59.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 197.08, graph 0 to 210.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 246.66, graph 0 to 256.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 333.3, graph 0 to 340.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 347.06, graph 0 to 354.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 238.3, graph 0 to 241.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 220.28, graph 0 to 231.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 361.06, graph 0 to 368.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 374.94, graph 0 to 381.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 73.46, graph 0 to 84.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 60.08, graph 0 to 73.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 344.62, graph 0 to 345.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 85.42, graph 0 to 95.72, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 184.12, graph 0 to 196.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 212.64, graph 0 to 220.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 95.76, graph 0 to 119.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 358.88, graph 0 to 359.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 231.16, graph 0 to 238.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 372.96, graph 0 to 373.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 241.28, graph 0 to 246.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 264.1, graph 0 to 267.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 396.54, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 210.1, graph 0 to 211.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 119.42, graph 0 to 138.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 283.64, graph 0 to 286.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 359.44, graph 0 to 361, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 256.32, graph 0 to 260.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 373.42, graph 0 to 374.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 368.24, graph 0 to 370.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 331.38, graph 0 to 333.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 316.78, graph 0 to 318.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 345.36, graph 0 to 347, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 301.06, graph 0 to 303.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 354.36, graph 0 to 356.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 276.98, graph 0 to 279.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 381.74, graph 0 to 383.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 295.26, graph 0 to 297.12, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 85.04, graph 0 to 85.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 341.56, graph 0 to 342.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 340.6, graph 0 to 341.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 311.58, graph 0 to 313.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 326.54, graph 0 to 327.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 212.08, graph 0 to 212.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 93 rect from 327.44, graph 0 to 327.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_p_C.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_C.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_D.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_D.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 315.24, graph 0 to 323.1, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 299.44, graph 0 to 307.84, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 329.96, graph 0 to 337.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 344, graph 0 to 351.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 282.06, graph 0 to 292.96, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 358.22, graph 0 to 365.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 372.28, graph 0 to 379.1, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 262.54, graph 0 to 275.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 239.9, graph 0 to 256.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 211.62, graph 0 to 233.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 46.14, graph 0 to 79.54, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 171.42, graph 0 to 203.86, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 95.52, graph 0 to 158.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 379.12, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 365.84, graph 0 to 372.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 351.82, graph 0 to 356.54, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 337.52, graph 0 to 342.34, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 323.12, graph 0 to 328.32, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 308.86, graph 0 to 315.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 293, graph 0 to 299.42, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 275.62, graph 0 to 282.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 256.28, graph 0 to 262.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 233.48, graph 0 to 239.88, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 203.92, graph 0 to 211.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 79.58, graph 0 to 95.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 158.9, graph 0 to 171.4, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 308.1, graph 0 to 308.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 356.76, graph 0 to 358.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 342.72, graph 0 to 343.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 328.84, graph 0 to 329.94, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 328.36, graph 0 to 328.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 342.36, graph 0 to 342.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 41.86, graph 0 to 42.9, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 40.76, graph 0 to 41.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 43.8, graph 0 to 44.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 36 rect from 44.92, graph 0 to 45.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 37 rect from 40.14, graph 0 to 40.7, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 38 rect from 43, graph 0 to 43.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 39 rect from 27.82, graph 0 to 28.12, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 40 rect from 13.44, graph 0 to 13.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 41 rect from 287.34, graph 0 to 289.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 42 rect from 304.14, graph 0 to 306.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 43 rect from 363.24, graph 0 to 375.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 44 rect from 0.66, graph 0 to 66.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 45 rect from 268.62, graph 0 to 271.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 349.32, graph 0 to 351.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 319.46, graph 0 to 321.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 351.88, graph 0 to 361.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 333.82, graph 0 to 335.6, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 247.02, graph 0 to 250.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 347.52, graph 0 to 349.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 377.12, graph 0 to 378.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 339.94, graph 0 to 347.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 375.28, graph 0 to 377.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 325.98, graph 0 to 333.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 361.5, graph 0 to 363.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 335.64, graph 0 to 337.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 321.44, graph 0 to 322.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 189.92, graph 0 to 219.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 277.12, graph 0 to 287.26, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 311.18, graph 0 to 319.42, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 379.32, graph 0 to 385.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 98.9, graph 0 to 130.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 256.74, graph 0 to 268.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 294.98, graph 0 to 304.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 219.26, graph 0 to 224.46, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 306.24, graph 0 to 307.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 224.52, graph 0 to 246.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 385.6, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 289.56, graph 0 to 290.72, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 250.12, graph 0 to 251.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 291.14, graph 0 to 292.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 251.54, graph 0 to 254.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 271.22, graph 0 to 272.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 308, graph 0 to 309.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 272.58, graph 0 to 274.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 323.4, graph 0 to 324.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 66.26, graph 0 to 73.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 178.38, graph 0 to 189.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 307.54, graph 0 to 307.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 322.92, graph 0 to 323.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 290.74, graph 0 to 291.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 131.8, graph 0 to 141.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 167.3, graph 0 to 178.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 337.36, graph 0 to 337.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 337.78, graph 0 to 339.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 80.88, graph 0 to 86.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 147.78, graph 0 to 166.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 272.26, graph 0 to 272.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 379, graph 0 to 379.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 87.52, graph 0 to 97.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 309.4, graph 0 to 311.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 93 rect from 292.82, graph 0 to 294.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 94 rect from 274.92, graph 0 to 276.92, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 95 rect from 74.3, graph 0 to 79.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 96 rect from 324.6, graph 0 to 325.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 97 rect from 255.14, graph 0 to 256.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 98 rect from 130.94, graph 0 to 131.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 99 rect from 131.48, graph 0 to 131.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 100 rect from 339.1, graph 0 to 339.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 101 rect from 86.92, graph 0 to 87.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 102 rect from 145.46, graph 0 to 147.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 103 rect from 142.66, graph 0 to 144.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 104 rect from 141.58, graph 0 to 142.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_p_D.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag5_p_D.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set xlabel 't [s]'
set ylabel 'z [mm]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/FrictionIDMovesWithBiasCurr_lag5_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', keyentry title '(no valve command recorded)'
set autoscale y
set ytics autofreq
unset multiplot
