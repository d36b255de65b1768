"""Estimation: tilt, heading, the calibrators and the Cramér-Rao bounds of what they estimate."""
