"""What a Whittle fit's held inputs cost: their uncertainty in its intervals and its bound.

Tools layer: imports NumPy and :mod:`.whittle_bound`; knows no study.

A fit that holds a parameter at a population's value (1/wn at 0.1 s, say) or is given an
anthropometric body (m, h and I from mass and height) treats those inputs as known. They
are not: a person's 1/wn differs from the population's by its spread, and regressions
miss a person's m, h and shape by a few per cent. The fit's intervals from its own
information (:func:`.whittle.fit_whittle`) then ignore an error that, for the best
identified quantities, is several times theirs (the torque-noise level and K + Kp scale
with m g h, and a 2 % error in m g h is two SEs of K + Kp from 5 x 300 s).

With the inputs u at their given values and the free parameters theta, the Whittle
information of (theta, u) of the design, F = [[F_tt, F_tu], [F_ut, F_uu]], gives

* the estimate's sensitivity to the inputs, J = d theta_hat / d u = -F_tt^-1 F_tu: the
  plug-in estimate moves by J (u_true - u_given) when the inputs are off;
* the plug-in covariance: C_data + J Sigma_u J^T, with C_data the fit's own (F_tt^-1, or
  the fit's covariance) and Sigma_u the inputs' covariance: the delta method for an
  estimator whose inputs are uncertain (the first-order "Murphy-Topel" correction);
* the bound of a design whose inputs are known only to within Sigma_u (a van Trees
  bound, the inputs given a Gaussian prior): the (theta, theta) block of
  (F + diag(0, Sigma_u^-1))^-1, between the bound with the inputs known
  (:func:`.whittle_bound.whittle_crlb`, Sigma_u -> 0) and with them free (Sigma_u -> inf).

The inputs are held parameters (their SDs in their units: tau and 1/wn in s, a gain in
its units; a held noise SD is not an input here) and the body: the relative SDs of m, h
and the shape k = I / (m h^2) (independent errors, as an anthropometric regression's;
m g h and I then err together: log(m g h) = dm + dh, log I = dm + 2 dh + dk). The
spectrum depends on the body through m g h and I only; their derivatives are central
differences of the model's spectrum in log(m g h) and log I (step 1e-4).

A lean computed from a force plate with the same body (the gravity-line filter,
theta = T / (m g h + I w^2) up to a constant) moves with the body too: its periodogram
is the torque's over |m g h + I w^2|^2, so the fit's score moves by the data as well as
by the model. With ``lean_from_torque`` the body's columns of F_tu use the log spectrum
of the torque the model implies, S |m g h + I w^2|^2, in place of S's (the lean fit is
the torque fit of that spectrum; the lean's constant scale, m / M over h, is absorbed by
the noise SDs and moves no gain).
"""

from __future__ import annotations

import copy
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import array, real
from .._checks import names as names_checked
from .whittle_bound import COMBINATIONS, WhittleBound, _bound, _design, _inverse, _Problem, _setup
from .whittle_spectrum import LOG_PARAMETERS, PARAMETERS, SpectrumModel, check_parameters

__all__ = ["BODY_DIRECTIONS", "BODY_INPUTS", "InputUncertainty", "input_uncertainty"]

FloatArray = NDArray[np.float64]

BODY_INPUTS = ("m", "h", "shape")
"""The body's inputs: relative SDs of m, h and the shape k = I / (m h^2)."""

BODY_DIRECTIONS = {"m": (1.0, 1.0), "h": (1.0, 2.0), "shape": (0.0, 1.0)}
"""d(log m g h, log I) / d(each body input's relative error): m g h = m g h, I = k m h^2."""

_STEP = 1e-4  # the central difference's step in log(m g h) and log I


