set terminal pngcairo size 1150,600 font "sans,11"
# docs/PHYSICS.md's plot. From the build directory:
#   SINGLETRACK_BENCHMARK_CSV=benchmark.csv ./physics_tests
#   gnuplot -e "measured='benchmark.csv'; paper='benchmark.csv.paper.csv'" \
#     ../tools/plots/benchmark_eigenvalues.gp      (writes ../docs/physics_benchmark_eigenvalues.png)
set output "../docs/physics_benchmark_eigenvalues.png"
set datafile separator ","
set key outside right top
set grid
set xlabel "forward speed v (m/s)"
set ylabel "eigenvalue (1/s)"
set title "Meijaard et al. (2007) benchmark bicycle: lateral eigenvalues, paper (lines) and simulated (points)"
set xrange [2.5:9.5]
set yrange [-4:10.5]
set arrow from 4.292382,-4 to 4.292382,10.5 nohead dt 2 lc rgb "gray40"
set arrow from 6.024262,-4 to 6.024262,10.5 nohead dt 2 lc rgb "gray40"
set label "v_w = 4.29" at 4.33,9.8
set label "v_c = 6.02" at 6.06,9.8
plot paper every ::1 using 1:2 with lines lw 2 lc rgb "#1f77b4" title "weave, real part (paper)", \
     paper using 1:3 with lines lw 2 lc rgb "#2ca02c" title "weave, frequency (paper)", \
     paper using 1:4 with lines lw 2 lc rgb "#d62728" title "capsize (paper)", \
     measured using 1:2 with points pt 7 ps 1.3 lc rgb "#1f77b4" title "weave, real part (simulated)", \
     measured using 1:3 with points pt 5 ps 1.3 lc rgb "#2ca02c" title "weave, frequency (simulated)", \
     measured every ::4 using 1:4 with points pt 9 ps 1.5 lc rgb "#d62728" title "capsize (simulated, v >= 5)"
