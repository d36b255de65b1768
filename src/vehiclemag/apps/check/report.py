"""What a check prints and writes: the table, the JSON and JUnit XML (one test case per case × seed × calibrator)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

from vehiclemag.apps.check.run import Outcome

_COLUMNS = (("heading_rmse_deg", "RMSE °"), ("heading_p95_deg", "p95 °"), ("crlb_ratio", "×CRLB"),
            ("hard_iron_error_uT", "c err µT"))


def _fmt(v) -> str:
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return f"{v:.2f}" if isinstance(v, float) else str(v)


def table(outcomes: list[Outcome]) -> str:
    """A fixed-width table: one row per outcome, the verdict and the first failing figure."""
    head = ["case", "calibrator", "status", *[h for _, h in _COLUMNS], "verdict"]
    rows = []
    for o in outcomes:
        s = o.scores
        verdict = "pass" if o.passed else "FAIL: " + (o.error or o.failures[0])
        rows.append([o.case + ("" if o.seed is None else f" #{o.seed}"), o.calibrator, str(s.get("status", "-")),
                     *[_fmt(s.get(k)) for k, _ in _COLUMNS], verdict])
    widths = [max(len(str(r[i])) for r in [head, *rows]) for i in range(len(head) - 1)]
    lines = ["  ".join(str(c).ljust(w) for c, w in zip(r[:-1], widths)) + "  " + r[-1] for r in [head, *rows]]
    n_fail = sum(not o.passed for o in outcomes)
    lines.append(f"{len(outcomes) - n_fail} passed, {n_fail} failed")
    return "\n".join(lines)


def as_json(suite, outcomes: list[Outcome]) -> dict:
    return {
        "suite": suite.name,
        "passed": all(o.passed for o in outcomes),
        "n_passed": sum(o.passed for o in outcomes),
        "n_failed": sum(not o.passed for o in outcomes),
        "outcomes": [{"case": o.case, "seed": o.seed, "calibrator": o.calibrator, "passed": o.passed,
                      "failures": list(o.failures), "error": o.error or None, "elapsed_s": o.elapsed_s,
                      "scores": o.scores} for o in outcomes],
    }


def junit_xml(suite, outcomes: list[Outcome]) -> bytes:
    """JUnit XML as CI systems read it: a failure's message names the case, the figure and the threshold."""
    root = ET.Element("testsuites", name="vehiclemag check")
    ts = ET.SubElement(root, "testsuite", name=suite.name, tests=str(len(outcomes)),
                       failures=str(sum(bool(o.failures) for o in outcomes)),
                       errors=str(sum(bool(o.error) for o in outcomes)),
                       time=f"{sum(o.elapsed_s for o in outcomes):.3f}")
    for o in outcomes:
        tc = ET.SubElement(ts, "testcase", classname=f"{suite.name}.{o.case}", name=o.test_name,
                           time=f"{o.elapsed_s:.3f}")
        if o.error:
            ET.SubElement(tc, "error", message=f"{o.test_name}: {o.error}", type="error").text = o.error
        elif o.failures:
            msg = f"{o.test_name}: " + "; ".join(o.failures)
            ET.SubElement(tc, "failure", message=msg, type="threshold").text = "\n".join(o.failures)
        out = ", ".join(f"{k}={_fmt(v)}" for k, v in o.scores.items() if k != "reason")
        ET.SubElement(tc, "system-out").text = out
    ET.indent(root)
    return ET.tostring(root, encoding="utf-8", xml_declaration=True)
