scene: "island"
run_id: "fixed-island-r5"
instance: "c6801a849c16061c"
cycles_analyzed: 6
first_cycle: 0
last_cycle: 100
from_cycle: 0
burn_in_states: 0
dropped: 0
states_published: 6
states_received: 6
states_analysed: 6
states_lost: 0
states_unanalysed: 0
end_of_run_seen: false
rejected: 0
other_run_messages: 0
rows: 5
mean_tension: 0.433802864745
mean_tension_sem: 0.0975194295614
mean_tension_tau_int: 0.324259154995
bulk_tension: 0.453835511201
bulk_tension_sem: 0.107252313266
tension_positive_fraction: 0.885193820132
tension_positive_fraction_sem: 0.0422567899783
tension_fd_max_abs_diff: 1.08769707241e-07
tension_fd_mean_abs_diff: 6.09072559754e-08
tension_fd_junctions: 583
tension_fd_unconverged: 0
hexagon_fraction: 0.264583333333
polygon_fraction:
  4: 0.2875
  5: 0.28125
  6: 0.264583333333
  7: 0.145833333333
  8: 0.0208333333333
area_ratio:
  4: 0.880675969176
  5: 0.872702687799
  6: 1.06912116576
  7: 1.28710816486
  8: 1.47758938087
interior_cells: 50.3333333333
interior_hexagon_fraction: 0.281456953642
interior_polygon_fraction:
  4: 0.238410596026
  5: 0.245033112583
  6: 0.281456953642
  7: 0.201986754967
  8: 0.0331125827815
junction_removals_per_cell_per_1000: 6.125
t1_per_cell_per_1000: 2.375
shape_index: 3.9857826812
shape_index_sd: 0.132139065179
lewis_slope: 0.160823230046
lewis_slope_err: 0.0245913382475
lewis_intercept: 0.152500093418
lewis_classes: 5
edge_traction: 0.00234643279346
center_row: 5
center_traction: 0.000107608294911
center_traction_sem: 8.11544606648e-05
center_stress: 0.00293494420483
center_stress_sem: 0.000612864353193
center_tension: 0.450438292641
center_tension_sem: 0.1131608026
edge_cos2theta: -0.232672383208
edge_cos2theta_sem: 0.057415055743
edge_abscos: 0.534949806077
edge_abscos_sem: 0.029642497058
edge_aspect: 1.28594143087
edge_aspect_sem: 0.059196748576
k0_hexagon: 0.302222793325
k0_effective: 0.282253221006
cycles_per_state: 20
mean_tension_tau_int_states: 0.324259154995
mean_tension_tau_int_cycles: 6.48518309989
mean_tension_burn_in_states: 0
mean_tension_burn_in_cycle: -1
mean_tension_burn_in_z: .nan
mean_tension_stationarity_z: .nan
edge_traction_sem: 0.000446512621959
edge_traction_tau_int_states: 0.266891950869
edge_traction_tau_int_cycles: 5.33783901737
edge_traction_burn_in_states: 0
edge_traction_burn_in_cycle: -1
edge_traction_burn_in_z: .nan
edge_traction_stationarity_z: .nan
center_stress_tau_int_states: 0.29384535514
center_stress_tau_int_cycles: 5.87690710281
center_stress_burn_in_states: 0
center_stress_burn_in_cycle: -1
center_stress_burn_in_z: .nan
center_stress_stationarity_z: .nan
center_tension_tau_int_states: 0.200502783231
center_tension_tau_int_cycles: 4.01005566462
center_tension_burn_in_states: 0
center_tension_burn_in_cycle: -1
center_tension_burn_in_z: .nan
center_tension_stationarity_z: .nan
hexagon_fraction_sem: 0.0487176412074
hexagon_fraction_tau_int_states: 0.322615056385
hexagon_fraction_tau_int_cycles: 6.4523011277
hexagon_fraction_burn_in_states: 0
hexagon_fraction_burn_in_cycle: -1
hexagon_fraction_burn_in_z: .nan
hexagon_fraction_stationarity_z: .nan
edge_abscos_tau_int_states: 0.324603315941
edge_abscos_tau_int_cycles: 6.49206631882
edge_abscos_burn_in_states: 0
edge_abscos_burn_in_cycle: -1
edge_abscos_burn_in_z: .nan
edge_abscos_stationarity_z: .nan
suggested_from_cycle: -1
warnings:
- "mean_tension: window of 6 states is shorter than 20 autocorrelation times (tau_int 0.324 states = 6.49
  cycles)"
- "mean_tension: 6 states are too few to check the burn-in (MSER-5 needs 20)"
- "edge_traction: 6 states are too few to check the burn-in (MSER-5 needs 20)"
- "center_stress: 6 states are too few to check the burn-in (MSER-5 needs 20)"
- "center_tension: 6 states are too few to check the burn-in (MSER-5 needs 20)"
- "hexagon_fraction: window of 6 states is shorter than 20 autocorrelation times (tau_int 0.323 states
  = 6.45 cycles)"
- "hexagon_fraction: 6 states are too few to check the burn-in (MSER-5 needs 20)"
- "edge_abscos: window of 5 states is shorter than 20 autocorrelation times (tau_int 0.325 states = 6.49
  cycles)"
- "edge_abscos: 5 states are too few to check the burn-in (MSER-5 needs 20)"
provenance:
  program: "analysis_node"
  options:
    from_cycle: 0
    split_revisions: false
  revisions_in_window: 1
  revisions:
  - revision: 0
    states: 6
    first_cycle: 0
    last_cycle: 100
    config_sha256: "1e63454a6508a7699a817e67cd7a2f4bc84c5b93acb16a4f76f944d33932eb3b"
    config: |
      scene:
        type: island
        nx: 16
        ny: 16
        zeta: 1
        width: 10
        radius: 5
        release_cycle: 100
        overrides: []
      params:
        J: 0.375
        K: 0.45
        lambda: 0.5
        a0: 1
        chi: 0.05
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
        cycles: 100
        seed: 7
        publish_every: 20
        params_every: 100
        anneal_cycles: 0
        anneal_chi: 0.07
        anneal_substrate: wait
        sample_from: 0
        mc_order: uniform
        mc_block: 4096
        progress_every: 5
        id: fixed-island-r5
      lcm:
        url:
        prefix: EPI_
