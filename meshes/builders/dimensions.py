"""The named dimensions of one preset, read from ``meshes/dimensions/<preset>.toml``.

Each TOML table is one dataclass below; a field's type says what the TOML value must
be (a number in the unit its name ends with, a fixed-length array, one of a few
words). Optional fields and tables belong to one choice (a sedan's rear door, a
petrol car's engine): they must be given exactly when that choice is made, so a
misspelt or misplaced key is an error naming the file and the key, never ignored.
Sizes must be > 0 (``POSITIVE_TABLES``, ``POSITIVE_WORDS``); stations and heights may
have any sign (the body frame's origin is below the front axle).
Add a dimension by adding a field here and using it in a builder.
"""

from __future__ import annotations

import math
import tomllib
import types
import typing
from dataclasses import dataclass, field, fields, is_dataclass
from pathlib import Path
from typing import Literal

#: numbers that must be > 0: every value of these tables, and any key with one of these words
POSITIVE_TABLES = ("size", "sheet_thickness")
POSITIVE_WORDS = ("thickness", "radius", "diameter", "length", "width", "extents", "count")

Vec2 = tuple[float, float]
Vec3 = tuple[float, float, float]


class DimensionsError(ValueError):
    """A preset dimensions file that cannot be built: names the file, the key and what was expected."""


def only_if(condition: str, value: str):
    """An optional field (or table) given exactly when ``condition`` (``table.key``) equals ``value``."""
    return field(default=None, metadata={"only_if": (condition, value)})


@dataclass(frozen=True)
class Vehicle:
    name: str  #: the preset's name: the output is meshes/<name>.toml and meshes/<name>/
    description: str
    source: str  #: where the overall dimensions come from (data sheet), quoted in the TOML header
    style: Literal["hatch3", "sedan"]  #: 3-door hatchback (tailgate, twist beam) or 4-door sedan (boot lid)
    roof: Literal["steel", "glass"]
    power: Literal["petrol", "ev"]


@dataclass(frozen=True)
class Size:
    """Data-sheet dimensions: overall size, axles, tyres."""

    length_m: float
    width_m: float  #: without mirrors
    height_m: float
    wheelbase_m: float
    track_front_m: float
    track_rear_m: float
    front_overhang_m: float  #: front bumper ahead of the front axle
    tyre_radius_m: float  #: wheel centre height


@dataclass(frozen=True)
class Body:
    """Stations (x, along the body frame, front axle at 0) and heights (z, above the ground) of the body."""

    floor_z_m: float
    sill_top_z_m: float
    belt_line_z_m: float  #: door skins end here (frameless above)
    cowl_z_m: float  #: windshield base height
    hood_front_z_m: float
    hinge_pillar_x_m: float  #: front door hinge (A-pillar foot)
    cowl_x_m: float  #: windshield base
    roof_header_x_m: float  #: windshield top
    b_pillar_x_m: float
    roof_rear_x_m: float  #: rear end of the roof (top of the C pillar)
    firewall_x_m: float  #: dash panel between engine bay / frunk and cabin
    toe_board_x_m: float  #: front end of the floor pan
    heel_kick_x_m: float  #: step from the front floor up to the rear seat
    tunnel_height_m: float  #: transmission tunnel above the floor (0: flat floor)
    rear_floor_z_m: float  #: boot floor height
    tumblehome_m: float  #: roof rails this far inboard of the door skins
    parcel_shelf_x_m: Vec2 | None = only_if("vehicle.style", "sedan")  #: front and rear edge
    parcel_shelf_z_m: float | None = only_if("vehicle.style", "sedan")


@dataclass(frozen=True)
class Closures:
    door_thickness_m: float  #: outer skin to inner panel
    rear_door_rear_x_m: float | None = only_if("vehicle.style", "sedan")
    #: (x, z) of the boot lid's front edge, at the base of the rear window
    deck_xz_m: Vec2 | None = only_if("vehicle.style", "sedan")
    #: (x, z) of the lower edge of the tailgate glass
    hatch_glass_base_xz_m: Vec2 | None = only_if("vehicle.style", "hatch3")


@dataclass(frozen=True)
class Interior:
    cross_car_beam_z_m: float  #: instrument-panel beam height (its x is just behind the hinge pillars)
    front_h_point_x_m: float
    front_h_point_z_m: float
    rear_h_point_x_m: float
    rear_cushion_z_m: float
    #: (x, z) of the rear backrest panel's bottom and top edges
    rear_backrest_xz_m: tuple[Vec2, Vec2]


@dataclass(frozen=True)
class Engine:
    description: str
    extents_m: Vec3  #: box enveloping block, cylinders and crankshaft
    centre_m: Vec3
    remanence_T: Vec3  #: of the envelope (the metal's value times its fill fraction)


