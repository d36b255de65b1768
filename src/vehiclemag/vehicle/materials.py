"""Magnetic materials: relative permeability (soft iron) and remanent polarization (hard iron).

The values are the *low-field* (initial, reversible) properties that matter for
fields of Earth strength (H ~ 40 A/m), not the maximum permeability of a
B-H curve, and every entry says where it comes from. Materials are linear and
non-hysteretic here: ``J = J_r + chi * mu0 * H`` with ``chi = mu_r - 1``, the
model the magnetostatics solves (see :mod:`vehiclemag.field.solver`).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from vehiclemag.errors import InputError

#: Largest remanent polarization accepted [T]: sintered NdFeB reaches ~1.45 T;
#: nothing in a car exceeds 1.6 T.
MAX_REMANENCE_T = 1.6


@dataclass(frozen=True)
class Material:
    """A linear magnetic material.

    Attributes
    ----------
    name : str
    mu_r : ndarray (3,)
        Relative permeability along the component's own x, y, z axes [-].
    remanence_T : ndarray (3,)
        Remanent polarization J_r in the component frame [T].
    ferromagnetic : bool
        Declared ferromagnetic (then ``mu_r >= 1`` is required).
    source : str
        Where the values come from.
    """

    name: str
    mu_r: np.ndarray
    remanence_T: np.ndarray = field(default_factory=lambda: np.zeros(3))
    ferromagnetic: bool = True
    source: str = ""

    def __post_init__(self):
        mu = np.broadcast_to(np.asarray(self.mu_r, dtype=float), (3,)).copy()
        jr = np.asarray(self.remanence_T, dtype=float).reshape(-1)
        where = f"material {self.name!r}"
        if jr.shape != (3,):
            raise InputError(f"{where}: remanence_T must be a 3-vector [T], got {self.remanence_T!r}")
        if not (np.all(np.isfinite(mu)) and np.all(np.isfinite(jr))):
            raise InputError(f"{where}: mu_r and remanence_T must be finite numbers")
        if np.any(mu <= 0):
            raise InputError(f"{where}: mu_r must be positive, got {mu.tolist()}")
        if self.ferromagnetic and np.any(mu < 1.0):
            raise InputError(
                f"{where}: declared ferromagnetic but mu_r = {mu.tolist()} < 1 "
                "(a ferromagnetic material has mu_r >= 1)"
            )
        if np.linalg.norm(jr) > MAX_REMANENCE_T:
            raise InputError(
                f"{where}: |remanence_T| = {np.linalg.norm(jr):.3g} T exceeds "
                f"{MAX_REMANENCE_T} T (no real magnet is stronger)"
            )
        object.__setattr__(self, "mu_r", mu)
        object.__setattr__(self, "remanence_T", jr)

    @property
    def susceptibility(self) -> np.ndarray:
        """chi = mu_r - 1 along the component axes (3,)."""
        return self.mu_r - 1.0

    @property
    def is_magnetic(self) -> bool:
        """True if the material responds to a field or carries remanence."""
        return bool(np.any(np.abs(self.mu_r - 1.0) > 1e-3) or np.any(self.remanence_T != 0))

    def with_remanence(self, remanence_T) -> Material:
        """A copy with another remanent polarization (a per-part override)."""
        return Material(self.name, self.mu_r, remanence_T, self.ferromagnetic, self.source)


LIBRARY: dict[str, Material] = {
    m.name: m
    for m in (
        Material(
            "body_steel",
            300.0,
            source=(
                "Cold-rolled low-carbon sheet (DC04/SPCC class, body-in-white panels): initial "
                "relative permeability 200-400 at Earth-field levels; R.M. Bozorth, "
                "Ferromagnetism (1951), Table 'initial permeability of iron and steels'; "
                "body steel spans about 200-2000 (docs/architecture.md). 300 is the middle of the initial range."
            ),
        ),
        Material(
            "high_strength_steel",
            150.0,
            source=(
                "Press-hardened boron steel (22MnB5, pillars and sills): martensitic, lower "
                "initial permeability than mild steel, ~100-200; Bozorth (1951) on hardened "
                "carbon steels."
            ),
        ),
        Material(
            "cast_iron",
            150.0,
            source=(
                "Grey cast iron (engine blocks, brake discs): initial relative permeability "
                "~100-250; Bozorth (1951), cast iron; ASM Handbook vol. 1, Gray Iron, magnetic "
                "properties (initial permeability of ferritic/pearlitic grey iron)."
            ),
        ),
        Material(
            "forged_steel",
            120.0,
            source=(
                "Medium-carbon forged steel (C45/42CrMo4: crankshaft, axles, gears): initial "
                "relative permeability ~80-150 (pearlitic and quenched-tempered structures); "
                "Bozorth (1951), carbon steels."
            ),
        ),
        Material(
            "electrical_steel",
            800.0,
            source=(
                "Non-oriented silicon steel laminations (M400-50A class, motor stators/rotors): "
                "initial relative permeability ~500-1500; manufacturer data sheets (e.g. "
                "thyssenkrupp powercore) give mu_r ~ 1000 at 0.1 T, lower at Earth-field levels."
            ),
        ),
        Material(
            "ndfeb",
            1.05,
            remanence_T=(0.0, 0.0, 1.28),
            source=(
                "Sintered NdFeB grade N40-N42: Br 1.26-1.32 T, recoil permeability 1.05; "
                "manufacturer data (e.g. VAC VACODYM, Arnold N42). Polarization along +z of the "
                "component frame."
            ),
        ),
        Material(
            "ferrite",
            1.1,
            remanence_T=(0.0, 0.0, 0.39),
            source=(
                "Hard ferrite (strontium ferrite, grade Y30/C8, loudspeaker ring magnets): "
                "Br 0.38-0.40 T, recoil permeability 1.05-1.1; IEC 60404-8-1 grade HF 26/18-class "
                "data and manufacturer sheets. Polarization along +z of the component frame."
            ),
        ),
        Material(
            "aluminium",
            1.000022,
            ferromagnetic=False,
            source=(
                "Aluminium: paramagnetic, volume susceptibility +2.2e-5 (CRC Handbook of "
                "Chemistry and Physics, magnetic susceptibility of the elements). Treated as "
                "non-magnetic (no cells)."
            ),
        ),
        Material(
            "copper",
            0.99999,
            ferromagnetic=False,
            source="Copper: diamagnetic, volume susceptibility -9.6e-6 (CRC Handbook). Non-magnetic.",
        ),
    )
}


def get_material(name: str, local: dict[str, Material] | None = None) -> Material:
    """Look a material up by name in ``local`` (a vehicle file's own table) then the library."""
    if local and name in local:
        return local[name]
    if name in LIBRARY:
        return LIBRARY[name]
    known = sorted(set(LIBRARY) | set(local or {}))
    raise InputError(f"unknown material {name!r}; known materials: {', '.join(known)}")
