# Slow, dense corridor pass for map building (spanbench map): over the line axis, 10 m above
# the highest wire, 10 km/h, no faults.
name: mapping
pattern: corridor
side: left
lateral_offset_m: 0
height_offset_m: 10
speed_kmh: 10
max_accel_mps2: 0.5
first_tower: 0
last_tower: -1
lead_m: 30
smoothing_m: 40
seed: 1
