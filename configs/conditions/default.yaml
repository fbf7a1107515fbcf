# Realistic conditions for an ADIS16448 on a multirotor with an unsynchronised VLP-16, mapping
# on a cool still morning and inspecting a loaded line in a light breeze. σ values are drawn
# per flight seed (docs/sim-model.md "Conditions"). Sources next to each value; where the figure
# is an assumption rather than a citation, the comment says so.
name: default
imu:
  # ADIS16448 data sheet (Analog Devices, Rev. H), Table 1, gyroscopes: initial bias error
  # ±1σ 0.2 °/s (an unknown turn-on bias, before the user's on-ground null).
  gyro_bias_sigma_dps: 0.2
  # ADIS16448 data sheet Rev. H, Table 1, accelerometers: initial bias error ±1σ 16 mg.
  accel_bias_sigma_mg: 16
  # ADIS16448 data sheet Rev. H, Table 1: sensitivity tolerance ±1 % (gyro and accelerometer,
  # taken as 1σ).
  gyro_scale_sigma_pct: 1.0
  accel_scale_sigma_pct: 1.0
  # ADIS16448 data sheet Rev. H, Table 1: misalignment axis to axis ±0.05° (gyro), ±0.2°
  # (accelerometer), taken as 1σ of a small rotation of each triad.
  gyro_misalignment_sigma_deg: 0.05
  accel_misalignment_sigma_deg: 0.2
  # ADIS16448 data sheet Rev. H, Table 1: linear acceleration effect on bias 0.015 °/s/g
  # (1σ; the same figure ADI quotes for the ADIS16445, ez.analog.com thread 20782).
  gyro_g_sensitivity_dps_per_g: 0.015
  # ADIS16448 data sheet Rev. H, "Digital Processing": 819.2 SPS internal sample rate,
  # SMPL_PRD averaging/decimation by 2^N: 4 samples per output at ~200 Hz.
  internal_rate_hz: 819.2
clock:
  # No hardware sync (no PPS/PTP): millisecond offsets between host-stamped sensors are the
  # usual case (Furgale, Rehder, Siegwart, "Unified temporal and spatial calibration for
  # multi-sensor systems", IROS 2013, the Kalibr paper). 5 ms and 0.1 ms jitter are assumed.
  imu_offset_ms: 5
  imu_jitter_ms: 0.1
mounting:
  # ADIS16448 data sheet Rev. H, Table 1: axis to frame (package) alignment ±0.5°; the
  # translation (lever arm known to 5 mm from the CAD drawing) is an assumption.
  rotation_sigma_deg: 0.5
  translation_sigma_mm: 5
conductors:
  # The world's sag holds at +10 °C without wind: the everyday-condition reference of sag
  # tables (Kiessling et al., Overhead Power Lines, Springer 2003, ch. 14; an assumption for
  # the generated worlds, which do not say).
  reference_temperature_c: 10
  # ISO 2533 standard atmosphere at sea level.
  air_density_kgpm3: 1.225
  # EN 50341-1:2012 §4.4.1.2 / IEC 60826:2017 §7.2.3.1: drag factor 1.0 for stranded
  # conductors (gust response factor G_c = 1: mean wind).
  drag_coefficient: 1.0
  # Slow sway about the blow-out in the gusts (docs/sim-model.md "Conditions"): each wire a
  # rigid pendulum about its chord, period 2π√(0.8·sag/g): ~6 s for 11 m of sag, within 2 % of
  # a shallow cable's first out-of-plane mode 2L/√(H/m) (Irvine, Cable Structures, MIT Press
  # 1981, ch. 2), driven by the uav block's Dryden gusts averaged over the span and damped by
  # the relative wind's drag.
  sway: true
  # Suspension strings swing on their conductors' wind load against their weight, ψ =
  # atan(H/V) over the wind and weight spans (the swing-angle check of IEC 60826 / EN 50341-1,
  # the string's own weight and wind left out): at 5 m/s ≈ 1.5°, a 2.5 m 220 kV string's clamp
  # 6 cm sideways.
  insulator_swing: true
mapping:
  # Early morning survey: conductor near ambient, calm (Beaufort 1, 0.3–1.5 m/s).
  conductor_temperature_c: 10
  wind_speed_mps: 1
  wind_from_deg: 200
  vegetation_growth_months: 0  # the world as generated is this survey's vegetation
inspection:
  # Afternoon under load: +20 K on the mapping flight (IEEE 738-2012 Annex B example:
  # a loaded ACSR conductor runs tens of kelvin above ambient); the issue's 20 K example.
  conductor_temperature_c: 30
  # Light breeze, Beaufort 3 (3.4–5.4 m/s, WMO), from SSW (prevailing in central Europe).
  wind_speed_mps: 5
  wind_from_deg: 200
  # Months of tree growth since the mapping survey (vegetation_growth: below). 0 keeps the
  # demo's recordings; a yearly inspection cycle would be 12.
  vegetation_growth_months: 0
