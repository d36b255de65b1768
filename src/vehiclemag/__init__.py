"""vehiclemag: the magnetic field a phone magnetometer sees inside a vehicle.

Units inside the package are SI (tesla, metre, second, radian, ampere); µT and
degrees appear only at the edges (CLI output, reports, plots) with the unit in
the name. Frames are defined once, in :mod:`vehiclemag.frames`.

The public API, one name per step of the data flow (imported on first use, so that
``import vehiclemag`` stays fast):

========================  ===================================================================
``resolve_vehicle``       a shipped preset (``"hatchback"``) or a vehicle TOML path -> ``Vehicle``
``load_vehicle``          a vehicle TOML file -> ``Vehicle``
``resolve_mount``         a mount preset (``"dashboard"``) or ``POINT:ORIENTATION`` -> ``Mount``
``mount_response``        the vehicle's affine map ``B = W·B_ext + b + Σ c_k I_k`` at points
``DriveChain``            vehicle, mount, scenario, sensors, options -> ``DriveResult``
                          (trajectory, mount response, log, evaluation on request)
``simulate``              a trajectory -> the phone's ``SensorLog`` (the chain's last stage)
``evaluate_log``          calibrate every method on the start of a log, score on the rest
``SensorLog``             what a phone recorded (and, when simulated, the truth beside it)
``load_log``              read a log: vehiclemag Parquet or an imported phone format
``frames``                the frames and angle conventions (module)
``InputError``            the error every bad input raises
========================  ===================================================================

A drive in free space (no vehicle: no field solve, a few seconds of SUMO):

>>> import vehiclemag
>>> chain = vehiclemag.DriveChain(vehicle=None, scenario="rural_road", duration_s=30.0, rate_hz=10.0, seed=1)
>>> result = chain.run()
>>> log = result.log
>>> len(log), sorted(log.streams())
(301, ['acc', 'gnss', 'gyro', 'mag'])
>>> ev = result.evaluate(methods=["ellipse"], train_fraction=0.5)
>>> sorted(ev.methods)
['ellipse']

In a car, the same call with ``vehicle="hatchback"`` solves the car's field once (about a
minute, then cached on disk); ``vehiclemag.mount_response(vehicle, points)`` gives the map at
any points of its cabin.
"""

from importlib import import_module
from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("vehiclemag")
except PackageNotFoundError:  # running from a source tree without install
    __version__ = "0.0.0+unknown"

#: Public name -> the module that defines it (``None``: the name is that module).
_PUBLIC = {
    "resolve_vehicle": "vehiclemag.vehicle.description",
    "load_vehicle": "vehiclemag.vehicle.description",
    "resolve_mount": "vehiclemag.vehicle.mount",
    "mount_response": "vehiclemag.field.response",
    "DriveChain": "vehiclemag.chain",
    "DriveResult": "vehiclemag.chain",
    "simulate": "vehiclemag.sensing.simulate",
    "evaluate_log": "vehiclemag.evaluation",
    "SensorLog": "vehiclemag.sensing.sensor_log",
    "load_log": "vehiclemag.io",
    "frames": None,
    "InputError": "vehiclemag.errors",
}

__all__ = ["__version__", *_PUBLIC]


def __getattr__(name: str):
    if name not in _PUBLIC:
        raise AttributeError(f"module 'vehiclemag' has no attribute {name!r}")
    module = _PUBLIC[name]
    value = import_module(f"vehiclemag.{name}") if module is None else getattr(import_module(module), name)
    globals()[name] = value  # looked up once
    return value


def __dir__():
    return sorted(set(globals()) | set(_PUBLIC))
