# The demo's inspection pass: towers 0-2 of the corridor (the paper's areas A tower, B span,
# C tower, D span, E tower) at 36 km/h (10 m/s) cruise, beside the outer phase and below it.
name: inspect_three_towers
pattern: inspection
side: left
lateral_offset_m: 15       # from the outer phase
height_offset_m: -5        # from that conductor's catenary
speed_kmh: 36
max_accel_mps2: 1.0        # the ramps take 10 s each, scored apart from cruise
start_hold_s: 5            # held still at the start point first: the IMU's static alignment
                           # (FAST-LIO2 averages its first 10 scans, ~1 s, assumed at rest);
                           # the experiments do not score it
first_tower: 0
last_tower: 2
lead_m: 20
smoothing_m: 40
tilt_with_acceleration: true
seed: 1
faults:
  dropout_rate: 0.02
  outlier_rate: 0.0005
