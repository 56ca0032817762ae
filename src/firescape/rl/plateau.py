"""Is a training curve flat? The plateau test behind "trained until flat" (a fire agent's card, and
``stop: flat`` in ``firescape train-fire``)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from typing import Any

import numpy as np

PLATEAU_FRACTION = 0.2  # the last fifth of the run
PLATEAU_TOLERANCE = 0.1  # of the run's rise

__all__ = ["PLATEAU_FRACTION", "PLATEAU_TOLERANCE", "plateau"]


def _rounded(value: float) -> float | None:
    return None if value is None or math.isnan(value) else round(float(value), 3)


def plateau(
    rows: Sequence[dict[str, Any]],
    key: str = "fire_reward",
    fraction: float = PLATEAU_FRACTION,
    tolerance: float = PLATEAU_TOLERANCE,
) -> dict[str, Any]:
    """Is the curve ``rows[*][key]`` (against ``step``) flat over the last ``fraction`` of the run?

    A least-squares line (SciPy's ``linregress``) through the summaries in the window gives the change
    across the window with its 95 % interval (Student's t). The run's rise is the window's mean less
    the first summary. The curve is flat when the whole interval of the change lies within
    ``tolerance`` of the rise either way: an equivalence test, so a short or noisy window is not
    called flat for want of evidence. ``flat`` is None with fewer than 3 summaries in the window. A
    last summary less than half a summary interval after the one before (the run's end, a few
    episodes) is left out.
    """
    from scipy import stats

    points = [(float(r["step"]), float(r[key])) for r in rows if r.get(key) is not None]
    out: dict[str, Any] = {"key": key, "fraction": fraction, "tolerance": tolerance, "flat": None}
    if len(points) >= 3:
        gaps = np.diff([x for x, _ in points])
        if gaps[-1] < 0.5 * float(np.median(gaps[:-1])):
            points = points[:-1]  # the run's last summary, a few episodes past the one before it
    if not points:
        return out
    last = points[-1][0]
    start = last * (1.0 - fraction)
    window = [(x, y) for x, y in points if x >= start]
    out.update(window_start_step=int(start), window_end_step=int(last), summaries=len(window))
    if len(window) < 3:
        return out
    x = np.array([p[0] for p in window])
    y = np.array([p[1] for p in window])
    fit = stats.linregress(x, y)
    span = float(x[-1] - x[0])
    half = float(stats.t.ppf(0.975, len(window) - 2) * fit.stderr * span)
    change = float(fit.slope * span)
    rise = float(y.mean() - points[0][1])
    bound = tolerance * abs(rise)
    out.update(
        change=_rounded(change),
        change_ci95=[_rounded(change - half), _rounded(change + half)],
        rise=_rounded(rise),
        flat=bool(abs(change) + half <= bound),
    )
    return out
