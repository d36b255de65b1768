"""``vehiclemag sensors``: the sensor presets (magnetometer, accelerometer, gyroscope, GNSS)."""

from __future__ import annotations

from vehiclemag.apps.commands._output import add_json_flag, print_json
from vehiclemag.drive.defaults import DEFAULT_SENSOR


def register(sub) -> None:
    p = sub.add_parser("sensors", help="list the sensor presets with their data-sheet figures")
    add_json_flag(p)
    p.set_defaults(func=run)


def run(args) -> int:
    from vehiclemag.sensing.sensors import SUITES

    if args.json:  # an infinite limit (none) is written as null
        print_json({"default": DEFAULT_SENSOR, "suites": [s.as_dict() for s in SUITES.values()]})
        return 0
    print(f"sensor presets (default {DEFAULT_SENSOR}); magnetometer range, LSB, noise at 100 Hz, offset 1-sigma")
    for name, s in SUITES.items():
        m = s.magnetometer
        fs = max(m.full_scale_T) if isinstance(m.full_scale_T, tuple) else m.full_scale_T
        rate = min(100.0, m.max_rate_hz)
        noise = float(max(m.noise_sigma_T(rate))) * 1e6
        print(f"  {name:<11} +-{fs * 1e6:>7.0f} uT  LSB {m.resolution_T * 1e6:7.4f} uT  noise {noise:6.3f} uT "
              f"@{rate:g} Hz  offset {m.offset_T * 1e6:6.1f} uT | {s.accelerometer.name}, {s.gyroscope.name}, "
              f"{s.gnss.name} {s.gnss.rate_hz:g} Hz")
        if m.source and m.source != "ideal":
            print(f"      {m.source}")
    return 0
