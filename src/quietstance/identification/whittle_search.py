"""The search of a Whittle fit: multi-start L-BFGS-B, Fisher scoring, intervals.

Tools layer: imports NumPy and SciPy; knows no study. Shared by the univariate fit
(:func:`.whittle.fit_whittle`) and the joint lean and torque fit
(:func:`.whittle_joint.fit_whittle_joint`): each gives its own negative log-likelihood,
gradient and expected information (``scored``); the search, the bounds' checks and the
intervals are the same.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import OptimizeResult, minimize

from .._checks import integer, real
from .whittle_bound import _bound, _inverse, _Problem, _wald95

__all__: list[str] = []

FloatArray = NDArray[np.float64]

SCALE = dict(k=100.0, b=10.0, kp=100.0, ki=100.0, kd=10.0, tau=0.01, inv_omega_n=0.01)
"""The optimiser's unit of each linear parameter (the SDs are fitted as logarithms)."""

OPTIONS = {"ftol": 1e-13, "gtol": 1e-6, "maxiter": 2000}
"""L-BFGS-B's tolerances: -l is of order the ordinates' count (10^5), and its ridges (the
K-Kp and B-Kd splits) are flat: the default relative ftol (2e-9, 10^-3 in -l) stops
there before the optimum, start-dependent by several SEs. Even at 1e-13 it may stop
short on them (by up to 0.1 SE, or on a plateau hundreds below the optimum): each start
ends with Fisher scoring (:func:`polish`)."""

POLISH_TOL = 1e-6
"""The Fisher scoring's stop: predicted decrease of -l (a step of 1.4e-3 SEs)."""

POLISH_STALL = 1e-4
"""The Fisher scoring also stops after a damped step that gained less than this in -l."""


Scored = Callable[..., tuple[float, FloatArray, FloatArray]]


def limits(
    lim: dict[str, tuple[float, float]],
    first: dict[str, float],
    free: tuple[str, ...],
    bounds: Mapping[str, Any] | None,
    known: tuple[str, ...],
    start: Mapping[str, float] | None,
    check: Callable[[str, Any], dict[str, float]],
) -> None:
    """Check ``bounds`` into ``lim``, then ``start`` (by ``check``) into ``first``, in range.

    The order of the checks is the errors' order: bounds, then the start's names and
    values, then each free start within its bounds.
    """
    for k, v in (bounds or {}).items():
        if k not in known:
            raise ValueError(f"bounds has an unknown parameter {k!r}")
        lim[k] = tuple(real(f"bounds['{k}'][{i}]", b, minimum=0) for i, b in enumerate(v))
        if len(lim[k]) != 2 or not lim[k][0] < lim[k][1]:
            raise ValueError(f"bounds['{k}'] must be (low, high) with low < high; got {v!r}")
    first.update(check("start", start or {}))
    for n in free:
        if not lim[n][0] <= first[n] <= lim[n][1]:
            raise ValueError(f"start['{n}'] = {first[n]:g} lies outside bounds {lim[n]}")


def search(
    scored: Scored,
    problem: _Problem,
    first: Mapping[str, float],
    zlo: FloatArray,
    zhi: FloatArray,
    n_starts: int,
    seed: int,
    rescale: Callable[[FloatArray], FloatArray],
) -> list[tuple[Any, FloatArray]]:
    """Run every start: (L-BFGS-B's result, polished, and its start) per start, in order.

    ``start`` first, then draws uniform within the bounds (the SDs log-uniform: they are
    logarithms in ``problem``'s vector), seeded; ``rescale`` moves a start's noise levels
    to the data's power.
    """
    sc = np.array([1.0 if problem.log[i] else SCALE[n] for i, n in enumerate(problem.free)])

    def nll(z: FloatArray) -> tuple[float, FloatArray]:
        """-l and its gradient in scaled z = x / sc."""
        value, grad, _ = scored(z * sc)
        return value, grad * sc

    rng = np.random.default_rng(integer("seed", seed, minimum=0))
    runs = []
    for j in range(integer("n_starts", n_starts, minimum=1)):
        x0 = problem.vector(first) if j == 0 else rng.uniform(zlo, zhi)
        x0 = rescale(x0)
        res = lbfgsb(nll, x0 / sc, zlo / sc, zhi / sc, **OPTIONS)
        res.x, res.fun = polish(scored, res.x * sc, res.fun, zlo, zhi)
        runs.append((res, x0))
    return runs


