"""Evaluate calibrators on a log: calibrate on the first part, score headings on the rest.

``evaluate_log(log, methods="all", train_fraction=0.3)`` -> :class:`.result.Evaluation`
(``.as_dict()`` is the JSON of ``vehiclemag evaluate --json``). The steps, one module each:

* :mod:`.protocol` -- the split by time, the reference (truth or gated GNSS course), the
  mount, the noise, and :mod:`.tilt` -- the gravity of each part;
* :mod:`.strategies` -- per calibrator, by its declared tags: fit (batch on the training
  part, or causal over the whole log) and headings on both parts;
* :mod:`.truth` -- parameter errors against a simulated log's truth;
* :mod:`.bounds` -- the Cramér-Rao bound of the heading RMSE;
* :mod:`.result` -- the scores and the per-sample headings they were computed from.

Metrics per method (µT and degrees at the edge): heading RMSE / p95 |e| / max |e| over the
scored test samples; with truth the hard- and soft-iron errors; the bound and the ratio
RMSE / bound. Refused methods are reported with their status and reason and null metrics.
"""

from __future__ import annotations

import numpy as np

from vehiclemag.errors import InputError
from vehiclemag.estimation.calibration import Calibrator
from vehiclemag.estimation.calibration.as_logged import judge_calibrated_field
from vehiclemag.estimation.calibration.diagnostics import DEFAULT_RULES
from vehiclemag.estimation.calibration.fixed import FixedCalibrator
from vehiclemag.estimation.calibration.registry import (DEFAULT_METHODS, make_calibrator, registered,
                                                        resolve_calibrators, resolve_methods)
from vehiclemag.estimation.calibration.vertical import complete_vertical
from vehiclemag.frames import wrap_pi

from .bounds import BoundInputs, heading_bound
from .gnss_latency import corrected_log, latency_mismatch_note
from .protocol import (REFERENCES, Protocol, Setting, earth_model_for, noise_sigma_from_metadata,
                       noise_sigma_from_readings, prepare)
from .result import METRIC_KEYS, Evaluation, HeadingSeries, MethodEvaluation
from .strategies import comparison_axes, comparison_kind, strategy_for
from .tilt import TILT_MODES, gravity_for, gravity_parts, resolve_tilt
from .heading_fusion import fused_run
from .train_log import join_for_training
from .truth import truth_errors

#: Every method name :func:`evaluate_log` knows (the registry at import; see
#: :func:`vehiclemag.estimation.calibration.registry.register` to add one).
METHODS = registered()


def _stats(err):
    a = np.abs(err)
    return float(np.sqrt(np.mean(err**2))), float(np.percentile(a, 95)), float(a.max())


def _series(s: Setting, run, e_test) -> HeadingSeries:
    rt, rs = s.ref_train, s.ref_test
    n_train = s.train.n
    e_train = wrap_pi(run.heading_train_rad[rt.rows] - rt.heading_rad)
    rows = np.concatenate([rt.rows, n_train + rs.rows]).astype(int)
    return HeadingSeries(t_s=s.data.t_s[rows], sample=s.rows[rows],
                         heading_rad=np.concatenate([run.heading_train_rad[rt.rows], run.heading_test_rad[rs.rows]]),
                         reference_rad=np.concatenate([rt.heading_rad, rs.heading_rad]),
                         error_rad=np.concatenate([e_train, e_test]),
                         test=np.concatenate([np.zeros(len(rt.rows), bool), np.ones(len(rs.rows), bool)]),
                         causal=run.causal)