@dataclass(frozen=True)
class InputUncertainty:
    """A fit's held inputs' effect on its estimates, intervals and bound.

    Attributes
    ----------
    free : tuple of str
        The estimated parameters (the covariances' order).
    inputs : tuple of str
        The inputs: held parameters by name, then ``log_mgh`` and ``log_inertia`` where a
        body SD is given.
    sensitivity : ndarray, shape (len(free), len(inputs))
        J = d theta_hat / d u (fitted coordinates: an SD by its logarithm).
    input_covariance : ndarray, shape (len(inputs), len(inputs))
        Sigma_u.
    sources : tuple of str
        The independent sources of input error with an SD > 0: the held parameters,
        then those of :data:`BODY_INPUTS` given.
    source_effects : ndarray, shape (len(free), len(sources))
        The estimate's change (fitted coordinates) per one SD of each source: the
        columns of J L, Sigma_u = L L^T, so that J Sigma_u J^T is their outer sum.
    plugin : WhittleBound
        SEs, relative SEs and flags of the plug-in estimate: covariance C_data + J Sigma_u
        J^T.
    prior : WhittleBound
        The bound of the design with the inputs known to within Sigma_u (the module doc).

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> u = input_uncertainty(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2},
    ...                       [300.0] * 5, free=["k", "kp", "ki", "kd", "sd_n3", "sd_sensor"],
    ...                       inputs_sd={"inv_omega_n": 0.01, "m": 0.01, "h": 0.02},
    ...                       noise_taus=[0.0, 0.0, 0.0], lowpass={"cutoff_hz": 10.0})
    >>> u.inputs, u.sensitivity.shape, u.sources
    (('inv_omega_n', 'log_mgh', 'log_inertia'), (6, 3), ('inv_omega_n', 'm', 'h'))
    """

    free: tuple[str, ...]
    inputs: tuple[str, ...]
    sensitivity: FloatArray
    input_covariance: FloatArray
    sources: tuple[str, ...]
    source_effects: FloatArray
    plugin: WhittleBound
    prior: WhittleBound


def _with_body(model: SpectrumModel, mgh: float, inertia: float) -> SpectrumModel:
    """Return ``model`` with another body, its filter weights and alias grid kept.

    They cost most of a model's set-up; the pendulum's terms (the plant, the torque
    channel's noise factor |m g h - I s^2|^2) are recomputed. A test checks the result
    against a new model of that body.
    """
    out = copy.copy(model)
    out.mgh, out.inertia = mgh, inertia
    out.plant = inertia * model.s**2 - mgh
    if model.channel == "torque":
        old = np.abs(model.mgh - model.inertia * model.s**2) ** 2
        out.noise_shape = model.noise_shape * (np.abs(mgh - inertia * model.s**2) ** 2 / old)
    elif model.channel != "lean":  # pragma: no cover - the cross channel is the joint fit's
        raise ValueError(f"no body move for channel {model.channel!r}")
    return out


def _inputs(inputs_sd: Mapping[str, Any], free: tuple[str, ...]) -> tuple[dict, dict]:
    """Split ``inputs_sd`` into held parameters' SDs and the body's, checked."""
    if not isinstance(inputs_sd, Mapping):
        raise TypeError(f"inputs_sd must be a mapping of name to SD; got {inputs_sd!r}")
    held, body = {}, {}
    allowed = [n for n in PARAMETERS if n not in LOG_PARAMETERS]
    for name, sd in inputs_sd.items():
        value = real(f"inputs_sd['{name}']", sd, minimum=0)
        if name in BODY_INPUTS:
            if value >= 0.5:
                raise ValueError(
                    f"inputs_sd['{name}'] = {value:g} is a relative SD (a fraction: 0.02 "
                    "for 2 %); 0.5 or more is no anthropometric estimate"
                )
            body[name] = value
        elif name in allowed:
            if name in free:
                raise ValueError(
                    f"inputs_sd['{name}']: {name} is estimated (free), not a held input"
                )
            held[name] = value
        else:
            raise ValueError(
                f"inputs_sd has an unknown input {name!r}: held parameters {allowed} (SD in "
                f"their units) or the body's {list(BODY_INPUTS)} (relative SDs)"
            )
    return {k: v for k, v in held.items() if v > 0}, body


