# fig2d.gp - Fig. 2d: mean junctional tension against K at J = 0.375, one series per zip
# variant of the spec (basal layer off, or on at the given h0 and s), with K0 of Eq. 24.
load plots."/lib.gp"
if (!exists("J")) J = 0.375
if (!exists("a0")) a0 = 1.0
if (!exists("zeta")) zeta = 1.0
K0 = sqrt((6.0 / 4) / tan(pi / 6) / (4 * a0 * zeta)) * J
# the variants, as the spec's zip group lists them (the zip group varies fastest, so the
# points of variant v are every 4th line from v; sel checks the values as well)
array en[4] = ["false", "true", "true", "true"]
array h0[4] = [0.01, 0.01, 0.02, 0.01]
array ss[4] = [0.001, 0.001, 0.001, 0.002]
sel(v, c) = strcol("substrate.enabled") eq en[v] && column("params.h0") == h0[v] && column("params.s") == ss[v] ? column(c) : NaN
vlabel(v) = en[v] eq "false" ? "no basal layer" : sprintf("basal layer, h_0 = %g, s = %g", h0[v], ss[v])
set title title."\n{/*0.8 ".units_text."}"
set xlabel "contractility K"
set ylabel "mean junctional tension (energy / length)"
set xzeroaxis ls 9
set arrow from K0, graph 0 to K0, graph 1 nohead ls 9
set label sprintf("Eq. 24, hexagons: K_0 = %.3f", K0) at K0, graph 0.93 offset 0.5, 0
set key bottom right
plot for [v = 1:4] points every 4::(v - 1) using "params.K":(sel(v, "mean_tension")):"mean_tension_sem" with yerrorlines title vlabel(v)