@dataclass(frozen=True)
class Gearbox:
    radius_m: float  #: cylinder enveloping the gear cluster, axis along y
    length_m: float
    centre_m: Vec3


@dataclass(frozen=True)
class Brakes:
    front_disc_radius_m: float
    front_disc_thickness_m: float
    rear: Literal["drum", "disc"]
    rear_disc_radius_m: float | None = only_if("brakes.rear", "disc")
    rear_disc_thickness_m: float | None = only_if("brakes.rear", "disc")


@dataclass(frozen=True)
class Wheels:
    rims: Literal["steel", "aluminium"]  #: aluminium rims are non-magnetic and not modelled


@dataclass(frozen=True)
class Loudspeakers:
    magnet: Literal["ferrite", "ndfeb"]  #: woofer ring magnets
    magnet_outer_diameter_m: float
    magnet_inner_diameter_m: float
    magnet_thickness_m: float


@dataclass(frozen=True)
class HvBattery:
    """Traction battery under the floor: a steel tray and lid around a block of cylindrical cells."""

    x_m: Vec2  #: front and rear walls
    half_width_m: float
    z_m: Vec2  #: tray bottom and lid
    cell_format: str  #: e.g. "2170" (21 mm diameter, 70 mm long), quoted in the material's source
    cell_count: int
    cell_diameter_m: float
    cell_height_m: float
    can_thickness_m: float
    can_mu_r: float  #: relative permeability of the nickel-plated steel cans
    #: demagnetizing factor of one cell can along its axis (0.10 for a cylinder of aspect 3.3)
    can_axial_demagnetizing_factor: float
    #: y of the four longitudinal module strings the HV current runs through in series (a serpentine)
    module_strings_y_m: tuple[float, float, float, float]


@dataclass(frozen=True)
class Motor:
    """Rear drive unit: permanent-magnet synchronous motor (axis along y) and reduction gears."""

    #: motor centre from the point on the ground below the rear axle's centre
    centre_from_rear_axle_m: Vec3
    stack_length_m: float
    stator_outer_radius_m: float
    stator_inner_radius_m: float
    rotor_outer_radius_m: float
    rotor_inner_radius_m: float
    #: even; a multiple of 4 keeps the rotor's voxelized magnets free of a spurious net moment
    pole_count: int
    magnet_width_m: float
    magnet_thickness_m: float
    magnet_radius_m: float  #: of the magnets' centres
    magnet_remanence_T: float
    gears_centre_from_rear_axle_m: Vec3
    gears_radius_m: float
    gears_length_m: float


@dataclass(frozen=True, kw_only=True)
class SheetThickness:
    """Wall thickness of each shell part (sheet gauge, tube wall), by the part's name (pairs: without _left)."""

    # parts only some cars have
    roof_m: float | None = only_if("vehicle.roof", "steel")
    roof_front_header_m: float | None = only_if("vehicle.roof", "glass")
    roof_bow_m: float | None = only_if("vehicle.roof", "glass")
    trunk_lid_m: float | None = only_if("vehicle.style", "sedan")
    parcel_shelf_m: float | None = only_if("vehicle.style", "sedan")
    rear_hatch_m: float | None = only_if("vehicle.style", "hatch3")
    rear_trailing_arm_m: float | None = only_if("vehicle.style", "hatch3")
    rear_twist_beam_m: float | None = only_if("vehicle.style", "hatch3")
    rear_subframe_m: float | None = only_if("vehicle.style", "sedan")
    rear_link_m: float | None = only_if("vehicle.style", "sedan")
    wheel_rim_m: float | None = only_if("wheels.rims", "steel")
    exhaust_pipe_m: float | None = only_if("vehicle.power", "petrol")
    rear_muffler_m: float | None = only_if("vehicle.power", "petrol")
    hv_battery_tray_m: float | None = only_if("vehicle.power", "ev")
    hv_battery_lid_m: float | None = only_if("vehicle.power", "ev")
    # parts every car has
    roof_rail_m: float
    a_pillar_m: float
    b_pillar_m: float
    c_pillar_m: float
    sill_m: float
    floor_pan_m: float
    firewall_m: float
    front_apron_m: float
    front_rail_m: float
    bumper_beam_m: float  #: front and rear
    rear_end_panel_m: float
    front_wing_m: float
    rear_quarter_m: float
    rear_wheelhouse_m: float
    hood_m: float
    door_m: float  #: outer skin and inner panel, front and rear doors
    door_impact_beam_m: float
    front_subframe_m: float
    front_control_arm_m: float
    dash_cross_beam_m: float
    dash_beam_brace_m: float
    steering_column_m: float  #: the jacket's wall stands in for jacket + shaft
    seat_rail_m: float
    front_seat_frame_m: float
    rear_seat_cushion_frame_m: float
    rear_backrest_panel_m: float