def evaluate_method(name: str, cal: Calibrator, s: Setting) -> MethodEvaluation:
    """Fit one (unfitted) calibrator in the setting ``s`` and score it."""
    tags = cal.tags()
    me = MethodEvaluation(name=name, status="refused", param_set=tags.crlb_label)
    strategy = strategy_for(tags)
    try:
        res = strategy.fit(cal, s)
    except np.linalg.LinAlgError:
        me.reason = ("fit failed: the training readings do not determine it (singular equations: too few "
                     "distinct samples or headings)")
        return me
    except (InputError, ValueError) as err:
        me.reason = f"fit failed: {err}"
        return me
    me.result = res
    me.status, me.reason = res.status, res.reason
    if s.train_steps:
        from vehiclemag.io.steps import describe_steps

        steps = (f"the OS recalibrated the field {len(s.train_steps)} times in the training part "
                 f"({describe_steps(s.train_steps, limit=3)})")
        if not res.usable:
            me.reason += f"; {steps}"
        elif not tags.input_calibrated:
            # one fixed calibration fitted across the OS's steps is wrong on one side of each,
            # whatever its residual says; the field as logged (input_calibrated) is not
            me.status, me.reason = "refused", (f"{steps}: one fixed calibration fitted across them is wrong on "
                                               "one side of each (log the uncalibrated field, or train on a "
                                               "stretch without steps)")
            return me
    if res.usable and tags.input_calibrated and s.test.b_earth_total_T is not None:
        # nothing was fitted: the OS's calibration it passes through must hold where it is
        # scored too (the OS recalibrates at any time), by the same magnitude rule as in its fit
        rules = cal.get_params().get("rules", DEFAULT_RULES)
        st, why, diag = judge_calibrated_field(s.test.b_T, float(s.test.b_earth_total_T), rules)
        me.details["scored_part_field_radius_uT"] = diag.field_radius_T * 1e6
        if st != "ok":
            why = (f"in the scored part the field as logged is not a calibrated one ({why}): the OS calibration "
                   "this method passes through does not hold there")
            if st == "refused":
                me.status, me.reason = "refused", why
                return me
            me.status, me.reason = "flagged", "; ".join(m for m in (me.reason, why) if m)
    if res.usable and s.mount_refused and tags.output_frame != "body_level":
        # a sensor-frame heading needs the phone's yaw in the car; an identity guess is no estimate
        me.status, me.reason = "refused", f"needs the mount orientation, whose estimate was refused ({s.mount_reason})"
        return me
    run = strategy.run(cal, res, s)
    if run is None:
        return me
    if run.causal and me.status == "ok":
        # its own convergence test: the test part is corrected by the estimate before each
        # sample, so until the recursion converges the scored headings use an unsettled one
        t_conv = run.details.get("t_converged_s")
        if t_conv is None or t_conv > s.t_split_s:
            me.status = "flagged"
            me.reason = ("the recursion had not converged by the cut at t = "
                         f"{s.t_split_s - s.data.t_s[0]:.0f} s" + ("" if t_conv is None else
                         f" (it converged at t = {t_conv - s.data.t_s[0]:.0f} s)") +
                         ": the scored headings before that were corrected by an unconverged estimate")
    if s.protocol.heading in ("gyro", "gyro_track"):
        run = fused_run(run, s, track_hard_iron=s.protocol.heading == "gyro_track")
    kind = comparison_kind(tags, res)
    axes = comparison_axes(kind, res, s)
    me.details.update(run.details)
    rows, psi_ref = s.ref_test.rows, s.ref_test.heading_rad
    e = wrap_pi(run.heading_test_rad[rows] - psi_ref)
    me.headings = _series(s, run, e)
    if not run.scored:
        if len(e):  # the causal scores of a recursion that ends refused: details only
            me.details["causal_heading_rmse_deg"] = float(np.degrees(np.sqrt(np.mean(e**2))))
        return me
    if len(e):
        me.heading_rmse_rad, me.heading_p95_rad, me.heading_max_rad = _stats(e)
        me.details["heading_mean_deg"] = float(np.degrees(np.mean(e)))
    me.n_scored = len(e)
    pr = run.params_result
    if s.truth is not None and pr is not None and pr.usable:
        me.hard_iron_error_T, me.soft_iron_error_T = truth_errors(kind, pr, axes, s.truth,
                                                                  absolute_scale=tags.absolute_scale)
    try:
        me.crlb_heading_rmse_rad = heading_bound(BoundInputs(
            kind=kind, param_set=tags.crlb_param_set, heading_reference=tags.heading_reference,
            rotation=tags.rotation_from_gnss, result=run.bound_result, axes=axes, truth=s.truth, train=s.train,
            test=s.test, score_rows=rows, reference_rad=psi_ref, sigma_T=s.noise_sigma_T))
    except (np.linalg.LinAlgError, ValueError, InputError) as err:
        me.details["crlb_error"] = str(err)
    return me


