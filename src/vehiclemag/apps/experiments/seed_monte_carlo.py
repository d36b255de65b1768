"""The source paper's Monte Carlo (Bakırcı 2020, Fig. 3 and Table 1) for every calibrator.

Setting (the paper's Section 3, two-dimensional form of its Eq. 7): a magnetometer is
turned once through a full circle, ``n_readings`` readings (3,600: one per 0.1°), of a
horizontal field of ``horizontal_field_uT``. The reading is

    h_m = D⁻¹ S h_t − (b + d_hi) + γ,          S = diag(s_xx, s_yy), D symmetric,

(Eq. 7 solved for ``h_m``, misalignment neglected as in the paper) with random error
parameters: sensitivities ``1 ± sensitivity_error``, soft iron ``D = I + E`` with ``E``
symmetric, entries uniform in ``± soft_iron``, bias + hard iron uniform in ``± bias_uT``
per axis, and Gaussian noise γ of σ per axis. The phone lies flat (sensor x forward,
y left, z up) so that the 3D methods can run too: z reads the vertical field
(``inclination_deg``) plus noise, gravity is known, and the GNSS-aided method gets the
true course with ``course_sigma_deg`` noise.

Outputs:

* Fig. 3: ``fig3_cases`` random parameter sets, each row raw → centred (Eq. 1) →
  rotated (Eqs. 2-5) → scaled (Eq. 6), with the paper's own method.
* Table 1: ``table1_runs`` runs with ONE parameter set, per noise level σ in
  ``noise_uT``, for every method: the bias errors ``δ(b + d_hi)_x,y = |ĉ − c|`` per axis
  and scale/soft-iron errors ``δ(s + d_si)_x,y`` [µT], next to the paper's numbers
  (``paper_table``, transcribed in ``experiments/paper_table1.csv``).
* The Cramér–Rao bounds for the same geometry (:mod:`vehiclemag.estimation.crlb`, ``ellipse``
  parameter set: shape only, angles unknown) and the ratio of each method to them.

Scoring choices (the paper does not define its error measures beyond their symbols):

* Scale/soft iron, per axis k: ``‖row_k(P̂ − P)‖ · |B_h|`` [µT] where ``P = sqrtm(MᵀM)``
  is the rotation-free part of the true inverse soft iron ``M = S⁻¹D`` and ``P̂`` the
  same of the estimate, scaled by least squares onto ``P``. Without a heading reference
  the rotation part of ``M`` is a heading offset no magnetometer-only fit can see, and
  the paper's method has no absolute scale (its circle has the minor semi-axis as radius).
* Heading: RMSE of the heading of the corrected readings about their mean offset
  (``heading_rmse_deg``), and the offset itself (``heading_offset_deg``; shape-only
  methods inherit the unobservable rotation of ``D⁻¹S``, the GNSS-aided one does not).
* Bounds: the hard-iron per-axis standard deviation, a first-order (delta-method) bound
  on the soft-iron rows after the same scale matching (the component of δP normal to P),
  and the heading RMSE bound. They are for estimators without a heading reference; the
  GNSS-aided method knows the angles and may go below them. Methods are compared with them through the RMS of their errors over runs.
"""

from __future__ import annotations

import csv
from pathlib import Path

import numpy as np

from vehiclemag.estimation.calibration import CalibrationData
from vehiclemag.estimation.calibration.paper import paper_fit, paper_rotation
from vehiclemag.estimation.crlb import crlb_heading
from vehiclemag.errors import InputError
from vehiclemag.evaluation.evaluate import DEFAULT_METHODS, METHODS, make_calibrator
from vehiclemag.apps.experiments._progress import parallel_map
from vehiclemag.apps.experiments.config import Param, all_of, non_empty, non_negative, one_of, positive
from vehiclemag.apps.experiments.runner import Output, markdown_table
from vehiclemag.frames import wrap_pi

UT = 1e-6

