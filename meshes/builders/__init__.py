"""Per-subsystem builders of the preset vehicles.

``build_car(dims)`` runs ``BUILDERS`` in order; each builder is a function
``(car, layout) -> None`` that adds its parts (and materials, circuits, mounts) to
``car``. The order is the order of the components in the written TOML. To add a
subsystem, write a module with such a function, add it here, and put any dimension
it needs into ``dimensions.py`` and the presets' ``meshes/dimensions/*.toml``.
"""

from __future__ import annotations

from .body_shell import front_structure, pillars_and_sills, roof, side_panels
from .chassis import suspension, wheels_and_brakes
from .circuits import circuits
from .closures import doors, hood, rear_closure
from .cockpit import cross_car_beam, steering_column
from .dimensions import Dimensions, DimensionsError, load_dimensions
from .floor import floor_pan
from .layout import Layout, layout
from .loudspeakers import tweeters, woofers
from .model import Car
from .mounts import mounts
from .powertrain import powertrain
from .seats import front_seats, rear_seat

BUILDERS = (
    roof, pillars_and_sills, floor_pan, front_structure, side_panels,  # body-in-white
    hood, doors, rear_closure,  # closures
    suspension, wheels_and_brakes,  # chassis
    powertrain,  # engine, gearbox and exhaust, or battery and rear drive unit
    cross_car_beam, steering_column, front_seats, rear_seat,  # interior
    woofers, tweeters,  # audio
    circuits, mounts,
)


def build_car(dims: Dimensions) -> Car:
    s = dims.size
    car = Car(name=dims.vehicle.name, description=dims.vehicle.description,
              overall=dict(length_m=s.length_m, width_m=s.width_m, height_m=s.height_m, wheelbase_m=s.wheelbase_m),
              header=dims.vehicle.source)
    lay = layout(dims)
    for build in BUILDERS:
        build(car, lay)
    return car


__all__ = ["BUILDERS", "Car", "Dimensions", "DimensionsError", "Layout", "build_car", "layout", "load_dimensions"]
