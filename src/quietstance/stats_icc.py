"""Intraclass correlation (ICC): Shrout & Fleiss's six forms with their F-based intervals.

Tools layer: imports NumPy, pandas and SciPy; knows no study.

n targets (subjects) are each measured k times (by k judges, or k repeated trials). The
two-way ANOVA of the n x k table x_ij gives the mean squares (Shrout & Fleiss 1979,
Table 1)::

    BMS = k sum_i (m_i - m)^2 / (n - 1)                  between targets
    WMS = sum_ij (x_ij - m_i)^2 / (n (k - 1))            within targets
    JMS = n sum_j (m_j - m)^2 / (k - 1)                  between judges (trials)
    EMS = (sum_ij (x_ij - m_i - m_j + m)^2) / ((n - 1)(k - 1))   residual

and the forms (S&F's names, McGraw & Wong 1996's in brackets)::

    ICC(1,1) [ICC(1)]   = (BMS - WMS) / (BMS + (k - 1) WMS)     one-way random
    ICC(2,1) [ICC(A,1)] = (BMS - EMS) / (BMS + (k - 1) EMS + k (JMS - EMS) / n)
                                                   two-way random, absolute agreement
    ICC(3,1) [ICC(C,1)] = (BMS - EMS) / (BMS + (k - 1) EMS)     two-way mixed, consistency

and their means of k measurements, ICC(1,k) = (BMS - WMS) / BMS, ICC(2,k) = (BMS - EMS)
/ (BMS + (JMS - EMS) / n), ICC(3,k) = (BMS - EMS) / BMS, each the Spearman-Brown step-up
k r / (1 + (k - 1) r) of its single-measure form.

Intervals (S&F, Eqs. 7, 9, 11; McGraw & Wong, Table 7). With F0 = BMS / WMS (form 1) or
BMS / EMS (form 3) on (df1, df2), FL = F0 / F_{1-a/2}(df1, df2) and FU = F0 F_{1-a/2}(df2,
df1)::

    ICC(1,1), ICC(3,1) in [(FL - 1) / (FL + k - 1), (FU - 1) / (FU + k - 1)]

exact under the normal model. For ICC(2,1), Satterthwaite's df v of the denominator's
mix of mean squares (S&F Eq. 11), with F* = F_{1-a/2}(n - 1, v), F** = F_{1-a/2}(v, n - 1)::

    L = n (BMS - F* EMS) / (F* (k JMS + (k n - k - n) EMS) + n BMS)
    U = n (F** BMS - EMS) / (k JMS + (k n - k - n) EMS + n F** BMS)

approximate. The average forms' intervals are the single forms' stepped up (the step-up
is monotone, and maps S&F's bounds of one onto the other's exactly).

References
----------
Shrout PE, Fleiss JL (1979). Intraclass correlations: uses in assessing rater
reliability. Psychological Bulletin 86(2):420-428.
McGraw KO, Wong SP (1996). Forming inferences about some intraclass correlation
coefficients. Psychological Methods 1(1):30-46.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pandas as pd
from scipy import stats as sps

from ._checks import frame, real

__all__ = ["ICC_KINDS", "ICCResult", "icc"]

ICC_KINDS = {
    "ICC(1,1)": "ICC(1)",
    "ICC(2,1)": "ICC(A,1)",
    "ICC(3,1)": "ICC(C,1)",
    "ICC(1,k)": "ICC(k)",
    "ICC(2,k)": "ICC(A,k)",
    "ICC(3,k)": "ICC(C,k)",
}
"""Shrout & Fleiss's names of the six forms and McGraw & Wong's (either is accepted)."""

_MODELS = {
    "1": "one-way random effects, absolute agreement",
    "2": "two-way random effects, absolute agreement",
    "3": "two-way mixed effects, consistency",
}


@dataclass(frozen=True)
class ICCResult:
    """One intraclass correlation with its F test and interval.

    Attributes
    ----------
    kind : str
        Shrout & Fleiss's name, e.g. ``"ICC(1,1)"``.
    mcgraw_wong : str
        McGraw & Wong's name, e.g. ``"ICC(1)"``.
    model : str
        The ANOVA model and the agreement it measures.
    icc : float
        The estimate.
    ci_low, ci_high : float
        The (1 - alpha) interval.
    f : float
        The F statistic of H0: ICC = 0 (BMS / WMS, or BMS / EMS).
    df1, df2 : float
        Its degrees of freedom.
    p : float
        Its one-sided p-value.
    n_targets, n_raters : int
        n and k.
    mean_squares : dict of str to float
        BMS, WMS, JMS, EMS.
    alpha : float
        1 - the interval's level.

    Examples
    --------
    >>> t = pd.DataFrame({"subject": [1, 1, 2, 2, 3, 3], "trial": [1, 2] * 3,
    ...                   "k": [1.0, 1.2, 2.0, 2.1, 3.0, 2.8]})
    >>> r = icc(t, "subject", "trial", "k")
    >>> r.kind, r.mcgraw_wong, (r.n_targets, r.n_raters), r.ci_low < r.icc < r.ci_high
    ('ICC(1,1)', 'ICC(1)', (3, 2), True)
    """

    kind: str
    mcgraw_wong: str
    model: str
    icc: float
    ci_low: float
    ci_high: float
    f: float
    df1: float
    df2: float
    p: float
    n_targets: int
    n_raters: int
    mean_squares: dict[str, float]
    alpha: float


def _kind(kind: str) -> str:
    if isinstance(kind, str):
        for sf, mw in ICC_KINDS.items():
            if kind.replace(" ", "") in (sf, mw):
                return sf
    raise ValueError(
        f"kind must be one of {list(ICC_KINDS)} or McGraw & Wong's {list(ICC_KINDS.values())};"
        f" got {kind!r}"
    )


def _wide(table: pd.DataFrame, target: str, rater: str, value: str) -> np.ndarray:
    """Return the n x k matrix of the table, refusing missing, repeated or non-finite cells."""
    table = frame("table", table, [target, rater, value])
    values = pd.to_numeric(table[value], errors="coerce").to_numpy(float)
    if not np.all(np.isfinite(values)):
        raise ValueError(f"table[{value!r}] must hold finite numbers; got NaN, inf or text")
    if table.duplicated([target, rater]).any():
        row = table[table.duplicated([target, rater])].iloc[0]
        raise ValueError(
            f"table has two values for {target} {row[target]}, {rater} {row[rater]}: "
            "one value per target and rater"
        )
    wide = table.assign(**{value: values}).pivot(index=target, columns=rater, values=value)
    if wide.isna().any().any():
        missing = wide.isna().sum(axis=1)
        raise ValueError(
            f"table is not complete: {target} {missing[missing > 0].index[0]} lacks "
            f"{int(missing.max())} of the {wide.shape[1]} {rater} values (every target "
            "needs every rater's)"
        )
    if wide.shape[0] < 2 or wide.shape[1] < 2:
        raise ValueError(
            f"table needs at least 2 targets and 2 raters; got {wide.shape[0]} {target} and "
            f"{wide.shape[1]} {rater}"
        )
    return wide.to_numpy(float)


def _step_up(r: float, k: int) -> float:
    return k * r / (1.0 + (k - 1) * r)


def icc(
    table: pd.DataFrame,
    target: str,
    rater: str,
    value: str,
    *,
    kind: str = "ICC(1,1)",
    alpha: float = 0.05,
) -> ICCResult:
    """Return an intraclass correlation of a long table, with its F test and interval.

    Parameters
    ----------
    table : DataFrame
        One row per measurement: complete (every target measured by every rater, once).
    target : str
        The column of the targets (subjects).
    rater : str
        The column of the raters (judges, or repeated trials).
    value : str
        The column of the measurements.
    kind : str, default "ICC(1,1)"
        Shrout & Fleiss's ``ICC(1,1)``, ``ICC(2,1)``, ``ICC(3,1)``, ``ICC(1,k)``,
        ``ICC(2,k)``, ``ICC(3,k)``, or McGraw & Wong's names of the same
        (:data:`ICC_KINDS`). ICC(1,1) when the measurements of a target are
        exchangeable (repeated trials in random order, no rater effect).
    alpha : float, default 0.05
        1 - the interval's level.

    Returns
    -------
    ICCResult

    Raises
    ------
    TypeError, ValueError
        Naming the argument: ``table`` not a DataFrame or lacking a column, a value
        not finite, a cell missing or repeated, fewer than 2 targets or raters, an
        unknown ``kind``, ``alpha`` outside (0, 1).

    See Also
    --------
    quietstance.stats.correlations : Pearson's r between two measures.

    Notes
    -----
    The module doc gives the mean squares, the six forms and the intervals.

    References
    ----------
    Shrout & Fleiss (1979); McGraw & Wong (1996) (the module doc).

    Examples
    --------
    Shrout & Fleiss's Table 2 (6 targets, 4 judges):

    >>> scores = [[9, 2, 5, 8], [6, 1, 3, 2], [8, 4, 6, 8], [7, 1, 2, 6], [10, 5, 6, 9],
    ...           [6, 2, 4, 7]]
    >>> t = pd.DataFrame([(i, j, s) for i, row in enumerate(scores)
    ...                   for j, s in enumerate(row)], columns=["target", "judge", "score"])
    >>> [round(icc(t, "target", "judge", "score", kind=k).icc, 2)
    ...  for k in ("ICC(1,1)", "ICC(2,1)", "ICC(3,1)")]
    [0.17, 0.29, 0.71]
    """
    sf = _kind(kind)
    alpha = real("alpha", alpha, minimum=0, strict=True, maximum=1)
    if alpha >= 1:
        raise ValueError(f"alpha must be < 1; got {alpha!r}")
    x = _wide(table, target, rater, value)
    n, k = x.shape
    grand, rows, cols = x.mean(), x.mean(axis=1), x.mean(axis=0)
    bms = k * np.sum((rows - grand) ** 2) / (n - 1)
    wms = np.sum((x - rows[:, None]) ** 2) / (n * (k - 1))
    jms = n * np.sum((cols - grand) ** 2) / (k - 1)
    ems = np.sum((x - rows[:, None] - cols[None, :] + grand) ** 2) / ((n - 1) * (k - 1))
    form, average = sf[4], sf[6] == "k"
    q = 1.0 - alpha / 2.0
    with np.errstate(divide="ignore", invalid="ignore"):
        if form == "1":
            f0, df1, df2 = bms / wms, n - 1.0, n * (k - 1.0)
            single = (bms - wms) / (bms + (k - 1) * wms)
        else:
            f0, df1, df2 = bms / ems, n - 1.0, (n - 1.0) * (k - 1.0)
            if form == "3":
                single = (bms - ems) / (bms + (k - 1) * ems)
            else:
                single = (bms - ems) / (bms + (k - 1) * ems + k * (jms - ems) / n)
        if form in "13":
            fl = f0 / sps.f.ppf(q, df1, df2)
            fu = f0 * sps.f.ppf(q, df2, df1)
            low, high = (fl - 1) / (fl + k - 1), (fu - 1) / (fu + k - 1)
        else:
            fj, r = jms / ems, single
            vn = (k - 1) * (n - 1) * (k * r * fj + n * (1 + (k - 1) * r) - k * r) ** 2
            vd = (n - 1) * k**2 * r**2 * fj**2 + (n * (1 + (k - 1) * r) - k * r) ** 2
            v = vn / vd
            fs1, fs2 = sps.f.ppf(q, n - 1, v), sps.f.ppf(q, v, n - 1)
            c = k * jms + (k * n - k - n) * ems
            low = n * (bms - fs1 * ems) / (fs1 * c + n * bms)
            high = n * (fs2 * bms - ems) / (c + n * fs2 * bms)
    value_, low, high = (_step_up(v, k) if average else v for v in (single, low, high))
    return ICCResult(
        kind=sf,
        mcgraw_wong=ICC_KINDS[sf],
        model=_MODELS[form] + (", mean of k" if average else ", single measurement"),
        icc=float(value_),
        ci_low=float(low),
        ci_high=float(high),
        f=float(f0),
        df1=float(df1),
        df2=float(df2),
        p=float(sps.f.sf(f0, df1, df2)),
        n_targets=int(n),
        n_raters=int(k),
        mean_squares={"BMS": float(bms), "WMS": float(wms), "JMS": float(jms), "EMS": float(ems)},
        alpha=alpha,
    )
