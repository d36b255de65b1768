"""The defaults of a drive simulation, in one place (CLI and library use these names)."""

from vehiclemag.vehicle.description import DEFAULT_VEHICLE  # "hatchback"

#: Mount preset (:mod:`vehiclemag.vehicle.mount`): the phone flat on the dashboard.
DEFAULT_MOUNT = "dashboard"
#: Scenario (:mod:`vehiclemag.drive.scenarios`): loops for heading coverage, then a town drive.
DEFAULT_SCENARIO = "calibration_town"
#: Sensor suite (:mod:`vehiclemag.sensing.sensors`): a smartphone part, the AK09916 in a TDK ICM-20948.
DEFAULT_SENSOR = "AK09916"
#: Sample rate of the mag/acc/gyro streams [Hz].
DEFAULT_RATE_HZ = 100.0

__all__ = ["DEFAULT_VEHICLE", "DEFAULT_MOUNT", "DEFAULT_SCENARIO", "DEFAULT_SENSOR", "DEFAULT_RATE_HZ"]
