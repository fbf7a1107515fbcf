# ADIS16448 as in EuRoC / Kalibr (continuous-time densities).
name: adis16448
rate_hz: 200
gyroscope_noise_density: 1.6968e-4      # rad/s/√Hz
gyroscope_random_walk: 1.9393e-5        # rad/s²/√Hz
accelerometer_noise_density: 2.0e-3     # m/s²/√Hz
accelerometer_random_walk: 3.0e-3       # m/s³/√Hz
vibration_multiplier: 1.0               # 5–10 for a vibrating airframe
gravity_mps2: 9.80665
T_body_imu:
  translation_m: [0, 0, 0]
  rpy_deg: [0, 0, 0]
