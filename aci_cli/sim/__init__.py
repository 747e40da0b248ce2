"""Simulation: PyBullet world, objects, simulated partner, sensors, run loop."""