def evaluate_log(log, methods="all", train_fraction: float = 0.3, *, tilt: str = "auto",
                 tilt_tau_s: float = 5.0, mount=None, min_speed_mps: float = 5.0,
                 max_course_sigma_deg: float = 3.0, max_match_s: float = 0.05,
                 noise_sigma_T: float | None = None, train_log=None, heading: str = "field",
                 fit_min_speed_mps: float | None = None, fit_max_course_sigma_deg: float | None = None,
                 date=None, gnss_latency="auto") -> Evaluation:
    """Calibrate each method on the first ``train_fraction`` of ``log`` (by time), score on the rest.

    log : :class:`~vehiclemag.sensing.sensor_log.SensorLog` (simulated with truth, or a real log).
    methods : ``"all"`` (:data:`DEFAULT_METHODS`), a comma-separated string, or a list of
        registered names (:data:`METHODS`), :class:`~vehiclemag.estimation.calibration.Calibrator`
        instances (named by their ``name``; cloned, not fitted in place) and ``(name, instance)``
        pairs, or a ``{name: instance}`` mapping.
    train_fraction : share of the log's duration used for calibration, in (0, 1).
    tilt : ``"auto"`` (default: ``"imu"`` with a gyroscope, else ``"accelerometer"``),
        ``"imu"``, ``"accelerometer"``, ``"truth"`` (simulated logs) or ``"none"``.
    tilt_tau_s : time constant of the gravity low-pass of ``tilt="accelerometer"`` [s].
    mount : ``R_body_from_phone`` (3, 3) to use; default the log's known mount or, on a
        real log, the estimate on the training part.
    min_speed_mps, max_course_sigma_deg : gates of the GNSS-course reference (real logs) and of
        the course-aided fits.
    fit_min_speed_mps, fit_max_course_sigma_deg : other gates for the fits only (e.g. slow
        calibration circles scored on a drive at the reference gates).
    max_match_s : largest gap between a GNSS fix and the magnetometer sample scored against it.
    noise_sigma_T : magnetometer noise for the CRLB [T]; default from the metadata or the data.
    date : the Earth-field model's date when the log has no absolute time (ISO text or date).
    heading : ``"field"`` (default: each sample's corrected field), ``"gyro"`` (the
        magnetometer headings fused with the gyroscope, :mod:`.heading_fusion`) or
        ``"gyro_track"`` (fused, with the fit's residual hard iron tracked as well).
    train_log : a separate :class:`SensorLog` to calibrate on (same mount): every method is then
        fitted on all of it and scored on all of ``log`` (:mod:`.train_log`); ``train_fraction``
        is not used.

    gnss_latency : ``"auto"`` (default) or seconds: the time by which the GNSS stamps lag the
        instants they describe on the IMU clock. ``"auto"`` estimates it on each log (the
        training log's is its own) from the course change between moving fixes against the
        gyroscope (:mod:`.gnss_latency`; nothing is shifted where the estimate refuses); a
        number is applied to every log; ``0`` uses the stamps as logged. The GNSS stamps are
        moved back by it before anything uses them: the reference, the course-aided fits, the
        tilt filter. The default is ``"auto"`` because it is what the measurements support:
        on the real car logs (docs/real-logs.md) the estimate moves gautham-ramkumar's GNSS
        by its -0.25 s and refuses on MakiseYuki (too few turning fixes), and on simulated
        logs it recovers the receiver's latency and holds the CI gate (docs/evaluation.md).

    A log with a GNSS course but no course sigma gets one estimated from the speed
    (:func:`vehiclemag.sensing.gnss_course.with_course_sigma`, said in the notes).

    Each method's :attr:`MethodEvaluation.headings` holds the per-sample headings it was
    scored on (:meth:`Evaluation.headings_table` for all of them).

    >>> from vehiclemag.drive.reference_drive import reference_drive  # doctest: +SKIP
    >>> ev = evaluate_log(reference_drive(), methods="ellipse,gyro_aligned")  # doctest: +SKIP
    >>> ev.best(), ev.methods["gyro_aligned"].headings.rms_deg("test")  # doctest: +SKIP
    """
    cals = resolve_calibrators(methods)
    protocol = Protocol(train_fraction=train_fraction, tilt=tilt, tilt_tau_s=tilt_tau_s, mount=mount,
                        min_speed_mps=min_speed_mps, max_course_sigma_deg=max_course_sigma_deg,
                        max_match_s=max_match_s, noise_sigma_T=noise_sigma_T, heading=heading,
                        fit_min_speed_mps=fit_min_speed_mps, fit_max_course_sigma_deg=fit_max_course_sigma_deg,
                        date=date, gnss_latency=gnss_latency)
    protocol.check(log)
    cals = [(name, protocol.with_fit_gates(cal)) for name, cal in cals]
    notes, t_cut, latency = [], None, {}
    log, latency["scored"] = _corrected(log, protocol, "the scored log" if train_log is not None else "the log",
                                        notes)
    if train_log is not None:
        train_log, latency["training"] = _corrected(train_log, protocol, "the training log", notes)
        log, t_cut, join_notes = join_for_training(train_log, log)
        notes = join_notes + notes
    # a calibration given as a result was fitted elsewhere: say when its GNSS stamps were moved differently
    notes += [n for n in (latency_mismatch_note(cal.gnss_latency, latency["scored"], name)
                          for name, cal in cals if isinstance(cal, FixedCalibrator)) if n]
    s = prepare(log, protocol, t_split_s=t_cut, notes=notes)
    out = {name: evaluate_method(name, cal, s) for name, cal in cals}
    return Evaluation(reference=s.reference, samples=s.n_scored, methods=out, train_fraction=float(train_fraction),
                      t_split_s=s.t_split_s, n_train=s.train.n, n_test=s.test.n, noise_sigma_T=s.noise_sigma_T,
                      noise_source=s.noise_source, mount_source=s.mount_source, tilt=s.tilt_description,
                      notes=s.notes, mount_estimate=s.mount_estimate, train_log=train_log is not None,
                      gnss_latency=latency)


def _corrected(log, protocol: Protocol, label: str, notes: list):
    """``log`` prepared by :func:`.gnss_latency.corrected_log` (course sigma filled, GNSS
    stamps corrected by the protocol's latency, at the reference gates); its notes appended
    to ``notes``; returns (log, latency record)."""
    log, record, more = corrected_log(log, protocol.gnss_latency, min_speed_mps=protocol.min_speed_mps,
                                      max_course_sigma_rad=np.radians(protocol.max_course_sigma_deg), label=label)
    notes += more
    return log, record


__all__ = ["DEFAULT_METHODS", "Evaluation", "HeadingSeries", "METHODS", "METRIC_KEYS", "MethodEvaluation",
           "Protocol", "REFERENCES", "TILT_MODES", "complete_vertical", "earth_model_for", "evaluate_log",
           "evaluate_method", "gravity_for", "gravity_parts", "make_calibrator", "noise_sigma_from_metadata",
           "noise_sigma_from_readings", "resolve_methods", "resolve_tilt"]