returns:
  # How the echo's energy E (returns.hpp: Σ w·ρ·cosθ·(100 m/r)², detection threshold 0.1) acts
  # on the range and intensity (docs/sim-model.md "Returns and porous crowns").
  # Range precision of a pulsed ranger is 1/SNR-limited, SNR ∝ √E in the shot-noise limit:
  # σ_r = σ_0·√(E_ref/E), σ_0 the datasheet's 3 cm. Empirical σ_r ∝ I^-0.5 on laser scanners:
  # Wujanz et al., ISPRS J. Photogramm. 125 (2017); Schmitz et al., Sensors 19:1466 (2019).
  # E_ref = 1 (a 10 % target at 32 m, 30 % at 55 m) is assumed: the datasheet's typical value
  # for the bulk of the returns; at the threshold σ is √10 = 3.2 times it.
  range_noise_reference_energy: 1.0
  range_noise_max_factor: 4
  # Leading-edge walk: weaker echoes cross the discriminator threshold later (Kilpelä, Pulsed
  # time-of-flight laser range finder techniques, Univ. Oulu 2004, ch. 2). Velodyne corrects
  # it per laser in the factory calibration; the residual is assumed to stay within the
  # datasheet's ±3 cm: 3 cm at the threshold, 0 at E_ref.
  range_walk_m: 0.03
  # Single-ray mode: a wire is detected with the probability d/w of the footprint it covers
  # (docs/physical-defaults.md "Thin wires"; divergence mode gets this from its sub-rays).
  wire_beam_fraction: true
  # Amplitude noise is 1/SNR, growing as √(E_ref/E) like the range; the timing jitter
  # σ_t = t_rise/SNR (Kilpelä 2004) gives SNR = 20 for σ_0 = 3 cm with a 4 ns rise time
  # (assumed), i.e. 5 %.
  intensity_noise_pct: 5
  # docs/physical-defaults.md's 905 nm ranges (conductor 0.4–0.6, steel 0.25–0.40) span ±20–25 %
  # about the class values: a lognormal σ of 15 % per object.
  albedo_spread_pct: 15
vegetation:
  # Porous crowns, Beer–Lambert gap fraction exp(−G·LAD·ℓ) over a chord ℓ (Nilson, Agric.
  # Meteorol. 8, 1971; Ross, The Radiation Regime and Architecture of Plant Stands, 1981).
  # G = 0.5: spherical leaf angle distribution. LAD 0.6 m²/m³: a leaf-on broadleaf crown of
  # LAI ~5 (temperate deciduous stands 3–6: Bréda, J. Exp. Bot. 54, 2003) over ~8 m of depth.
  leaf_area_density_m2pm3: 0.6
  leaf_projection_g: 0.5
vegetation_growth:
  # Between the survey and a flight every tree grows (worlds/vegetation.hpp): the apex rises,
  # the crown base widens. 0.6 m a year: the Arbor Day Foundation's "fast" growth class
  # (25 in = 0.64 m a year or more), the pioneer trees that recolonise a cleared right of way.
  height_m_per_year: 0.6
  # Assumed: the crown keeps the generator's shape (base radius 0.22 of the height).
  crown_radius_m_per_year: 0.13
uav:
  # How both flights are flown (docs/sim-model.md "Flight control and wind"). The mean wind is the
  # flight's `wind_speed_mps` / `wind_from_deg` above: the same air that blows the conductors out.
  model: multirotor
  # A waypoint autopilot (PX4 missions, DJI Pilot 2 waypoint routes) flies straight legs between
  # the waypoints a pilot puts at the towers; following the sag needs a line-tracking sensor
  # loop that inspection autopilots do not fly. The legs keep the flight's offsets at the towers.
  height_policy: straight
  # The camera/LiDAR looks at the line: the nose stays along it and the body rolls into a cross
  # wind (into_wind crabs by atan(cross/along air speed) instead).
  yaw_policy: along_line
  rate_hz: 500                   # integration and controller rate (PX4 runs mc_pos_control at 50-250 Hz)
  # PX4 v1.14 mc_pos_control defaults (MPC_XY_P, MPC_XY_VEL_P_ACC, _I_ACC, _D_ACC; MPC_Z_P,
  # MPC_Z_VEL_P_ACC, _I_ACC, _D_ACC).
  xy: {position_p: 0.95, velocity_p: 1.8, velocity_i: 0.4, velocity_d: 0.2}
  z: {position_p: 1.0, velocity_p: 4.0, velocity_i: 2.0, velocity_d: 0.0}
  # PX4 defaults: MPC_XY_VEL_MAX 12 m/s, MPC_Z_VEL_MAX_UP 3 m/s, MPC_Z_VEL_MAX_DN 1 m/s,
  # MPC_TILTMAX_AIR 45°, MPC_THR_MIN 0.12 of a 0.5 hover thrust (MPC_THR_HOVER) = 0.24 g.
  max_speed_xy_mps: 12
  max_climb_mps: 3
  max_descent_mps: 1
  max_tilt_deg: 45
  min_thrust_g: 0.24
  max_thrust_g: 2.0              # thrust-to-weight 2 (assumed; PX4's 0.5 hover thrust)
  # Thrust-vector response, critically damped: 8 rad/s, above PX4's attitude P gain MC_ROLL_P
  # 6.5 1/s (assumed; the rate loop beneath is several times faster). Yaw: MC_YAW_P 2.8 1/s.
  attitude_natural_freq_radps: 8
  yaw_natural_freq_radps: 2.8
  max_crab_deg: 30               # into_wind only (assumed: keeps the line in the scanner's view)
  # Linear rotor drag per unit mass (Faessler, Franchi, Scaramuzza, RA-L 2018 model; Martin &
  # Salaün, ICRA 2010). Assumed: a 6-9 kg inspection quadrotor rated for 15 m/s of wind (DJI
  # Matrice 300 RTK spec) holding it at 25° of tilt gives d = g·tan 25°/15 = 0.30 1/s; vertical
  # drag assumed a third of it.
  drag_xy_per_s: 0.3
  drag_z_per_s: 0.1
  # Dryden gusts, MIL-F-8785C §3.7.2.3 low altitude: σ and scale lengths from the height above
  # ground and the wind at 20 ft, which the log profile gives from the mean wind with z0 =
  # 0.15 ft (MIL-F-8785C, flight phase C: close to the ground).
  turbulence: true
  roughness_length_m: 0.0457