def input_uncertainty(
    params: Mapping[str, float],
    fs: float,
    body: Any,
    durations: Sequence[float],
    n_trials: int = 1,
    *,
    free: Sequence[str],
    inputs_sd: Mapping[str, float],
    noise_taus: Sequence[float],
    lowpass: Mapping[str, Any] | None = None,
    filter_rate: float | None = None,
    band: tuple[float, float] | None = None,
    n_alias: int = 3,
    derivative_n: float = np.inf,
    max_relative_se: float = 0.3,
    channel: str = "lean",
    skip_lowest: int = 0,
    covariance: ArrayLike | None = None,
    at_bound: Sequence[str] = (),
    lean_from_torque: bool = False,
) -> InputUncertainty:
    """Return the held inputs' effect on a Whittle fit: sensitivity, plug-in SEs, bound.

    The module doc gives the formulas. At an estimate (``params`` = the fit's
    ``estimates``, ``covariance`` = its ``bound.covariance``) the plug-in SEs are the
    fit's, widened by its inputs' uncertainty: the intervals to report when the inputs
    are a population's or a regression's. At a truth (no ``covariance``) it gives a
    design's bound with its inputs so known (``prior``).

    Parameters
    ----------
    params : mapping of str to float
        Every parameter (:data:`~.whittle_spectrum.PARAMETERS`): the estimate (a fit's
        ``estimates``, whose combinations are ignored) or the truth, the held inputs at
        their given values.
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m, h, inertia (m g h > 0): the body given to the fit.
    durations : sequence of float
        Each trial's length (s), as :func:`~.whittle_bound.whittle_crlb`'s.
    n_trials : int, default 1
        Repeats of the whole list of durations.
    free : sequence of str
        The estimated parameters, in the covariance's order.
    inputs_sd : mapping of str to float
        The inputs' SDs: held parameters (not an SD parameter) in their units, and the
        body's relative SDs ``m``, ``h`` and ``shape`` (fractions, < 0.5). An SD of 0 is
        an input known exactly (left out).
    noise_taus, lowpass, filter_rate, band, n_alias, derivative_n, channel, skip_lowest
        As :func:`~.whittle_bound.whittle_crlb`'s.
    max_relative_se : float, default 0.3
        Relative SE above which a quantity is "not identifiable" (both results' flags).
    covariance : ndarray, shape (len(free), len(free)), optional
        The fit's own covariance (C_data); default the design's inverse information.
    at_bound : sequence of str, default ()
        Free parameters the fit ended at a bound (a fit's ``at_bound``): they stay there
        as the inputs move a little, so their rows of J are 0 and the others' come from
        the information without them (the constrained estimate's sensitivity; B held at
        0 moves Kd by a third of what a free B would).
    lean_from_torque : bool, default False
        The lean was computed from the torque with the fit's body (a force plate's
        low-pass COM estimate, ``channel`` "lean"): the data move with the body (the
        module doc). False: the data do not depend on the body (a laser's lean, a
        torque).

    Returns
    -------
    InputUncertainty

    Raises
    ------
    ValueError or TypeError
        Naming the argument: an unknown or free input, a negative or non-finite SD, a
        body SD of 0.5 or more (a percentage for a fraction), a covariance of the wrong
        shape, or anything :func:`~.whittle_bound.whittle_crlb` refuses.
    SingularInformationError
        The free parameters' information is singular.

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> u = input_uncertainty(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2},
    ...                       [300.0] * 5, free=["k", "b", "kp", "ki", "kd", "sd_n3",
    ...                       "sd_sensor"], inputs_sd={"m": 0.01, "h": 0.02, "shape": 0.05},
    ...                       noise_taus=[0.0, 0.0, 0.0], lowpass={"cutoff_hz": 10.0})
    >>> known = input_uncertainty(p, 100.0, {"m": 59.2, "h": 0.846, "inertia": 55.2},
    ...                           [300.0] * 5, free=u.free, inputs_sd={},
    ...                           noise_taus=[0.0, 0.0, 0.0], lowpass={"cutoff_hz": 10.0})
    >>> bool(u.plugin.se["k+kp"] > 2 * known.plugin.se["k+kp"])
    True
    """
    if isinstance(params, Mapping):  # a fit's estimates carry the combinations too
        params = {k: v for k, v in params.items() if k not in COMBINATIONS}
    values = check_parameters("params", params)
    const, free, max_rel = _setup(fs, body, noise_taus, lowpass, filter_rate, n_alias,
                                  derivative_n, free, max_relative_se, channel)  # fmt: skip
    held, body_sd = _inputs(inputs_sd, free)
    if not isinstance(lean_from_torque, (bool, np.bool_)):
        raise TypeError(f"lean_from_torque must be a bool; got {lean_from_torque!r}")
    if lean_from_torque and channel != "lean":
        raise ValueError(f"lean_from_torque needs channel 'lean'; got channel {channel!r}")
    for name in free:
        if name in LOG_PARAMETERS and values[name] <= 0:
            raise ValueError(f"params['{name}'] must be > 0 to be free (fitted as its log)")
    f, counts, reps = _design(const, durations, n_trials, band, skip_lowest)
    weights = counts * float(reps)
    model = SpectrumModel(f, **const)
    names = (*free, *held)
    problem = _Problem(values, names)
    s, ds = model.spectrum_and_gradient(problem.full(problem.vector(values)), names)
    rows = [ds / s]
    inputs = list(held)
    sigma = np.diag([held[n] ** 2 for n in held]) if held else np.zeros((0, 0))
    body_sources = [k for k in BODY_INPUTS if body_sd.get(k, 0.0) > 0]
    # Sigma_u = L L^T: a held parameter's SD on its own input, a body input's along its
    # direction in (log m g h, log I)
    root = [np.eye(len(held))[:, i] * held[n] for i, n in enumerate(held)]
    if body_sources:
        block = sum(np.outer(BODY_DIRECTIONS[k], BODY_DIRECTIONS[k]) * body_sd[k] ** 2
                    for k in body_sources)  # fmt: skip
        root = [np.concatenate([r, [0.0, 0.0]]) for r in root]
        root += [np.concatenate([np.zeros(len(held)), np.array(BODY_DIRECTIONS[k]) * body_sd[k]])
                 for k in body_sources]  # fmt: skip
        derivs = []
        for key in ("mgh", "inertia"):
            logs = []
            for sign in (1.0, -1.0):
                body_at = {"mgh": const["mgh"], "inertia": const["inertia"]}
                body_at[key] *= np.exp(sign * _STEP)
                moved = _with_body(model, **body_at)
                logs.append(np.log(moved.spectrum_and_gradient(values, ())[0]))
            derivs.append((logs[0] - logs[1]) / (2 * _STEP))
        if lean_from_torque:  # d log |m g h + I w^2|^2 by log m g h and log I
            stiff = (2 * np.pi * f) ** 2 * const["inertia"]
            derivs[0] = derivs[0] + 2 * const["mgh"] / (const["mgh"] + stiff)
            derivs[1] = derivs[1] + 2 * stiff / (const["mgh"] + stiff)
        rows.append(np.array(derivs))
        inputs += ["log_mgh", "log_inertia"]
        n = sigma.shape[0]
        sigma = np.block([[sigma, np.zeros((n, 2))], [np.zeros((2, n)), block]])
    g = np.vstack(rows)
    info = (g * weights) @ g.T
    p = len(free)
    f_tt, f_tu = info[:p, :p], info[:p, p:]
    data = _inverse(f_tt, free)
    if covariance is not None:
        data = array("covariance", covariance, ndim=2)
        if data.shape != (p, p):
            raise ValueError(
                f"covariance must be a ({p}, {p}) matrix (the free parameters' "
                f"order); got shape {data.shape}"
            )
    pinned = set(names_checked("at_bound", at_bound))
    if pinned - set(free):
        raise ValueError(f"at_bound names {sorted(pinned - set(free))}, not free in {free}")
    move = np.array([n not in pinned for n in free])
    jac = np.zeros((p, len(inputs)))
    if inputs and move.any():
        jac[move] = -np.linalg.solve(f_tt[np.ix_(move, move)], f_tu[move])
    plugin = data + jac @ sigma @ jac.T
    effects = jac @ np.array(root).T if root else np.zeros((p, 0))
    if inputs:
        keep = np.diag(sigma) > 0
        aug = info.copy()
        sub = np.ix_(p + np.flatnonzero(keep), p + np.flatnonzero(keep))
        aug[sub] += np.linalg.inv(sigma[np.ix_(keep, keep)])
        drop = np.concatenate([np.ones(p, bool), keep])
        prior = np.linalg.inv(aug[np.ix_(drop, drop)])[:p, :p]
    else:
        prior = _inverse(f_tt, free)
    n_ord = int(counts.sum() * reps)
    return InputUncertainty(
        free=free,
        inputs=tuple(inputs),
        sensitivity=jac,
        input_covariance=sigma,
        sources=(*held, *body_sources),
        source_effects=effects,
        plugin=_bound(values, free, plugin, max_rel, n_ord),
        prior=_bound(values, free, prior, max_rel, n_ord),
    )