PARAMETERS = (
    Param("n_readings", "int", 3600, "readings per full turn", positive),
    Param("horizontal_field_uT", "float", 60.0, "field turned through the plane [µT] (the paper: ~60 µT)",
          positive),
    Param("inclination_deg", "float", 0.0, "inclination of the field, for the vertical axis [deg]",
          lambda v: None if -85.0 <= v <= 85.0 else "must be within [-85, 85] deg"),
    Param("noise_uT", "list[float]", [0.15, 0.4, 1.0, 2.0, 5.0, 8.0], "noise σ per axis [µT]",
          all_of(non_empty, positive)),
    Param("smartphone_noise_uT", "float", 0.4,
          "the realistic smartphone noise level among noise_uT [µT] (AK09916 ~0.15 µT rms at 100 Hz, "
          "MMC5603 0.4 µT)", positive),
    Param("fig3_cases", "int", 4, "random parameter sets in the Fig. 3 reproduction", positive),
    Param("fig3_noise_uT", "float", 0.4, "noise of the Fig. 3 cases [µT]", non_negative),
    Param("table1_runs", "int", 15, "Monte Carlo runs with one parameter set (Table 1)", positive),
    Param("methods", "list[str]", list(DEFAULT_METHODS), "calibrators to compare (vehiclemag.evaluation.evaluate names)",
          all_of(non_empty, one_of(*METHODS))),
    Param("bias_uT", "float", 20.0, "bias + hard iron, uniform in ± this per axis [µT]", non_negative),
    Param("sensitivity_error", "float", 0.1, "sensitivities uniform in 1 ± this", non_negative),
    Param("soft_iron", "float", 0.15, "soft-iron matrix I + E, E symmetric with entries in ± this",
          lambda v: None if 0 <= v < 0.5 else "must be in [0, 0.5)"),
    Param("course_sigma_deg", "float", 1.0, "GNSS course noise for the GNSS-aided method [deg]", positive),
    Param("paper_table", "path", "paper_table1.csv", "the paper's Table 1 as CSV (experiments/paper_table1.csv)"),
)

ROMAN = ("I", "II", "III", "IV", "V", "VI", "VII", "VIII", "IX", "X", "XI", "XII", "XIII", "XIV", "XV")
COLUMNS = ("bias_x_uT", "bias_y_uT", "soft_x_uT", "soft_y_uT")


# ----------------------------------------------------------------------------- model
def draw_parameters(rng, *, bias_uT, sensitivity_error, soft_iron) -> dict:
    """One random error-parameter set of the paper's 2D Eq. 7 (SI)."""
    s = 1.0 + rng.uniform(-sensitivity_error, sensitivity_error, 2)
    e = rng.uniform(-soft_iron, soft_iron, (2, 2))
    d = np.eye(2) + 0.5 * (e + e.T)
    b = rng.uniform(-bias_uT, bias_uT, 2) * UT
    forward = np.linalg.inv(d) @ np.diag(s)  # h_m = D⁻¹ S h_t - (b + d_hi)
    return {"s": s, "d": d, "bias_T": b, "forward": forward, "offset_T": -b}


def readings(rng, par, *, n, b_h_T, b_v_T, sigma_T):
    """(heading (N,), true in-plane field (N, 2), readings (N, 3)) for one full turn with a random start."""
    psi = rng.uniform(0, 2 * np.pi) + 2 * np.pi * np.arange(n) / n
    h = b_h_T * np.stack([np.cos(psi), np.sin(psi)], axis=1)
    xy = h @ par["forward"].T + par["offset_T"]
    b = np.column_stack([xy, np.full(n, -b_v_T)]) + rng.normal(scale=sigma_T, size=(n, 3))
    return np.mod(psi, 2 * np.pi), h, b


def calibration_data(rng, psi, b, *, total_T, inclination_rad, course_sigma_rad) -> CalibrationData:
    n = len(psi)
    g = np.tile([0.0, 0.0, -1.0], (n, 1))
    return CalibrationData(
        t_s=np.arange(n) * 0.1, b_T=b, gravity_dir=g, f_mps2=-9.80665 * g,
        course_rad=np.mod(psi + rng.normal(scale=course_sigma_rad, size=n), 2 * np.pi),
        course_sigma_rad=np.full(n, course_sigma_rad), speed_mps=np.full(n, 10.0),
        b_earth_total_T=total_T, inclination_rad=inclination_rad, declination_rad=0.0)


