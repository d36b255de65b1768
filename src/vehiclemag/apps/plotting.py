"""The one adapter to matplotlib: every figure vehiclemag draws is a function here.

matplotlib is imported lazily (inside :func:`_pyplot`), with the non-interactive
``Agg`` backend, so importing vehiclemag never starts a GUI toolkit and a headless
machine can draw. Each function takes plain arrays (µT, degrees, metres: the units
are in the argument names), writes one PNG and returns its path. Nothing here computes
a result: the experiments and the demo compute, this module only draws.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np

DPI = 110
#: One colour per method name, stable across figures (matplotlib's tab10 order).
_COLOURS = {}


def _pyplot():
    import matplotlib

    if matplotlib.get_backend().lower() != "agg":
        matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt


def _colour(name: str):
    if name not in _COLOURS:
        _COLOURS[name] = f"C{len(_COLOURS) % 10}"
    return _COLOURS[name]


def _save(fig, path, *, dpi=DPI, bbox_inches="tight") -> Path:
    """Lay the figure out, write it (parents created) and close it."""
    fig.tight_layout()
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(path, dpi=dpi, bbox_inches=bbox_inches)
    _pyplot().close(fig)
    return path


def paper_steps(cases, path, *, titles=("raw", "centred", "rotated", "scaled")) -> Path:
    """The source paper's Fig. 3: one row per case, columns raw -> centred -> rotated -> scaled.

    cases : list of dicts with (N, 2) arrays [µT] under the keys ``raw``, ``centred``,
        ``rotated``, ``scaled`` and an optional ``label``.
    """
    plt = _pyplot()
    n = len(cases)
    fig, axes = plt.subplots(n, 4, figsize=(10, 2.5 * n), squeeze=False)
    for i, case in enumerate(cases):
        lim = max(float(np.abs(case[k]).max()) for k in ("raw", "centred", "rotated", "scaled")) * 1.05
        for j, key in enumerate(("raw", "centred", "rotated", "scaled")):
            ax = axes[i, j]
            v = np.asarray(case[key])
            ax.plot(v[:, 0], v[:, 1], ".", ms=0.6, color="C0")
            ax.axhline(0, color="0.7", lw=0.5)
            ax.axvline(0, color="0.7", lw=0.5)
            ax.set_xlim(-lim, lim)
            ax.set_ylim(-lim, lim)
            ax.set_aspect("equal")
            ax.tick_params(labelsize=7)
            if i == 0:
                ax.set_title(titles[j], fontsize=9)
            if j == 0:
                ax.set_ylabel(case.get("label", f"case {i + 1}") + "\ny [µT]", fontsize=8)
            if i == n - 1:
                ax.set_xlabel("x [µT]", fontsize=8)
    return _save(fig, path)


def lines(path, x, series, *, xlabel, ylabel, title="", logx=False, logy=False, hlines=None,
          styles=None) -> Path:
    """Curves ``series`` {label: y (len x)} against ``x``; ``hlines`` {label: y} as dashed lines;
    ``styles`` {label: matplotlib format string} for some curves (e.g. the CRLB as ``"k--"``)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for label, y in series.items():
        fmt = (styles or {}).get(label)
        if fmt:
            ax.plot(x, y, fmt, label=label, lw=1.6)
        else:
            ax.plot(x, y, "o-", label=label, color=_colour(label), ms=3.5, lw=1.2)
    if logx:
        ax.set_xscale("log")
    if logy:
        ax.set_yscale("log")
    for label, y in (hlines or {}).items():
        ax.axhline(y, ls=":", color="0.3", lw=1.0)
        ax.text(0.02, y, label, transform=ax.get_yaxis_transform(), fontsize=7, va="bottom", color="0.3")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return _save(fig, path)