@dataclass(frozen=True)
class Dimensions:
    """Everything that differs between presets; the builders derive the rest (see ``layout``)."""

    vehicle: Vehicle
    size: Size
    body: Body
    closures: Closures
    interior: Interior
    brakes: Brakes
    wheels: Wheels
    loudspeakers: Loudspeakers
    sheet_thickness: SheetThickness
    engine: Engine | None = only_if("vehicle.power", "petrol")
    gearbox: Gearbox | None = only_if("vehicle.power", "petrol")
    hv_battery: HvBattery | None = only_if("vehicle.power", "ev")
    motor: Motor | None = only_if("vehicle.power", "ev")


def load_dimensions(path: str | Path) -> Dimensions:
    """Read and check one preset dimensions file."""
    path = Path(path)
    try:
        with open(path, "rb") as f:
            data = tomllib.load(f)
    except OSError as e:
        raise DimensionsError(f"{path}: cannot read ({e.strerror})") from None
    except tomllib.TOMLDecodeError as e:
        raise DimensionsError(f"{path}: not valid TOML ({e})") from None
    dims = _table(Dimensions, data, str(path), "")
    _check_choices(dims, dims, str(path), "")
    if dims.vehicle.name != path.stem:
        raise DimensionsError(f"{path}: [vehicle] name = {dims.vehicle.name!r} must be the file's name "
                              f"{path.stem!r} (the output is meshes/<name>.toml)")
    return dims


def _table(cls, data, file: str, where: str):
    if not isinstance(data, dict):
        raise DimensionsError(f"{file}: {f'[{where}]' if where else 'the file'} must be a table")
    hints = typing.get_type_hints(cls)
    names = [f.name for f in fields(cls)]
    unknown = sorted(set(data) - set(names))
    if unknown:
        raise DimensionsError(f"{file}: unknown key{'s' if len(unknown) > 1 else ''} "
                              f"{', '.join(_key(where, k) for k in unknown)} (expected: {', '.join(names)})")
    values = {}
    for f in fields(cls):
        key = _key(where, f.name)
        if f.name in data:
            tp = _unwrap_optional(hints[f.name])
            positive = where in POSITIVE_TABLES or any(w in f.name for w in POSITIVE_WORDS)
            values[f.name] = (_table(tp, data[f.name], file, f.name) if is_dataclass(tp)
                              else _value(data[f.name], tp, file, key, positive))
        elif "only_if" not in f.metadata:
            raise DimensionsError(f"{file}: {key} is missing")
    return cls(**values)


def _unwrap_optional(tp):
    if typing.get_origin(tp) in (typing.Union, types.UnionType):
        (tp,) = [a for a in typing.get_args(tp) if a is not type(None)]
    return tp


def _value(value, tp, file: str, key: str, positive: bool = False):
    origin = typing.get_origin(tp)
    if origin is Literal:
        if value not in typing.get_args(tp):
            raise DimensionsError(f"{file}: {key} = {value!r}: expected one of "
                                  f"{', '.join(repr(a) for a in typing.get_args(tp))}")
        return value
    if origin is tuple:
        args = typing.get_args(tp)
        if not isinstance(value, list) or len(value) != len(args):
            raise DimensionsError(f"{file}: {key}: expected an array of {len(args)}, got {value!r}")
        return tuple(_value(v, a, file, f"{key}[{i}]", positive) for i, (v, a) in enumerate(zip(value, args)))
    if tp is float:
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise DimensionsError(f"{file}: {key}: expected a finite number, got {value!r}")
        if positive and value <= 0:
            raise DimensionsError(f"{file}: {key}: must be > 0, got {value!r}")
        return float(value)
    if tp is int and (isinstance(value, bool) or not isinstance(value, int)):
        raise DimensionsError(f"{file}: {key}: expected a whole number, got {value!r}")
    if tp is int and positive and value <= 0:
        raise DimensionsError(f"{file}: {key}: must be > 0, got {value!r}")
    if tp is str and not isinstance(value, str):
        raise DimensionsError(f"{file}: {key}: expected a string, got {value!r}")
    return value


def _check_choices(obj, root, file: str, where: str):
    """Optional fields are present exactly when their choice is made (recursively over the tables)."""
    for f in fields(obj):
        key = _key(where, f.name)
        value = getattr(obj, f.name)
        if "only_if" in f.metadata:
            condition, wanted = f.metadata["only_if"]
            table, name = condition.split(".")
            actual = getattr(getattr(root, table), name)
            if (value is not None) != (actual == wanted):
                need = "required" if actual == wanted else "only allowed"
                raise DimensionsError(f"{file}: {key} is {need} with [{table}] {name} = {wanted!r} "
                                      f"(here {actual!r})")
        if is_dataclass(value):
            _check_choices(value, root, file, f.name)


def _key(where: str, name: str) -> str:
    return f"[{where}] {name}" if where else f"[{name}]"
