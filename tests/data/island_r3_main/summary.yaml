scene: "island"
run_id: "island-1-6979"
cycles_analyzed: 11
first_cycle: 0
last_cycle: 200
from_cycle: 0
burn_in_states: 0
dropped: 0
states_published: 11
states_received: 11
states_analysed: 11
states_lost: 0
states_unanalysed: 0
end_of_run_seen: false
rejected: 0
other_run_messages: 0
rows: 3
mean_tension: 0.384877024436
mean_tension_sem: 0.0510851006335
mean_tension_tau_int: 0.366318917638
bulk_tension: 0.405023383996
bulk_tension_sem: 0.0602432928887
tension_positive_fraction: 0.966060606061
tension_positive_fraction_sem: 0.0298567691375
tension_fd_max_abs_diff: 1.10034269904e-07
tension_fd_mean_abs_diff: 5.91452045167e-08
tension_fd_junctions: 802
tension_fd_unconverged: 0
hexagon_fraction: 0.3125
polygon_fraction:
  4: 0.289772727273
  5: 0.255681818182
  6: 0.3125
  7: 0.142045454545
area_ratio:
  4: 0.731833453106
  5: 0.891754427994
  6: 1.14724937351
  7: 1.41795316356
interior_cells: 14.1818181818
interior_hexagon_fraction: 0.448717948718
interior_polygon_fraction:
  4: 0.166666666667
  5: 0.192307692308
  6: 0.448717948718
  7: 0.192307692308
junction_removals_per_cell_per_1000: .nan
t1_per_cell_per_1000: .nan
shape_index: 3.96579201713
shape_index_sd: 0.18094933121
lewis_slope: 0.231385407688
lewis_slope_err: 0.0184150365423
lewis_intercept: -0.225422137742
lewis_classes: 4
edge_traction: 0.00253975176744
center_row: 3
center_traction: 0.000227742656907
center_traction_sem: 8.8594692371e-05
center_stress: 0.00349050497534
center_stress_sem: 0.000357465341672
center_tension: 0.425388970444
center_tension_sem: 0.0597302307272
edge_cos2theta: -0.715589353234
edge_cos2theta_sem: 0.0380440052517
edge_abscos: 0.262861083482
edge_abscos_sem: 0.0261929118176
edge_aspect: 1.45645055339
edge_aspect_sem: 0.0498597940758
k0_hexagon: 0.302222793325
k0_effective: 0.283675995902
cycles_per_state: 20
mean_tension_tau_int_states: 0.366318917638
mean_tension_tau_int_cycles: 7.32637835276
mean_tension_burn_in_states: 0
mean_tension_burn_in_cycle: -1
mean_tension_burn_in_z: .nan
mean_tension_stationarity_z: .nan
edge_traction_sem: 0.000268038866767
edge_traction_tau_int_states: 0.371736934135
edge_traction_tau_int_cycles: 7.4347386827
edge_traction_burn_in_states: 0
edge_traction_burn_in_cycle: -1
edge_traction_burn_in_z: .nan
edge_traction_stationarity_z: .nan
center_stress_tau_int_states: 0.777590075936
center_stress_tau_int_cycles: 15.5518015187
center_stress_burn_in_states: 0
center_stress_burn_in_cycle: -1
center_stress_burn_in_z: .nan
center_stress_stationarity_z: .nan
center_tension_tau_int_states: 0.438049062206
center_tension_tau_int_cycles: 8.76098124412
center_tension_burn_in_states: 0
center_tension_burn_in_cycle: -1
center_tension_burn_in_z: .nan
center_tension_stationarity_z: .nan
hexagon_fraction_sem: 0.0297957059139
hexagon_fraction_tau_int_states: 0.445454545455
hexagon_fraction_tau_int_cycles: 8.90909090909
hexagon_fraction_burn_in_states: 0
hexagon_fraction_burn_in_cycle: -1
hexagon_fraction_burn_in_z: .nan
hexagon_fraction_stationarity_z: .nan
edge_abscos_tau_int_states: 0.829447600947
edge_abscos_tau_int_cycles: 16.5889520189
edge_abscos_burn_in_states: 0
edge_abscos_burn_in_cycle: -1
edge_abscos_burn_in_z: .nan
edge_abscos_stationarity_z: .nan
suggested_from_cycle: -1
warnings:
- "mean_tension: 11 states are too few to check the burn-in (MSER-5 needs 20)"
- "edge_traction: 11 states are too few to check the burn-in (MSER-5 needs 20)"
- "center_stress: window of 11 states is shorter than 20 autocorrelation times (tau_int 0.778 states =
  15.6 cycles)"
- "center_stress: 11 states are too few to check the burn-in (MSER-5 needs 20)"
- "center_tension: 11 states are too few to check the burn-in (MSER-5 needs 20)"
- "hexagon_fraction: 11 states are too few to check the burn-in (MSER-5 needs 20)"
- "edge_abscos: window of 10 states is shorter than 20 autocorrelation times (tau_int 0.829 states = 16.6
  cycles)"
- "edge_abscos: 10 states are too few to check the burn-in (MSER-5 needs 20)"
provenance:
  program: "analysis_node"
  version: "60905d2"
  input: "file://island_r3_v1.lcmlog.v1?mode=r&speed=0, channels EPI_STATE and EPI_PARAMS"
  options:
    from_cycle: 0
    split_revisions: false
  revisions_in_window: 1
  revisions:
  - revision: 0
    states: 11
    first_cycle: 0
    last_cycle: 200
    config_sha256: "5694e32712ec5c60ed142506ddfe8a3d10b0a28b961961019af05fb6d7fee565"
    config: |
      scene:
        type: island
        nx: 16
        ny: 16
        zeta: 1
        width: 10
        radius: 3
        release_cycle: 100
        overrides: []
      params:
        J: 0.375
        K: 0.45
        lambda: 0.5
        a0: 1
        chi: 0.005
        dr: 0.1
        c: 400
        s: 0.001
        gamma: 0.1
        rho: 0.05
        h0: 0.01
        A1: 0.8
        dt: 1
        m: 50
      substrate:
        enabled: true
        contours: false
        integrator: exact
      run:
        cycles: 200
        seed: 1
        publish_every: 20
        params_every: 100
        anneal_cycles: 0
        anneal_chi: 0.07
        mc_order: uniform
        mc_block: 4096
        progress_every: 5
      lcm:
        url:
        prefix: EPI_