def grouped_points(path, groups, series, *, ylabel, title="") -> Path:
    """Per group (x tick labels, e.g. Table 1's runs I..XV) one marker per series {label: values}."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 3.8))
    x = np.arange(len(groups))
    k = len(series)
    for i, (label, y) in enumerate(series.items()):
        ax.plot(x + (i - (k - 1) / 2) * 0.12, y, "o", ms=4, label=label, color=_colour(label))
    ax.set_xticks(x, groups, fontsize=8)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    return _save(fig, path)


def heading_error_over_time(path, series, *, labels=None, title="", test_start_s=None, scale_rows=None) -> Path:
    """Heading error [deg] against time, one panel per method: ``series`` {method: (t_s (N,),
    errors_deg (N,))}; ``labels`` {method: panel text} (default the method's name);
    ``scale_rows`` {method: (N,) bool}: the rows that set the panel's y range (e.g. the test
    part, so that a causal estimator's start-up transient does not flatten the rest)."""
    plt = _pyplot()
    n = max(1, len(series))
    fig, axes = plt.subplots(n, 1, figsize=(8, 1.4 * n + 0.8), sharex=True, squeeze=False)
    for ax, (name, (t_s, e)) in zip(axes[:, 0], series.items()):
        e = np.asarray(e, float)
        ax.plot(t_s, e, lw=0.6, color=_colour(name))
        ok = np.isfinite(e)
        if scale_rows is not None and name in scale_rows and np.any(ok & scale_rows[name]):
            ok &= scale_rows[name]
        ax.set_ylabel("deg", fontsize=8)
        ax.text(0.01, 0.85, (labels or {}).get(name, name), transform=ax.transAxes, fontsize=8)
        if ok.any():
            lim = max(1.0, float(np.percentile(np.abs(e[ok]), 99.5)) * 1.2)
            ax.set_ylim(-lim, lim)
        if test_start_s is not None:
            ax.axvline(test_start_s, color="0.4", ls="--", lw=0.8)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
    axes[-1, 0].set_xlabel("time [s]")
    if title:
        axes[0, 0].set_title(title, fontsize=10)
    return _save(fig, path)


def field_clouds(path, raw_uT, corrected_uT, *, plane_axes=(0, 1), radius_uT=None, title="") -> Path:
    """Raw readings and each method's corrected field in a plane of the sensor axes.

    raw_uT (N, 3); corrected_uT {method: (N, 3)}; ``radius_uT`` draws the model's circle.
    """
    plt = _pyplot()
    panels = [("raw", raw_uT)] + list(corrected_uT.items())
    n = len(panels)
    cols = min(4, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(2.8 * cols, 2.8 * rows), squeeze=False)
    i, j = plane_axes
    names = "xyz"
    for ax, (name, v) in zip(axes.flat, panels):
        v = np.asarray(v, float)
        step = max(1, len(v) // 4000)
        ax.plot(v[::step, i], v[::step, j], ".", ms=0.8, color="0.4" if name == "raw" else _colour(name))
        if radius_uT:
            th = np.linspace(0, 2 * np.pi, 200)
            ax.plot(radius_uT * np.cos(th), radius_uT * np.sin(th), "k--", lw=0.6)
        ax.axhline(0, color="0.8", lw=0.5)
        ax.axvline(0, color="0.8", lw=0.5)
        ax.set_aspect("equal", adjustable="datalim")
        ax.set_title(name, fontsize=8)
        ax.tick_params(labelsize=6)
        ax.set_xlabel(f"b_{names[i]} [µT]", fontsize=7)
        ax.set_ylabel(f"b_{names[j]} [µT]", fontsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def route_coloured(path, x_m, y_m, values, *, label="|heading error| [deg]", title="", vmax=None) -> Path:
    """The route in the plane, coloured by ``values`` (e.g. |heading error| of the best method)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(6, 5.5))
    v = np.asarray(values, float)
    step = max(1, len(v) // 20000)
    vmax = vmax if vmax is not None else max(float(np.nanpercentile(v, 99)), 1e-3)
    sc = ax.scatter(np.asarray(x_m)[::step], np.asarray(y_m)[::step], c=v[::step], s=2, cmap="viridis",
                    vmin=0, vmax=vmax)
    fig.colorbar(sc, ax=ax, label=label, shrink=0.8)
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [m]")
    ax.set_ylabel("y [m]")
    if title:
        ax.set_title(title, fontsize=10)
    return _save(fig, path)


def heatmaps(path, panels, *, extent, xlabel, ylabel, title="", markers=None) -> Path:
    """Maps over a plane, one panel per entry of ``panels``: list of (title, 2D array [ny, nx],
    colour-bar label, log colour scale?). ``extent`` (x0, x1, y0, y1); ``markers`` {name: (x, y)}."""
    from matplotlib.colors import LogNorm

    plt = _pyplot()
    n = len(panels)
    cols = min(2, n)
    rows = int(np.ceil(n / cols))
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 3.6 * rows), squeeze=False)
    for ax, (ptitle, z, clabel, log) in zip(axes.flat, panels):
        z = np.ma.masked_invalid(np.asarray(z, float))
        norm = None
        if log and z.count() and float(z.min()) > 0:
            norm = LogNorm(vmin=float(z.min()), vmax=float(z.max()))
        im = ax.imshow(z, origin="lower", extent=extent, aspect="auto", cmap="magma", norm=norm,
                       interpolation="nearest")
        fig.colorbar(im, ax=ax, label=clabel, shrink=0.9)
        for name, (mx, my) in (markers or {}).items():
            ax.plot(mx, my, "c^", ms=5)
            ax.annotate(name, (mx, my), fontsize=6, color="c", xytext=(3, 3), textcoords="offset points")
        ax.set_title(ptitle, fontsize=9)
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylabel(ylabel, fontsize=8)
        ax.tick_params(labelsize=7)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    if title:
        fig.suptitle(title, fontsize=10)
    return _save(fig, path)


def bars(path, labels, values, *, ylabel, title="", errors=None) -> Path:
    """One bar per label (e.g. the named mounts ranked by heading RMSE)."""
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(max(4.0, 0.6 * len(labels) + 2), 3.6))
    x = np.arange(len(labels))
    ax.bar(x, values, yerr=errors, color="C0", capsize=3)
    ax.set_xticks(x, labels, rotation=30, ha="right", fontsize=8)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title, fontsize=10)
    ax.grid(True, axis="y", alpha=0.3)
    return _save(fig, path)


def batch_figure(report: dict, path) -> Path:
    """Median and interquartile range of the report's metric per method, one panel per factor
    with more than one level, seeds aside (or the whole batch when none varies). Writes a PNG."""
    plt = _pyplot()
    path = Path(path)
    # seeds are replicates, not a factor to compare: their spread is in every panel
    panels = [(f, lv) for f, lv in report["factors"].items() if len(lv) > 1 and f != "seed"]
    if not panels:
        panels = [("all runs", {"all": report["overall"]})]
    methods = report["methods"]
    fig, axes = plt.subplots(len(panels), 1, figsize=(8, 2.6 * len(panels) + 0.6), squeeze=False)
    width = 0.8 / max(1, len(methods))
    for ax, (factor, levels) in zip(axes[:, 0], panels):
        names = list(levels)
        for j, m in enumerate(methods):
            xs, med, lo, hi = [], [], [], []
            for i, lv in enumerate(names):
                s = levels[lv].get(m, {})
                if s.get("q50") is None:
                    continue
                xs.append(i - 0.4 + width * (j + 0.5))
                med.append(s["q50"])
                lo.append(s["q50"] - s["q25"])
                hi.append(s["q75"] - s["q50"])
            if xs:
                ax.errorbar(xs, med, yerr=[lo, hi], fmt="o", capsize=3, label=m)
        ax.set_xticks(range(len(names)))
        ax.set_xticklabels([n[-24:] for n in names], fontsize=8)
        ax.set_title(factor, fontsize=9, loc="left")
        ax.set_ylabel(report["metric"].replace("_deg", " [deg]"), fontsize=8)
        ax.set_yscale("log")
        ax.grid(True, which="both", alpha=0.3)
    if axes[0, 0].get_legend_handles_labels()[0]:
        axes[0, 0].legend(fontsize=7, ncol=min(3, max(1, len(methods))), loc="best")
    fig.suptitle(f"batch {report.get('name') or ''}: {report['runs']} runs (median, 25-75 %)", fontsize=10)
    return _save(fig, path, dpi=110, bbox_inches=None)
