"""The fixed simulated drive of the accuracy checks (CI tests and ``benchmarks/bench_accuracy.py``).

Default vehicle (hatchback), mount (dashboard), scenario (calibration_town: the calibration
loops, then town driving), sensor suite (AK09916, a smartphone magnetometer) and traffic, at
100 Hz for :data:`DURATION_S` seconds with seed :data:`SEED`, with **steady 12 V loads during
the drive** (:data:`vehiclemag.sensing.disturbances.STEADY_CURRENTS`: every 12 V feed and the
alternator at their nominal currents; their constant fields fold into the hard iron).

Why steady: the setting of the check names the vehicle, the mount, the route and the
sensor, not load switching. A load change during the drive is a time-varying offset that no
magnetometer-only calibration can remove (it needs a recalibration or knowledge of the
currents); with the default process (:class:`~vehiclemag.sensing.disturbances.LoadSteps`, a few amperes
every few minutes) whether a 240 s drive contains a step is a matter of the seed, which would
make the gate test the seed rather than the calibration. Switching loads are studied on their
own (``currents="default"`` or ``"toggling"``, see :mod:`vehiclemag.sensing.disturbances`).

The first field solve of the hatchback takes ~30-120 s (cached under ``VEHICLEMAG_CACHE``).
"""

from __future__ import annotations

from vehiclemag.drive import defaults

DURATION_S = 240.0
SEED = 1


#: The 12 V load process of the fixed drive (module docstring).
CURRENTS = "steady"


def reference_drive(duration_s: float = DURATION_S, seed: int = SEED, rate_hz: float = defaults.DEFAULT_RATE_HZ,
                    currents=CURRENTS):
    """Simulate the fixed drive (as ``vehiclemag drive --currents steady`` does with the other
    defaults) -> SensorLog. ``currents``: a preset name or a ``CurrentModel``."""
    from vehiclemag.chain import DriveChain

    return DriveChain(duration_s=duration_s, rate_hz=rate_hz, seed=seed, currents=currents).run().log
