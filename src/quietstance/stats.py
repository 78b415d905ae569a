"""Statistics of sway measures: correlations, group tests and term comparisons.

Thin, documented wrappers of SciPy and statsmodels, shaped for tidy tables: Pearson's r
(Masani et al., Figs. 2B, 3, 4 and 5C), the Friedman test across related samples and
Wilcoxon signed-rank post hoc tests with Bonferroni correction over all pairs (Fig. 5B).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence

import numpy as np
import pandas as pd
from scipy import stats as sps
from statsmodels.stats.multitest import multipletests

__all__ = [
    "contributions",
    "correlations",
    "dominance_order",
    "friedman",
    "pairwise_wilcoxon",
]


def correlations(table: pd.DataFrame, pairs: Sequence[tuple[str, str, str]]) -> pd.DataFrame:
    """Pearson r and two-sided p for each (label, x column, y column) pair.

    Returns one row per pair: ``pair``, ``x``, ``y``, ``n``, ``r``, ``p``, and the 95 %
    confidence interval of r (Fisher z) ``r_ci_low``, ``r_ci_high``.
    """
    rows = []
    for label, x, y in pairs:
        sub = table[[x, y]].dropna()
        res = sps.pearsonr(sub[x].to_numpy(float), sub[y].to_numpy(float))
        ci = res.confidence_interval(0.95)
        rows.append(
            {
                "pair": label,
                "x": x,
                "y": y,
                "n": len(sub),
                "r": float(res.statistic),
                "p": float(res.pvalue),
                "r_ci_low": float(ci.low),
                "r_ci_high": float(ci.high),
            }
        )
    return pd.DataFrame(rows)


def contributions(table: pd.DataFrame, terms: dict[str, str], total: str) -> pd.DataFrame:
    """Each term's contribution: RMS(term) / RMS(total), per row (Masani Fig. 5B).

    ``terms`` maps a term label to its column. Returns a wide table with one column per
    term label (dimensionless), indexed like ``table``.
    """
    return pd.DataFrame({label: table[col] / table[total] for label, col in terms.items()})


def friedman(wide: pd.DataFrame) -> dict[str, float]:
    """Friedman test across the columns of ``wide`` (rows are the related blocks)."""
    res = sps.friedmanchisquare(*(wide[c].to_numpy(float) for c in wide.columns))
    return {
        "statistic": float(res.statistic),
        "p": float(res.pvalue),
        "n_blocks": len(wide),
        "n_groups": wide.shape[1],
    }


def pairwise_wilcoxon(wide: pd.DataFrame, alpha: float) -> pd.DataFrame:
    """Wilcoxon signed-rank test for every pair of columns, Bonferroni-corrected.

    Returns one row per pair (``a``, ``b``) with the median of a - b, the statistic, the
    raw and the Bonferroni-adjusted p (statsmodels ``multipletests``) and ``reject``.
    """
    rows = []
    for a, b in itertools.combinations(wide.columns, 2):
        diff = wide[a].to_numpy(float) - wide[b].to_numpy(float)
        res = sps.wilcoxon(wide[a].to_numpy(float), wide[b].to_numpy(float))
        rows.append(
            {
                "a": a,
                "b": b,
                "median_a_minus_b": float(np.median(diff)),
                "statistic": float(res.statistic),
                "p_raw": float(res.pvalue),
            }
        )
    out = pd.DataFrame(rows)
    reject, p_adj, _, _ = multipletests(out["p_raw"], alpha=alpha, method="bonferroni")
    out["p_bonferroni"] = p_adj
    out["reject"] = reject
    return out


def dominance_order(wide: pd.DataFrame, pairs: pd.DataFrame) -> tuple[list[str], bool, bool]:
    """Order the columns by median (largest first) and test that order.

    ``pairs`` comes from :func:`pairwise_wilcoxon`. Returns ``(order, strict,
    top_significant)``: ``strict`` when every pair differs significantly with the larger
    median above; ``top_significant`` when the first column is significantly above every
    other one (the sense in which a term "dominates").
    """
    order = list(wide.median().sort_values(ascending=False).index)

    def above(hi: str, lo: str) -> bool:
        row = pairs[
            ((pairs["a"] == hi) & (pairs["b"] == lo)) | ((pairs["a"] == lo) & (pairs["b"] == hi))
        ].iloc[0]
        sign = row["median_a_minus_b"] if row["a"] == hi else -row["median_a_minus_b"]
        return bool(row["reject"]) and sign > 0

    strict = all(above(hi, lo) for hi, lo in itertools.combinations(order, 2))
    top = all(above(order[0], lo) for lo in order[1:])
    return order, strict, top


def group_tests(
    table: pd.DataFrame, measures: Sequence[str], group: str, levels: tuple[str, str]
) -> pd.DataFrame:
    """Two-sample t-tests of each measure between two groups (Masani et al., Fig. 2A).

    Student's t-test (equal variances, as the paper) and Welch's beside it; one row per
    measure with each group's n, mean and SD.
    """
    a, b = (table[table[group] == level] for level in levels)
    rows = []
    for col in measures:
        student = sps.ttest_ind(a[col], b[col], equal_var=True)
        welch = sps.ttest_ind(a[col], b[col], equal_var=False)
        rows.append(
            {
                "measure": col,
                f"n_{levels[0]}": len(a),
                f"mean_{levels[0]}": float(a[col].mean()),
                f"sd_{levels[0]}": float(a[col].std(ddof=1)),
                f"n_{levels[1]}": len(b),
                f"mean_{levels[1]}": float(b[col].mean()),
                f"sd_{levels[1]}": float(b[col].std(ddof=1)),
                "t_student": float(student.statistic),
                "p_student": float(student.pvalue),
                "t_welch": float(welch.statistic),
                "p_welch": float(welch.pvalue),
            }
        )
    return pd.DataFrame(rows)


def regressions(table: pd.DataFrame, pairs: Sequence[tuple[str, str, str]]) -> pd.DataFrame:
    """OLS y = intercept + slope x (statsmodels) with 95 % CIs and Pearson r, per pair.

    ``identity_in_ci`` says whether slope 1 and intercept 0 both lie in their CIs.
    """
    import statsmodels.api as sm

    rows = []
    for label, x, y in pairs:
        fit = sm.OLS(table[y].to_numpy(float), sm.add_constant(table[x].to_numpy(float))).fit()
        ci = fit.conf_int(0.05)
        r = sps.pearsonr(table[x], table[y])
        rows.append(
            {
                "pair": label,
                "x": x,
                "y": y,
                "n": int(fit.nobs),
                "intercept": float(fit.params[0]),
                "intercept_ci_low": float(ci[0, 0]),
                "intercept_ci_high": float(ci[0, 1]),
                "slope": float(fit.params[1]),
                "slope_ci_low": float(ci[1, 0]),
                "slope_ci_high": float(ci[1, 1]),
                "r": float(r.statistic),
                "p": float(r.pvalue),
                "identity_in_ci": bool(ci[1, 0] <= 1 <= ci[1, 1] and ci[0, 0] <= 0 <= ci[0, 1]),
            }
        )
    return pd.DataFrame(rows)


__all__ += ["group_tests", "regressions"]
