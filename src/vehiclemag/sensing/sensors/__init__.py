"""Sensor models of a phone (or a navigation IMU) and their presets.

One module per family: :mod:`.magnetometer` (the source paper's Eq. 7 in 3D plus range,
resolution, noise density, bias instability, timestamp jitter), :mod:`.inertial`
(accelerometer and gyroscope), :mod:`.gnss`. A :class:`SensorSuite` bundles one of each;
:data:`SUITES` names them after their magnetometer (:mod:`.presets`).
"""

from vehiclemag.sensing.sensors.gnss import GnssSpec
from vehiclemag.sensing.sensors.inertial import InertialSpec
from vehiclemag.sensing.sensors.magnetometer import MagnetometerSpec
from vehiclemag.sensing.sensors.presets import MAGNETOMETERS, SUITES, SensorSuite, resolve_suite

__all__ = ["GnssSpec", "InertialSpec", "MagnetometerSpec", "MAGNETOMETERS", "SUITES", "SensorSuite",
           "resolve_suite"]
