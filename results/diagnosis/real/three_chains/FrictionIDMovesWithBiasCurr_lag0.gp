set terminal pngcairo size 1400,840 noenhanced font ',11'
set output 'FrictionIDMovesWithBiasCurr_lag0.png'
set datafile separator ','
set datafile columnheaders
set grid
set lmargin 11
set rmargin 3
set key outside top center horizontal font ',9' samplen 2
unset xlabel
set xrange [0:400]
set multiplot layout 3,2 title 'FrictionIDMovesWithBiasCurr_lag0.csv: model lines under the measured points (left), residuals model - measured with mismatch windows shaded (right)'
unset object
set ylabel 'p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_p_C.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_C.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_C.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 351.5, graph 0 to 358.42, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 337.2, graph 0 to 344.24, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 365.54, graph 0 to 372.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 378.84, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 322.8, graph 0 to 330.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 307.44, graph 0 to 315.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 290.68, graph 0 to 299.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 372.48, graph 0 to 378.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 272.24, graph 0 to 282.32, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 251.36, graph 0 to 262.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 358.44, graph 0 to 365.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 228.88, graph 0 to 240.14, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 344.26, graph 0 to 351.48, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 330.24, graph 0 to 337.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 77.62, graph 0 to 96.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 202.7, graph 0 to 211.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 315.54, graph 0 to 322.78, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 299.74, graph 0 to 307.42, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 282.34, graph 0 to 290.64, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 44.94, graph 0 to 77.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 262.82, graph 0 to 272.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 240.18, graph 0 to 251.32, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 211.82, graph 0 to 228.12, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 171.58, graph 0 to 202.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 162.28, graph 0 to 171.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 96.56, graph 0 to 162.18, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 24.66, graph 0 to 40.76, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 18.42, graph 0 to 23.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 43.68, graph 0 to 44.56, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 41.76, graph 0 to 43.34, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 14.56, graph 0 to 17.98, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 12.12, graph 0 to 14.08, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 40.9, graph 0 to 41.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 6.84, graph 0 to 7.14, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 9.4, graph 0 to 9.72, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 36 rect from 3.7, graph 0 to 4.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 37 rect from 5.3, graph 0 to 5.82, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 38 rect from 383.82, graph 0 to 396.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 39 rect from 342.24, graph 0 to 344.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 40 rect from 327.94, graph 0 to 331.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 41 rect from 313.04, graph 0 to 316.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 42 rect from 356.5, graph 0 to 358.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 43 rect from 297.04, graph 0 to 300.92, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 44 rect from 370.54, graph 0 to 372.56, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 45 rect from 279.76, graph 0 to 283.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 260.56, graph 0 to 263.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 138.94, graph 0 to 183.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 286.56, graph 0 to 295.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 303.34, graph 0 to 311.42, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 267.9, graph 0 to 276.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 318.78, graph 0 to 326.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 0.42, graph 0 to 59.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 196.98, graph 0 to 209.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 246.56, graph 0 to 256.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 333.2, graph 0 to 340.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 346.96, graph 0 to 354.2, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 238.2, graph 0 to 241.12, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 220.18, graph 0 to 230.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 360.96, graph 0 to 368.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 374.82, graph 0 to 381.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 73.36, graph 0 to 84.7, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 59.98, graph 0 to 73.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 344.52, graph 0 to 345.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 85.32, graph 0 to 95.62, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 184.02, graph 0 to 196.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 212.54, graph 0 to 220.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 95.66, graph 0 to 118.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 358.78, graph 0 to 359.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 231.06, graph 0 to 238.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 372.86, graph 0 to 373.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 241.18, graph 0 to 246.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 264, graph 0 to 267.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 396.76, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 210, graph 0 to 211.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 119.32, graph 0 to 138.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 283.54, graph 0 to 286.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 359.34, graph 0 to 360.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 256.22, graph 0 to 260.54, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 373.32, graph 0 to 374.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 368.14, graph 0 to 370.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 331.28, graph 0 to 333.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 316.68, graph 0 to 318.72, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 345.26, graph 0 to 346.9, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 300.96, graph 0 to 303.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 354.26, graph 0 to 356.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 276.88, graph 0 to 279.72, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 381.64, graph 0 to 383.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 295.16, graph 0 to 297.02, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 84.94, graph 0 to 85.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 341.46, graph 0 to 341.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 340.5, graph 0 to 341.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 311.48, graph 0 to 313, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 93 rect from 326.46, graph 0 to 327.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 94 rect from 211.98, graph 0 to 212.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 95 rect from 327.34, graph 0 to 327.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_C [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_p_C.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_C.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set ylabel 'p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_p_D.csv' using 1:($3*0.001) with lines lw 1.5 lc rgb '#d62728' title 'baseline (nominal)', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_D.csv' using 1:($5*0.001) with lines lw 1.5 lc rgb '#1f77b4' title 'final model', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_D.csv' using 1:($2*0.001) every 34 with points pt 7 ps 0.2 lc rgb '#000000' title 'measured'
set object 1 rect from 299.48, graph 0 to 310.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 2 rect from 315.28, graph 0 to 324.8, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 3 rect from 282.08, graph 0 to 294.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 4 rect from 330, graph 0 to 338.62, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 5 rect from 344.02, graph 0 to 352.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 6 rect from 262.56, graph 0 to 276.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 7 rect from 358.24, graph 0 to 366.5, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 8 rect from 372.3, graph 0 to 379.74, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 9 rect from 239.92, graph 0 to 257.22, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 10 rect from 47.5, graph 0 to 80.36, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 11 rect from 211.64, graph 0 to 234.32, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 12 rect from 171.44, graph 0 to 204.62, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 13 rect from 95.56, graph 0 to 159.88, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 14 rect from 379.78, graph 0 to 400, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 15 rect from 366.54, graph 0 to 372.28, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 16 rect from 294.06, graph 0 to 299.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 17 rect from 352.56, graph 0 to 358.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 18 rect from 276.62, graph 0 to 282.06, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 19 rect from 310.06, graph 0 to 315.26, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 20 rect from 324.82, graph 0 to 329.96, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 21 rect from 338.66, graph 0 to 344, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 22 rect from 257.26, graph 0 to 262.54, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 23 rect from 234.38, graph 0 to 239.9, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 24 rect from 204.72, graph 0 to 211.62, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 25 rect from 80.42, graph 0 to 95.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 26 rect from 160.08, graph 0 to 171.4, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 27 rect from 40.64, graph 0 to 41.58, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 28 rect from 41.86, graph 0 to 42.78, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 29 rect from 46.12, graph 0 to 47.2, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 30 rect from 44.8, graph 0 to 45.78, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 31 rect from 43.78, graph 0 to 44.68, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 32 rect from 42.88, graph 0 to 43.46, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 33 rect from 40.14, graph 0 to 40.52, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 34 rect from 27.72, graph 0 to 28.02, graph 1 fc rgb '#ffd0d0' fs solid 0.5 noborder behind
set object 35 rect from 287.24, graph 0 to 289.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 36 rect from 304.04, graph 0 to 306.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 37 rect from 363.14, graph 0 to 375.16, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 38 rect from 0.48, graph 0 to 66.12, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 39 rect from 268.52, graph 0 to 271.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 40 rect from 349.22, graph 0 to 351.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 41 rect from 319.36, graph 0 to 321.3, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 42 rect from 351.78, graph 0 to 361.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 43 rect from 333.72, graph 0 to 335.5, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 44 rect from 246.92, graph 0 to 249.98, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 45 rect from 347.42, graph 0 to 349.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 46 rect from 377.02, graph 0 to 378.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 47 rect from 339.84, graph 0 to 347.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 48 rect from 375.18, graph 0 to 377, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 49 rect from 325.88, graph 0 to 333.68, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 50 rect from 361.4, graph 0 to 363.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 51 rect from 335.54, graph 0 to 337.22, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 52 rect from 321.34, graph 0 to 322.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 53 rect from 189.82, graph 0 to 219.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 54 rect from 277.02, graph 0 to 287.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 55 rect from 311.08, graph 0 to 319.32, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 56 rect from 379.22, graph 0 to 385.38, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 57 rect from 98.8, graph 0 to 130.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 58 rect from 256.64, graph 0 to 268.48, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 59 rect from 294.88, graph 0 to 304, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 60 rect from 219.16, graph 0 to 224.36, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 61 rect from 306.14, graph 0 to 307.4, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 62 rect from 224.42, graph 0 to 246.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 63 rect from 385.5, graph 0 to 400, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 64 rect from 289.46, graph 0 to 290.62, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 65 rect from 250.02, graph 0 to 251.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 66 rect from 291.04, graph 0 to 292.64, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 67 rect from 251.44, graph 0 to 254.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 68 rect from 271.12, graph 0 to 272.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 69 rect from 307.9, graph 0 to 309.24, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 70 rect from 272.48, graph 0 to 274.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 71 rect from 323.3, graph 0 to 324.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 72 rect from 66.16, graph 0 to 73.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 73 rect from 178.28, graph 0 to 189.78, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 74 rect from 307.44, graph 0 to 307.88, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 75 rect from 322.82, graph 0 to 323.28, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 76 rect from 290.64, graph 0 to 291, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 77 rect from 131.7, graph 0 to 141.14, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 78 rect from 167.2, graph 0 to 178.08, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 79 rect from 337.26, graph 0 to 337.66, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 80 rect from 337.68, graph 0 to 338.94, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 81 rect from 80.78, graph 0 to 86.76, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 82 rect from 147.68, graph 0 to 166.84, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 83 rect from 272.16, graph 0 to 272.44, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 84 rect from 378.9, graph 0 to 379.18, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 85 rect from 87.42, graph 0 to 97.04, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 86 rect from 309.3, graph 0 to 310.96, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 87 rect from 292.72, graph 0 to 294.8, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 88 rect from 274.82, graph 0 to 276.82, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 89 rect from 74.2, graph 0 to 79.86, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 90 rect from 324.5, graph 0 to 325.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 91 rect from 130.84, graph 0 to 131.34, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 92 rect from 255.04, graph 0 to 256.58, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 93 rect from 131.38, graph 0 to 131.66, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 94 rect from 339, graph 0 to 339.72, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 95 rect from 86.82, graph 0 to 87.1, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 96 rect from 142.56, graph 0 to 144.74, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 97 rect from 145.36, graph 0 to 147.06, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set object 98 rect from 141.48, graph 0 to 142.12, graph 1 fc rgb '#c0d0ff' fs solid 0.6 noborder behind
set ylabel 'residual p_D [kPa]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_p_D.csv' using 1:($6*0.001) with lines lw 1 lc rgb '#d62728' title 'baseline (windows: red)', 'traces/FrictionIDMovesWithBiasCurr_lag0_p_D.csv' using 1:($7*0.001) with lines lw 1 lc rgb '#1f77b4' title 'final (windows left: blue)'
unset object
set xlabel 't [s]'
set ylabel 'z [mm]'
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_drive.csv' using 1:($2*1e3) with lines lw 1.2 lc rgb '#333333' title 'z of the drive (recorded)'
set xlabel 't [s]'
set ylabel 'valve [-]'
set yrange [-0.15:1.15]
set ytics ('closed' 0, 'open' 1)
plot 'traces/FrictionIDMovesWithBiasCurr_lag0_drive.csv' using 1:3 with steps lw 5 lc rgb '#9ecae1' title 'model valve state', keyentry title '(no valve command recorded)'
set autoscale y
set ytics autofreq
unset multiplot