def _sqrtm_spd(m):
    w, v = np.linalg.eigh(0.5 * (m + m.T))
    return (v * np.sqrt(np.clip(w, 0, None))) @ v.T


def shape_part(m2) -> np.ndarray:
    """The rotation-free (symmetric positive) factor ``sqrtm(MᵀM)`` of a 2x2 matrix."""
    return _sqrtm_spd(m2.T @ m2)


def score(result, par, psi, b, b_h_T) -> dict:
    """Table 1's errors and heading errors of one fitted result (NaN when refused)."""
    out = {"status": result.status, "reason": result.reason}
    if not result.usable:
        return dict(out, **{k: np.nan for k in COLUMNS}, heading_rmse_deg=np.nan, heading_offset_deg=np.nan)
    c_true = par["offset_T"]
    bias = np.abs(result.hard_iron_T[:2] - c_true) / UT
    p_true = shape_part(np.linalg.inv(par["forward"]))
    p_est = shape_part(np.asarray(result.soft_iron_inv)[:2, :2])
    p_est = p_est * (np.sum(p_est * p_true) / np.sum(p_est * p_est))
    soft = np.linalg.norm(p_est - p_true, axis=1) * b_h_T / UT
    corr = result.apply(b)
    e = wrap_pi(np.arctan2(corr[:, 1], corr[:, 0]) - psi)
    offset = float(np.angle(np.mean(np.exp(1j * e))))
    rmse = float(np.sqrt(np.mean(wrap_pi(e - offset) ** 2)))
    return dict(out, bias_x_uT=bias[0], bias_y_uT=bias[1], soft_x_uT=soft[0], soft_y_uT=soft[1],
                heading_rmse_deg=np.degrees(rmse), heading_offset_deg=np.degrees(offset))


def bounds(par, h_T, sigma_T, b_h_T) -> dict:
    """CRLB figures for the geometry of one turn (ellipse parameter set; see the module docstring)."""
    f = par["forward"]
    p_f = _sqrtm_spd(f @ f.T)  # F = P_f Q, Q a rotation: x = c + P_f (Q h)
    q = np.linalg.solve(p_f, f)
    hb = crlb_heading(h_T @ q.T, p_f, sigma_T, param_set="ellipse")
    hard_sd = np.sqrt(np.diag(hb.hard_iron_cov_T2)) / UT
    # soft iron: d(r A⁻¹)/dθ_k = -r A⁻¹ E_k A⁻¹ with A = r P_f (crlb's forward map, r = |h|)
    r = float(np.mean(np.linalg.norm(h_T, axis=1)))
    a_inv = np.linalg.inv(r * p_f)
    basis = (np.array([[1.0, 0], [0, 0]]), np.array([[0, 1.0], [1, 0]]), np.array([[0, 0], [0, 1.0]]))
    g = np.stack([-r * a_inv @ e @ a_inv for e in basis], axis=-1)  # (2, 2, 3)
    # the score matches the scale first: only the part of δP normal to P counts
    p_inv = np.linalg.inv(p_f)
    g = g - p_inv[:, :, None] * (np.einsum("ij,ijk->k", p_inv, g) / np.sum(p_inv * p_inv))[None, None, :]
    cov_a = hb.param_cov[2:, 2:]
    var_rows = np.einsum("ijk,kl,ijl->i", g, cov_a, g)
    soft_sd = np.sqrt(var_rows) * b_h_T / UT
    return {"crlb_bias_x_uT": hard_sd[0], "crlb_bias_y_uT": hard_sd[1], "crlb_soft_x_uT": soft_sd[0],
            "crlb_soft_y_uT": soft_sd[1], "crlb_heading_rmse_deg": np.degrees(hb.heading_rmse_rad)}


