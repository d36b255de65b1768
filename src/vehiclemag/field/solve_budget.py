"""What a vehicle solve will cost, known before the dense operator is assembled.

The operator of equation (1) (:mod:`vehiclemag.field.operator`) is dense: ``n`` unknowns (2 per
sheet triangle, 3 per cell) take ``4 n²`` bytes in float32 and an LU of ``(2/3) n³``
operations. A CAD mesh handed to the solver as it is (hundreds of thousands of triangles, or
a mesh in millimetres refined to the default edge length) would ask for hundreds of GiB and
end in an allocation error after minutes of discretization, so the solve is refused first,
with the figures and what to do. The flux sheet element also keeps the couplings between
cells and sheets in float64 for the refinement (:func:`kept_bytes`), counted with the operator.

Time is estimated as ``a n² + b n³`` with the coefficients fitted to the presets' solves on a
2-core machine (hatchback 12,517 unknowns 9.4 s, sedan 15,982 unknowns 18.5 s;
benchmarks/results_response.json): an order of magnitude, not a promise.
"""

from __future__ import annotations

import os
import sys
from dataclasses import dataclass

from vehiclemag.errors import InputError

#: Environment variable that sets the largest operator a solve may allocate [GiB].
MAX_GIB_ENV = "VEHICLEMAG_MAX_SOLVE_GIB"
#: Share of the machine's physical memory a solve may take by default.
DEFAULT_MEMORY_SHARE = 0.8
#: Assembly and LU time coefficients [s per n², s per n³] (module docstring).
ASSEMBLY_S_PER_N2 = 1.44e-8
LU_S_PER_N3 = 3.6e-12
#: Solves estimated longer than this get a notice on stderr before they start [s].
NOTICE_S = 120.0
_BASE_BYTES = 0.35 * 2**30  # the process, the model, right-hand sides and solutions


@dataclass(frozen=True)
class SolveEstimate:
    unknowns: int
    memory_bytes: float
    seconds: float

    @property
    def memory_gib(self) -> float:
        return self.memory_bytes / 2**30


def estimate(n_unknowns: int, kept_bytes: float = 0.0) -> SolveEstimate:
    """``kept_bytes``: what the solve keeps beside the float32 operator (:func:`kept_bytes`)."""
    n = float(n_unknowns)
    return SolveEstimate(int(n_unknowns), 4.0 * n * n + _BASE_BYTES + float(kept_bytes),
                         ASSEMBLY_S_PER_N2 * n * n + LU_S_PER_N3 * n**3)


def kept_bytes(model) -> float:
    """The flux sheet element's couplings between cells and sheets kept in float64 for the
    refinement (:class:`~vehiclemag.field.flux_operator.CellBlocks`): ``2 n_sheet_dof 3 C``
    entries of 8 bytes; 0 for the other elements or without cells."""
    if getattr(model, "sheet_element", "uniform") != "flux" or not len(model.cells):
        return 0.0
    return 8.0 * 2 * model.n_sheet_dof * 3 * len(model.cells)


def memory_limit_bytes() -> float:
    """``$VEHICLEMAG_MAX_SOLVE_GIB`` or :data:`DEFAULT_MEMORY_SHARE` of physical memory."""
    text = os.environ.get(MAX_GIB_ENV)
    if text:
        try:
            gib = float(text)
        except ValueError:
            raise InputError(f"{MAX_GIB_ENV}={text!r}: expected a number of GiB") from None
        if not gib > 0:
            raise InputError(f"{MAX_GIB_ENV}={text!r}: expected a positive number of GiB")
        return gib * 2**30
    try:
        total = os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES")
    except (ValueError, OSError, AttributeError):  # not POSIX: no default limit
        return float("inf")
    return DEFAULT_MEMORY_SHARE * total


def _fmt_time(s: float) -> str:
    return f"{s:.0f} s" if s < 120 else (f"{s / 60:.0f} min" if s < 7200 else f"{s / 3600:.1f} h")


def check_budget(model, vehicle_name: str) -> SolveEstimate:
    """Refuse a solve whose operator does not fit the memory limit; note a long one on stderr."""
    kept = kept_bytes(model)
    est = estimate(model.n_dof, kept)
    limit = memory_limit_bytes()
    what = (f"vehicle {vehicle_name!r}: {len(model.sheets):,} sheet triangles and {len(model.cells):,} cells "
            f"give {est.unknowns:,} unknowns, a dense operator of {est.memory_gib:,.1f} GiB"
            + (f" (with {kept / 2**30:,.1f} GiB of cell couplings kept for the refinement)" if kept else "")
            + f" and about {_fmt_time(est.seconds)} on 2 cores")
    if est.memory_bytes > limit:
        raise InputError(
            f"{what}, more than the {limit / 2**30:,.1f} GiB allowed ({MAX_GIB_ENV} sets the limit). "
            "Bring the meshes to the solver's resolution first: `vehiclemag mesh check FILE` shows a "
            "mesh's triangles and scale, `vehiclemag mesh simplify FILE --target-edge 0.1 --out OUT.stl` "
            "decimates it (the presets' shells have edges of about 0.1 m)")
    if est.seconds > NOTICE_S:
        print(f"vehiclemag: solving {what}", file=sys.stderr)
    return est
