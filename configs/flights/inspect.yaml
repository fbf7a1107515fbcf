# Inspection pass beside the outer phase, 5 m below the conductors, 20 km/h.
name: inspect
pattern: inspection
side: left
lateral_offset_m: 15
height_offset_m: -5
speed_kmh: 20
max_accel_mps2: 1.0
hover_at_towers_s: 0
first_tower: 0
last_tower: -1
lead_m: 20
smoothing_m: 40
seed: 1
faults:
  dropout_rate: 0.02
  outlier_rate: 0.0005
  frame_loss_rate: 0.0
  missing_fraction: 0.0