def lbfgsb(
    fun: Callable[[FloatArray], tuple[float, FloatArray]],
    x0: FloatArray,
    lo: FloatArray,
    hi: FloatArray,
    *,
    ftol: float,
    gtol: float,
    maxiter: int,
    maxcor: int = 10,
    maxfun: int = 15000,
    maxls: int = 20,
) -> OptimizeResult:
    """Minimise ``fun`` (value and gradient) within [lo, hi] by SciPy's L-BFGS-B.

    The loop of ``scipy.optimize.minimize(fun, x0, jac=True, method="L-BFGS-B",
    bounds=..., options=...)`` (SciPy's ``_minimize_lbfgsb``) around the same compiled
    routine ``setulb``, without the per-evaluation wrappers, which cost twice the
    Whittle likelihood's own time: the same iterates, bit for bit, the same ``x``,
    ``fun``, ``nit``, ``nfev``, ``success`` and ``message`` (a test compares them). A
    SciPy whose routine has another interface (before 1.15) runs ``minimize`` itself.
    """
    import scipy

    if tuple(int(v) for v in scipy.__version__.split(".")[:2]) < (1, 15):
        return minimize(fun, x0, jac=True, method="L-BFGS-B",
                        bounds=list(zip(lo, hi, strict=True)),
                        options=dict(ftol=ftol, gtol=gtol, maxiter=maxiter, maxcor=maxcor,
                                     maxfun=maxfun, maxls=maxls))  # fmt: skip
    from scipy.optimize import _lbfgsb
    from scipy.optimize._lbfgsb_py import status_messages, task_messages

    n = x0.size
    low, high = np.asarray(lo, dtype=np.float64), np.asarray(hi, dtype=np.float64)
    if (low > high).any():
        raise ValueError("LBFGSB - one of the lower bounds is greater than an upper bound.")
    nbd = np.where(np.isinf(low), np.where(np.isinf(high), 0, 3), np.where(np.isinf(high), 1, 2))
    nbd = nbd.astype(np.int32)
    low_bnd, upper_bnd = np.where(np.isinf(low), 0.0, low), np.where(np.isinf(high), 0.0, high)
    x = np.array(np.clip(np.asarray(x0, dtype=float).ravel(), low, high), dtype=np.float64)
    f: Any = np.array(0.0, dtype=np.float64)
    g = np.zeros(n, dtype=np.float64)
    wa = np.zeros(2 * maxcor * n + 5 * n + 11 * maxcor * maxcor + 8 * maxcor, np.float64)
    iwa = np.zeros(3 * n, dtype=np.int32)
    task, ln_task = np.zeros(2, dtype=np.int32), np.zeros(2, dtype=np.int32)
    lsave, isave = np.zeros(4, dtype=np.int32), np.zeros(44, dtype=np.int32)
    dsave = np.zeros(29, dtype=np.float64)
    factr = ftol / np.finfo(float).eps
    last = b""  # minimize's memo: an x asked for again is not re-run (its bytes, cheaper)
    nfev = n_iterations = 0
    # each iteration asks for at most maxls + 1 evaluations and one NEW_X; the stops on
    # maxiter and maxfun end the loop well within this bound
    for _ in range(2 * (maxfun + maxiter * (maxls + 2)) + 10):
        g = g.astype(np.float64)
        _lbfgsb.setulb(maxcor, x, low_bnd, upper_bnd, nbd, f, g, factr, gtol, wa, iwa, task,
                       lsave, isave, dsave, maxls, ln_task)  # fmt: skip
        if task[0] == 3:
            if x.tobytes() != last:
                last = x.tobytes()
                value, grad = fun(x.astype(np.float64))
                nfev += 1
                cached = (value if np.isscalar(value) else np.asarray(value).item(),
                          np.atleast_1d(grad))  # fmt: skip
            f, g = cached
        elif task[0] == 1:
            n_iterations += 1
            if n_iterations >= maxiter:
                task[0], task[1] = 5, 504
            elif nfev > maxfun:
                task[0], task[1] = 5, 502
        else:
            break
    else:  # pragma: no cover - the routine stops on maxiter or maxfun first
        raise RuntimeError("L-BFGS-B asked for more steps than its limits allow")
    warnflag = 0 if task[0] == 4 else 1 if nfev > maxfun or n_iterations >= maxiter else 2
    message = status_messages[task[0]] + ": " + task_messages[task[1]]
    return OptimizeResult(fun=f, jac=g, nfev=nfev, njev=nfev, nit=n_iterations,
                          status=warnflag, message=message, x=x, success=warnflag == 0)  # fmt: skip


