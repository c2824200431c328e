# The plots of docs/performance.md, from the tables softlight_compare --out DIR writes.
#   gnuplot -e "data='DIR'; out='docs/perf'" bench/compare/plots.gp
# Each table has a header line starting with '#' and NaN where a path has no figure.
if (!exists("data")) data = "."
if (!exists("out")) out = "."

set terminal pngcairo size 900,560 enhanced font ",11"
set datafile missing "NaN"
set grid
set key top left
set ylabel "median frame time (ms)"
set logscale y
set format y "%g"

softlight = "#1f77b4"
mesa = "#d62728"
api = "#2ca02c"

# Frame time against triangle count, 1920 x 1080, 8 lights. Scenes differ in more than
# their triangle count (S5 overdraws four layers), so each point carries its name.
set output out."/frame_time_vs_triangles.png"
set title "Frame time vs triangles drawn (1920x1080, 8 lights)"
set xlabel "triangles per frame"
set logscale x
set format x "10^{%T}"
plot data."/triangles.dat" using 2:($3 == 1 ? $4 : 1/0) with linespoints lw 2 pt 7 lc rgb softlight title "softlight, per-pixel", \
     "" using 2:($3 == 1 ? $5 : 1/0) with linespoints lw 2 pt 7 lc rgb mesa title "llvmpipe, per-pixel (GLSL)", \
     "" using 2:($3 == 0 ? $4 : 1/0) with linespoints lw 2 pt 5 dt 2 lc rgb softlight title "softlight, per-vertex", \
     "" using 2:($3 == 0 ? $5 : 1/0) with linespoints lw 2 pt 5 dt 2 lc rgb mesa title "llvmpipe, per-vertex", \
     "" using 2:5:1 with labels offset 0,1 notitle

# Frame time against pixel count: S1 at three sizes.
set output out."/frame_time_vs_pixels.png"
set title "Frame time vs pixels (S1: 4 spheres, 8 lights, per-pixel)"
set xlabel "pixels (millions)"
set format x "%g"
set xrange [0.5:12]
plot data."/pixels.dat" using ($2 / 1e6):3 with linespoints lw 2 pt 7 lc rgb softlight title "softlight", \
     "" using ($2 / 1e6):4 with linespoints lw 2 pt 7 lc rgb mesa title "llvmpipe", \
     "" using ($2 / 1e6):4:1 with labels offset 0,1 notitle

# Frame time against light count: S1 with 0..8 lights through GL, up to 32 through the
# C++ API (GL has 8 lights).
set output out."/frame_time_vs_lights.png"
set title "Frame time vs lights (S1, 1920x1080, per-pixel)"
set xlabel "lights"
unset logscale x
unset logscale y
set yrange [0:*]
set xtics (0, 1, 4, 8, 16, 32)
set xrange [-1:33]
plot data."/lights.dat" using 1:2 with linespoints lw 2 pt 7 lc rgb softlight title "softlight GL", \
     "" using 1:3 with linespoints lw 2 pt 7 lc rgb mesa title "llvmpipe", \
     "" using 1:4 with linespoints lw 2 pt 5 dt 2 lc rgb api title "softlight C++ API"
