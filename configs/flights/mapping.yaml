# Slow, dense pass along the whole corridor for map building (spanbench map): beside the outer
# phase and below the conductors, so that the upper rings cross every wire twice per scan and
# the crossings sweep each span end to end as the UAV advances. No faults.
name: mapping
pattern: inspection
side: left
lateral_offset_m: 20
height_offset_m: -6
speed_kmh: 10
max_accel_mps2: 0.5
first_tower: 0
last_tower: -1
lead_m: 30
smoothing_m: 40
tilt_with_acceleration: true
seed: 1