def result(
    problem: _Problem,
    runs: list[tuple[Any, FloatArray]],
    information: Callable[[FloatArray], FloatArray],
    max_rel: float,
    total: int,
    zlo: FloatArray,
    zhi: FloatArray,
    log_names: tuple[str, ...],
) -> tuple[Any, ...]:
    """Return the fields of a :class:`.whittle.WhittleFit` from the starts' ``runs``.

    The best start's estimate; SEs from ``information`` at it (the Whittle information,
    divided by the taper's inflation); 95 % Wald intervals (an SD's from its logarithm's);
    the starts; the free parameters at a bound.
    """
    free = problem.free
    best, _ = min(runs, key=lambda r: r[0].fun)
    values = problem.full(best.x)
    bnd = _bound(values, free, _inverse(information(best.x), free), max_rel, total, log_names)
    ci = _wald95(bnd, log_names)
    edge = np.isclose(best.x, zlo, rtol=0, atol=1e-6 * (zhi - zlo)) | np.isclose(
        best.x, zhi, rtol=0, atol=1e-6 * (zhi - zlo))  # fmt: skip
    starts = tuple(
        {"start": problem.full(x0), "log_likelihood": -float(r.fun),
         "converged": bool(r.success), "message": str(r.message)}
        for r, x0 in runs
    )  # fmt: skip
    at = tuple(n for n, e in zip(free, edge, strict=True) if e)
    return dict(bnd.values), bnd, ci, -float(best.fun), starts, bool(best.success), at


def polish(scored, x, value, lo, hi, tol=POLISH_TOL, max_iter=50):
    """Fisher scoring from L-BFGS-B's end x: Newton steps with the expected Hessian F.

    L-BFGS-B stops on the loop's flat ridges (K against Kp, B against Kd), where -l
    changes little per step; F, the Whittle likelihood's curvature in expectation,
    steps along them. Each step solves F d = -grad on the parameters not held at a
    bound (those at a bound whose gradient points out), goes at most to the first bound
    it meets (which is then held), halves until -l decreases (Armijo), and the scoring
    stops when the predicted decrease grad' d / 2 is below ``tol`` (in -l: a step of
    sqrt(2 tol) SEs), or after a halved step that gained less than ``POLISH_STALL``
    (far from an optimum, where F is a poor model of the curvature).
    """
    value, grad, info = scored(x, True)
    for _ in range(max_iter):
        held = ((x <= lo) & (grad > 0)) | ((x >= hi) & (grad < 0))
        for _ in range(x.size + 1):  # each pass holds one more parameter, or stops
            move = ~held
            if not move.any():
                return x, value
            scale = np.sqrt(np.diag(info)[move])
            if np.any(scale == 0):
                return x, value
            sub = info[np.ix_(move, move)] / np.outer(scale, scale)
            step = np.zeros_like(x)
            step[move] = -np.linalg.lstsq(sub, grad[move] / scale, rcond=1e-12)[0] / scale
            room = np.where(step > 0, hi - x, np.where(step < 0, lo - x, np.inf))
            with np.errstate(divide="ignore", invalid="ignore"):
                reach = np.where(step != 0, room / step, np.inf)
            blocked = move & (reach <= 0)
            if not blocked.any():
                break
            held |= blocked
        else:
            return x, value
        predicted = -float(grad @ step)
        if predicted / 2 < tol:
            break
        first = int(np.argmin(reach))
        alpha = min(1.0, float(reach[first]))
        for halvings in range(30):
            trial = np.clip(x + alpha * step, lo, hi)
            if halvings == 0 and alpha == reach[first]:
                trial[first] = hi[first] if step[first] > 0 else lo[first]
            new = scored(trial)[0]
            if new <= value - 1e-4 * alpha * predicted:
                break
            alpha /= 2
        else:
            break
        stalled = halvings > 0 and value - new < POLISH_STALL
        x = trial
        value, grad, info = scored(x, True)
        if stalled:  # F is no model of -l here: leave L-BFGS-B's end, bettered
            break
    return x, value