def load_paper_table(path: Path) -> list[dict]:
    """The paper's Table 1 (run, four columns [µT]) from the CSV (``#`` lines are notes)."""
    if not Path(path).is_file():
        raise InputError(f"[parameters].paper_table: {path} not found (the repository's "
                         "experiments/paper_table1.csv)")
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(line for line in fh if not line.startswith("#")))
    try:
        return [{"run": r["run"], **{k: float(r[k]) for k in COLUMNS}} for r in rows]
    except (KeyError, ValueError) as err:
        raise InputError(f"{path}: expected columns run,{','.join(COLUMNS)} ({err})") from None


# ----------------------------------------------------------------------------- work units
def _one_run(task):
    """All methods on one turn: task = (noise index, run, sigma, seed words, params)."""
    i_noise, run, sigma_T, seed, p, par = task
    rng = np.random.default_rng(np.random.SeedSequence(seed, spawn_key=(1, i_noise, run)))
    b_h = p["horizontal_field_uT"] * UT
    inc = np.radians(p["inclination_deg"])
    psi, h, b = readings(rng, par, n=p["n_readings"], b_h_T=b_h, b_v_T=b_h * np.tan(inc), sigma_T=sigma_T)
    data = calibration_data(rng, psi, b, total_T=b_h / np.cos(inc), inclination_rad=inc,
                            course_sigma_rad=np.radians(p["course_sigma_deg"]))
    rows = []
    for name in p["methods"]:
        res = make_calibrator(name).fit(data).result_
        rows.append(dict(noise_uT=sigma_T / UT, run=run + 1, method=name, fitted=res.method,
                         **score(res, par, psi, b, b_h)))
    return rows


def _fig3_case(rng, p, par, sigma_T):
    b_h = p["horizontal_field_uT"] * UT
    _, _, b = readings(rng, par, n=p["n_readings"], b_h_T=b_h, b_v_T=0.0, sigma_T=sigma_T)
    v = b[:, :2]
    fit = paper_fit(v)
    centred = v - fit.hard_iron_T
    rotated = centred @ paper_rotation(fit.theta_rad).T
    scaled = rotated * np.array([fit.sigma, 1.0])
    return {"raw": v / UT, "centred": centred / UT, "rotated": rotated / UT, "scaled": scaled / UT}, fit


def _rms(x):
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(np.sqrt(np.mean(x * x))) if x.size else np.nan


def _mean(x):
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(x.mean()) if x.size else np.nan


def _max(x):
    x = np.asarray(x, float)
    x = x[np.isfinite(x)]
    return float(x.max()) if x.size else np.nan


def paper_equivalent_noise(noise_uT, bias_mean_uT, target_uT):
    """σ at which the paper's method's mean bias error reaches ``target_uT`` (log-log
    interpolation over the noise levels run), or None outside the range run."""
    x, y = np.log(np.asarray(noise_uT, float)), np.log(np.asarray(bias_mean_uT, float))
    order = np.argsort(x)
    x, y = x[order], y[order]
    if not np.all(np.isfinite(y)) or not y.min() <= np.log(target_uT) <= y.max() or np.any(np.diff(y) <= 0):
        return None
    return float(np.exp(np.interp(np.log(target_uT), y, x)))


