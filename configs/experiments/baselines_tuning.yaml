# The baselines' tuning budget: every baseline's main knob at half, the shipped value and twice
# it (ndt's cell, gicp's correspondence distance, csm's and imu_csm's search half-width, secant's
# wire gate, lio's plane neighbourhood), on the project's own presets only (the default world
# and the 220 kV forest), the demo's realistic pass (36 km/h, towers 0-2, `paper` map). Never
# tuned on sampled worlds: what a user would do with the presets the project ships.
# docs/methods.md ("Tuning budget") reads its page.
name: baselines_tuning
sensor: configs/sensors/vlp16.yaml
imu: configs/imus/adis16448.yaml
conditions: configs/conditions/default.yaml
mapping_flight: configs/flights/mapping_three_towers.yaml
flight: configs/flights/inspect_three_towers.yaml
localizer_configs: configs/localizer
map_content: paper
map_noise_m: 0.02
map_noise_deg: 0.05
frames: -1
snapshot_frame: -1
methods:
  - ndt
  - {name: ndt_cell_1m, method: ndt, set: {ndt: {resolution_m: 1.0}}}
  - {name: ndt_cell_4m, method: ndt, set: {ndt: {resolution_m: 4.0}}}
  - gicp
  - {name: gicp_corr_1m, method: gicp, set: {gicp: {max_correspondence_m: 1.0}}}
  - {name: gicp_corr_4m, method: gicp, set: {gicp: {max_correspondence_m: 4.0}}}
  - csm
  - {name: csm_window_1_5m, method: csm, set: {csm: {window_xy_m: 1.5}}}
  - {name: csm_window_6m, method: csm, set: {csm: {window_xy_m: 6.0}}}
  - imu_csm
  - {name: imu_csm_window_1_5m, method: imu_csm, set: {csm: {window_xy_m: 1.5}}}
  - {name: imu_csm_window_6m, method: imu_csm, set: {csm: {window_xy_m: 6.0}}}
  - secant
  - {name: secant_gate_1_5m, method: secant, set: {secant: {gate_m: 1.5}}}
  - {name: secant_gate_6m, method: secant, set: {secant: {gate_m: 6.0}}}
  - lio
  - name: lio_neighbours_1_1m
    method: lio
    set: {measurement: {max_neighbour_distance_m: 1.1}}
  - name: lio_neighbours_4_4m
    method: lio
    set: {measurement: {max_neighbour_distance_m: 4.4}}
grid:
  world: [worlds/presets/default.yaml, worlds/presets/forest_220kv.yaml]
