#!/usr/bin/env python3
"""A localizer written in Python beside a built-in one: world, prior map, flight, scores.

From the source root, after a build (docs/python.md; an installed module needs no PYTHONPATH):
    PYTHONPATH=build/python python3 tools/examples/localize_in_python.py
"""
import numpy as np

import spanbench as sb


class ConstantVelocity(sb.Localizer):
    """Dead reckoning from the known start at its velocity: the floor any method must beat."""

    def process(self, scan, imu, t_start):
        dt = t_start - self.init.t0
        pose = self.init.T_map_lidar0.copy()
        pose[:3, 3] += self.init.v_map0 * dt
        return pose, np.diag([(0.1 + 0.5 * dt) ** 2] * 3)  # its position covariance [m^2]


world = sb.generate_world("worlds/presets/default.yaml")
prior = sb.build_map(world=world, frames=300)  # the first 30 s of the mapping flight
flight = sb.fly(world, frames=100)  # simulated frame by frame as the methods ask
for run in sb.localize(flight, ["secant_plus", "imu_csm", ConstantVelocity], prior):
    score = sb.score(world, flight, run)
    ate = score["ate_m"]["all"]
    print(f"{run.name:16s} ATE mean {ate['mean']:.3f} m, max {ate['max']:.3f} m, "
          f"{run.lost_frames} frames lost")