# ----------------------------------------------------------------------------- experiment
def run(p: dict, ctx) -> Output:
    from vehiclemag.apps import plotting

    paper = load_paper_table(p["paper_table"])
    rng = np.random.default_rng(np.random.SeedSequence(ctx.seed, spawn_key=(0,)))
    draw = {k: p[k] for k in ("bias_uT", "sensitivity_error", "soft_iron")}

    # --- Fig. 3: four random parameter sets, the paper's steps
    cases, case_rows = [], []
    for k in range(p["fig3_cases"]):
        par = draw_parameters(rng, **draw)
        case, fit = _fig3_case(rng, p, par, p["fig3_noise_uT"] * UT)
        case["label"] = f"case {k + 1}"
        cases.append(case)
        case_rows.append({"case": k + 1, "s_xx": par["s"][0], "s_yy": par["s"][1], "d_xx": par["d"][0, 0],
                          "d_xy": par["d"][0, 1], "d_yy": par["d"][1, 1], "bias_x_uT": par["bias_T"][0] / UT,
                          "bias_y_uT": par["bias_T"][1] / UT, "noise_uT": p["fig3_noise_uT"],
                          "theta_deg": np.degrees(fit.theta_rad), "sigma": fit.sigma})
    figures = [plotting.paper_steps(cases, ctx.figure("fig3_paper_steps"))]

    # --- Table 1: one parameter set, runs x noise levels x methods
    par = draw_parameters(rng, **draw)
    noise = list(p["noise_uT"])
    if p["smartphone_noise_uT"] not in noise:
        noise.append(p["smartphone_noise_uT"])
    noise = sorted(noise)
    tasks = [(i, r, s * UT, ctx.seed, p, par) for i, s in enumerate(noise) for r in range(p["table1_runs"])]
    results = parallel_map(_one_run, tasks, workers=ctx.workers, label="seed_monte_carlo runs", quiet=ctx.quiet)
    runs = [row for rows in results for row in rows]

    b_h = p["horizontal_field_uT"] * UT
    turn = 2 * np.pi * np.arange(p["n_readings"]) / p["n_readings"]
    h_geom = b_h * np.stack([np.cos(turn), np.sin(turn)], axis=1)
    crlb_rows = [dict(noise_uT=s, **bounds(par, h_geom, s * UT, b_h)) for s in noise]
    crlb_by = {r["noise_uT"]: r for r in crlb_rows}

    summary = []
    for s in noise:
        for name in p["methods"]:
            rs = [r for r in runs if r["noise_uT"] == s and r["method"] == name]
            used = [r for r in rs if r["status"] != "refused"]
            col = {k: [r[k] for r in used] for k in (*COLUMNS, "heading_rmse_deg", "heading_offset_deg")}
            cb = crlb_by[s]
            bias_rms = _rms(col["bias_x_uT"] + col["bias_y_uT"])
            crlb_bias = float(np.sqrt((cb["crlb_bias_x_uT"] ** 2 + cb["crlb_bias_y_uT"] ** 2) / 2))
            soft_rms = _rms(col["soft_x_uT"] + col["soft_y_uT"])
            crlb_soft = float(np.sqrt((cb["crlb_soft_x_uT"] ** 2 + cb["crlb_soft_y_uT"] ** 2) / 2))
            head = _rms(col["heading_rmse_deg"])
            summary.append({
                "noise_uT": s, "method": name, "runs": len(rs), "refused": len(rs) - len(used),
                "bias_x_mean_uT": _mean(col["bias_x_uT"]), "bias_y_mean_uT": _mean(col["bias_y_uT"]),
                "bias_max_uT": _max(col["bias_x_uT"] + col["bias_y_uT"]),
                "soft_x_mean_uT": _mean(col["soft_x_uT"]), "soft_y_mean_uT": _mean(col["soft_y_uT"]),
                "soft_max_uT": _max(col["soft_x_uT"] + col["soft_y_uT"]),
                "bias_rms_uT": bias_rms, "soft_rms_uT": soft_rms, "heading_rmse_deg": head,
                "heading_offset_mean_deg": _mean(col["heading_offset_deg"]),
                "crlb_bias_axis_uT": crlb_bias, "crlb_soft_axis_uT": crlb_soft,
                "crlb_heading_rmse_deg": cb["crlb_heading_rmse_deg"],
                "bias_crlb_ratio": bias_rms / crlb_bias, "soft_crlb_ratio": soft_rms / crlb_soft,
                "heading_crlb_ratio": head / cb["crlb_heading_rmse_deg"],
            })
    pcol = {k: [r[k] for r in paper] for k in COLUMNS}
    summary.append({"noise_uT": None, "method": "source paper (Table 1)", "runs": len(paper), "refused": 0,
                    "bias_x_mean_uT": _mean(pcol["bias_x_uT"]), "bias_y_mean_uT": _mean(pcol["bias_y_uT"]),
                    "bias_max_uT": _max(pcol["bias_x_uT"] + pcol["bias_y_uT"]),
                    "soft_x_mean_uT": _mean(pcol["soft_x_uT"]), "soft_y_mean_uT": _mean(pcol["soft_y_uT"]),
                    "soft_max_uT": _max(pcol["soft_x_uT"] + pcol["soft_y_uT"]),
                    "bias_rms_uT": _rms(pcol["bias_x_uT"] + pcol["bias_y_uT"]),
                    "soft_rms_uT": _rms(pcol["soft_x_uT"] + pcol["soft_y_uT"])})

    def srow(s, name):
        return next(r for r in summary if r["noise_uT"] == s and r["method"] == name)

    # the noise at which the paper's own method matches the paper's mean bias error
    paper_bias = 0.5 * (summary[-1]["bias_x_mean_uT"] + summary[-1]["bias_y_mean_uT"])
    ours = [0.5 * (srow(s, "paper")["bias_x_mean_uT"] + srow(s, "paper")["bias_y_mean_uT"]) for s in noise] \
        if "paper" in p["methods"] else None
    equiv = paper_equivalent_noise(noise, ours, paper_bias) if ours else None

    # --- side by side with the paper's runs: ours at the smartphone level and at the level nearest `equiv`
    compare = [p["smartphone_noise_uT"]]
    if equiv is not None:
        near = min(noise, key=lambda s: abs(np.log(s / equiv)))
        if near not in compare:
            compare.append(near)
    side = []
    for k, pr in enumerate(paper):
        side.append({"run": pr["run"], "source": "paper Table 1", "noise_uT": None,
                     **{c: pr[c] for c in COLUMNS}})
    for s in compare:
        for name in p["methods"]:
            for r in [r for r in runs if r["noise_uT"] == s and r["method"] == name][:len(paper)]:
                side.append({"run": ROMAN[r["run"] - 1] if r["run"] <= len(ROMAN) else str(r["run"]),
                             "source": name, "noise_uT": s, **{c: r[c] for c in COLUMNS}})

    # --- figures
    methods = p["methods"]
    styles = {"CRLB": "k--"}
    paper_soft = 0.5 * (summary[-1]["soft_x_mean_uT"] + summary[-1]["soft_y_mean_uT"])
    figures.append(plotting.lines(
        ctx.figure("noise_sweep_bias"), noise,
        {**{m: [srow(s, m)["bias_rms_uT"] for s in noise] for m in methods},
         "CRLB": [srow(s, methods[0])["crlb_bias_axis_uT"] for s in noise]},
        xlabel="noise σ per axis [µT]", ylabel="hard-iron error per axis, RMS over runs [µT]",
        title=f"Table 1 setting: bias error vs noise ({p['table1_runs']} runs, {p['n_readings']} readings)",
        logx=True, logy=True, hlines={f"paper's Table 1 mean ({paper_bias:.2f} µT)": paper_bias}, styles=styles))
    figures.append(plotting.lines(
        ctx.figure("noise_sweep_soft"), noise,
        {**{m: [srow(s, m)["soft_rms_uT"] for s in noise] for m in methods},
         "CRLB": [srow(s, methods[0])["crlb_soft_axis_uT"] for s in noise]},
        xlabel="noise σ per axis [µT]", ylabel="scale/soft-iron error per axis, RMS [µT]",
        title="Table 1 setting: scale/soft-iron error vs noise", logx=True, logy=True,
        hlines={f"paper's Table 1 mean ({paper_soft:.2f} µT)": paper_soft}, styles=styles))
    figures.append(plotting.lines(
        ctx.figure("noise_sweep_heading"), noise,
        {**{m: [srow(s, m)["heading_rmse_deg"] for s in noise] for m in methods},
         "CRLB": [srow(s, methods[0])["crlb_heading_rmse_deg"] for s in noise]},
        xlabel="noise σ per axis [µT]", ylabel="heading RMSE about the mean offset [deg]",
        title="Table 1 setting: heading error vs noise", logx=True, logy=True, styles=styles))
    series = {"paper Table 1": [r["bias_x_uT"] for r in paper]}
    for s in compare:
        if "paper" in methods:
            rs = [r for r in runs if r["noise_uT"] == s and r["method"] == "paper"][:len(paper)]
            series[f"paper's method, σ = {s:g} µT"] = [r["bias_x_uT"] for r in rs] + \
                [np.nan] * (len(paper) - len(rs))
    figures.append(plotting.grouped_points(ctx.figure("table1_bias_x"), [r["run"] for r in paper], series,
                                           ylabel="δ(b + d_hi)_x [µT]", title="Table 1, bias error x, per run"))

    # --- summary text
    smart = p["smartphone_noise_uT"]
    rows_s = [r for r in summary if r["noise_uT"] == smart]
    usable = [r for r in rows_s if np.isfinite(r["bias_rms_uT"])]
    best = min(usable, key=lambda r: r["bias_rms_uT"]) if usable else None
    head = {"paper_table1_bias_mean_uT": paper_bias, "paper_table1_soft_mean_uT": paper_soft,
            "paper_equivalent_noise_uT": equiv, "smartphone_noise_uT": smart}
    if "paper" in methods:
        pm = srow(smart, "paper")
        head.update(paper_method_bias_rms_uT=pm["bias_rms_uT"], paper_method_soft_rms_uT=pm["soft_rms_uT"],
                    paper_method_heading_rmse_deg=pm["heading_rmse_deg"])
    if best:
        head.update(best_method=best["method"], best_bias_rms_uT=best["bias_rms_uT"],
                    best_soft_rms_uT=best["soft_rms_uT"], best_heading_rmse_deg=best["heading_rmse_deg"],
                    crlb_bias_axis_uT=best["crlb_bias_axis_uT"], crlb_soft_axis_uT=best["crlb_soft_axis_uT"],
                    crlb_heading_rmse_deg=best["crlb_heading_rmse_deg"])
    keys = ["method", "refused", "bias_x_mean_uT", "bias_y_mean_uT", "bias_max_uT", "soft_x_mean_uT",
            "soft_y_mean_uT", "soft_max_uT", "heading_rmse_deg", "bias_crlb_ratio", "soft_crlb_ratio",
            "heading_crlb_ratio"]
    text = [
        f"One error-parameter set (s = {np.round(par['s'], 3).tolist()}, D = {np.round(par['d'], 3).tolist()}, "
        f"b + d_hi = {np.round(par['bias_T'] / UT, 2).tolist()} µT), {p['table1_runs']} runs of "
        f"{p['n_readings']} readings on a {p['horizontal_field_uT']:g} µT circle.",
        "",
        f"**At the smartphone noise level σ = {smart:g} µT** (means over runs, µT; ratios are RMS / CRLB):",
        "", markdown_table(rows_s + [summary[-1]], keys), "",
    ]
    if equiv is not None:
        text.append(f"The paper's own method reaches the paper's mean bias error ({paper_bias:.2f} µT) at "
                    f"σ ≈ {equiv:.1f} µT per axis in this setting: the paper's Table 1 corresponds to a noisy "
                    "sensor (or to error sources it does not state).")
    else:
        text.append("The paper's mean bias error is outside the range of noise levels run; no equivalent "
                    "noise level is estimated.")
    if best:
        text.append(f"Best method at σ = {smart:g} µT (lowest hard-iron RMS): **{best['method']}**, "
                    f"{best['bias_rms_uT']:.3f} µT vs CRLB {best['crlb_bias_axis_uT']:.3f} µT per axis; heading "
                    f"{best['heading_rmse_deg']:.3f}° vs CRLB {best['crlb_heading_rmse_deg']:.3f}°.")
    text += ["", "Fig. 3 cases (parameters): ", "", markdown_table(case_rows), ""]
    return Output(tables={"runs": runs, "summary": summary, "crlb": crlb_rows, "table1_side_by_side": side,
                          "fig3_cases": case_rows},
                  figures=figures, summary="\n".join(text), headline=head)
