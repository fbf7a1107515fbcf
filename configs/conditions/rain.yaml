# Rain on the inspection flight, everything else ideal (the mapping flight dry): only the
# atmosphere's effects on the returns (docs/sim-model.md "Sensor-side faults").
name: rain
inspection:
  # Heavy rain, 8 mm/h (AMS glossary: heavy > 7.6 mm/h). ITU-R P.1814-0 (2007) rain
  # attenuation γ = 1.076·R^0.67 dB/km = 4.3 dB/km: σ = 0.0010 /m, two-way 0.82 at 100 m
  # (P.1814-1, 2025, exponential drop sizes μ = 0: 1.2924·R^0.6436 = 4.9 dB/km, 0.80).
  rain_rate_mmph: 8
  # Drops right in front of the window give false echoes (Filgueira et al., "Quantifying the
  # influence of rain in LiDAR performance", Measurement 95, 2017, VLP-16 in rain; the rate
  # is assumed): 0.2 % of the firings, up to 10 m (assumed).
  false_return_probability: 0.002
  false_return_max_range_m: 10
