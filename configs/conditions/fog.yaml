# Fog on the inspection flight, everything else ideal (the mapping flight in clear air): only
# the atmosphere's effects on the returns (docs/sim-model.md "Sensor-side faults").
name: fog
inspection:
  # Visibility 400 m (fog: < 1 km, WMO). Extinction by Koschmieder σ = 3.912 / V = 0.0098 /m:
  # two-way transmission exp(−2σr) 0.38 at 50 m, 0.14 at 100 m.
  visibility_m: 400
  # Droplets' false echoes near the sensor (seen in fog-chamber recordings: Heinzler et al.,
  # "Weather influence and classification with automotive lidar sensors", IEEE IV 2019; the
  # rate is assumed): 0.5 % of the firings, ranges ∝ exp(−2σr)/r² (single-scattering lidar
  # equation of a uniform medium) up to 10 m (assumed).
  false_return_probability: 0.005
  false_return_max_range_m: 10
