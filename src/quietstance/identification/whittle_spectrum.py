"""The sway spectrum of Masani's delayed-PID loop as a lab records it: the Whittle model.

Tools layer: imports NumPy, SciPy and :mod:`quietstance.models`; knows no study. The
estimator that fits it is :mod:`.whittle`.

The loop (:mod:`quietstance.models.pendulum_loop`) is driven by three noises, n1
(sensory, rad), n2 (motor, N m) and n3 (neuro-mechanical torque, N m). Each is an
Ornstein-Uhlenbeck (OU) process of SD ``sd`` and time constant ``tc`` (s), as the
project's simulator draws them (:mod:`quietstance.simulation.noise`: unit-variance OU
scaled by its SD), whose two-sided power spectral density is::

    S_n(g) = sd^2 2 tc / (1 + (2 pi g tc)^2)          (units^2 / Hz, g in (-inf, inf))

so that its integral over all g is sd^2. A time constant of 0 is white noise whose SD
*per sample at fs* is ``sd`` (the identification study's ``white_sd_n3``): S_n = sd^2 / fs.
The lean's continuous two-sided spectrum is the sum over the noises of
|H_theta_ni(j 2 pi g)|^2 S_ni(g) (the exact-delay closed-loop responses,
:func:`~quietstance.models.pendulum_loop.closed_loop_noise_responses`).

The lab then low-passes the lean (a Butterworth of ``order`` and ``cutoff_hz``, applied
once, weight |H|^2, or forward and backward, zero-phase, weight |H|^4), samples it at fs
(which folds the spectrum over multiples of fs) and adds white sensor noise of SD
``sd_sensor`` per sample. The recorded one-sided spectrum (rad^2 / Hz, 0 < f < fs / 2) is::

    S(f) = 2 sum_{k = -K..K} W(f + k fs) S_theta(f + k fs) + 2 sd_sensor^2 / fs

with W the filter's weight. The fold is truncated at |k| <= K (``n_alias``, default 3):
beyond the filter's band the aliases are smaller than its stop-band weight at
(K fs - fs / 2) Hz, 10^-15 relative for the HBEDB's 10 Hz zero-phase filter at 100 Hz,
and aliases whose weight never exceeds 10^-6 of the unaliased one's are dropped. Without
a filter the lean's spectrum falls as f^-4 (white torque noise) and the first omitted
alias is (K fs)^-4 of the spectrum near fs / 2 relative to it: small, not nil. A filter
that runs on the sampled data (``filter_rate`` = fs, as a database's authors filter
offline) weighs the folded spectrum instead, and the sensor noise with it (it is in
the data the filter runs on): S(f) = W(f) [2 sum_k S_theta(f + k fs) + 2 sd_sensor^2 / fs].

The torque channel (``channel="torque"``) is the ankle torque T (N m) in place of the
lean. For a rigid inverted pendulum I theta'' = m g h theta - T, so T = (m g h - I s^2)
theta and the torque's continuous spectrum is::

    S_T(g) = |m g h + I (2 pi g)^2|^2 S_theta(g)

applied inside the alias sum, before the lab's filter and the sampling; the sensor noise
is then on the torque, ``sd_sensor`` in N m per sample. A force plate gives T = m g COP
(COP in m, ankle height neglected). Above the loop's band T tends to the torque noise
n3 itself, whose spectrum is flat (white) or falls as g^-2 (OU): the torque's aliases
decay only as fast as that, so recorded without a filter before sampling its fold is
truncated at ``n_alias`` where the data's own band ends (the plate's anti-alias filter),
not where it is small.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from .._checks import array, integer, real
from ..models.body import STANDARD_GRAVITY

__all__ = ["CHANNELS", "PARAMETERS", "body_constants", "sway_spectrum"]

FloatArray = NDArray[np.float64]

GAIN_NAMES = ("k", "b", "kp", "ki", "kd")
"""The five gains: K (N m/rad), B (N m s/rad), Kp (N m/rad), Ki (N m/(rad s)), Kd (N m s/rad)."""

NOISE_NAMES = ("sd_n1", "sd_n2", "sd_n3")
"""The three noises' SDs: n1 (rad), n2 and n3 (N m)."""

PARAMETERS = (*GAIN_NAMES, "tau", "inv_omega_n", *NOISE_NAMES, "sd_sensor")
"""Every parameter of the sway spectrum, in order: the five gains, the delay tau (s),
1/wn (s), the three noise SDs and the white sensor noise's SD per sample (rad)."""

LOG_PARAMETERS = (*NOISE_NAMES, "sd_sensor")
"""The parameters fitted, and bounded, as their logarithm (amplitudes, > 0)."""

CHANNELS = ("lean", "torque")
"""The recorded channels: the lean (rad) or the ankle torque (N m, m g COP)."""

_ALIAS_TOL = 1e-6

CROSS = "cross"
"""The lean-torque cross-spectrum (:mod:`.whittle_joint`), a model's private channel:
2 sum_k W (m g h + I (2 pi g)^2) S_theta, real, and no sensor noise (independent sensors)."""


def check_channel(channel: Any) -> str:
    """Return ``channel``, one of :data:`CHANNELS`, or raise naming ``channel``."""
    if not isinstance(channel, str):
        raise TypeError(f"channel must be one of {list(CHANNELS)} (a str); got {channel!r}")
    if channel not in CHANNELS:
        raise ValueError(f"channel must be one of {list(CHANNELS)}; got {channel!r}")
    return channel


def body_constants(body: Any, g: float = STANDARD_GRAVITY) -> tuple[float, float]:
    """Return (m g h, I) of a body with attributes or keys ``m``, ``h`` and ``inertia``.

    Parameters
    ----------
    body : Anthropometry or mapping
        The pendulum: mass m (kg), COM height h (m), inertia about the ankle (kg m^2).
    g : float, default 9.81
        Gravitational acceleration (m/s^2).

    Returns
    -------
    tuple of float
        m g h (N m/rad) and I (kg m^2).

    Raises
    ------
    ValueError
        If m g h <= 0 or I <= 0, naming ``body``.
    TypeError
        If ``body`` lacks m, h or inertia.

    Examples
    --------
    >>> body_constants({"m": 59.2, "h": 0.846, "inertia": 55.2})
    (491.316..., 55.2)
    """
    get = body.get if isinstance(body, Mapping) else lambda k: getattr(body, k, None)
    values = {k: get(k) for k in ("m", "h", "inertia")}
    if any(v is None for v in values.values()):
        raise TypeError(f"body must have m, h and inertia (an Anthropometry); got {body!r}")
    m, h, inertia = (real(f"body.{k}", v) for k, v in values.items())
    mgh = m * real("g", g, minimum=0, strict=True) * h
    if mgh <= 0:
        raise ValueError(f"body must have m g h > 0 (an inverted pendulum); got m g h = {mgh:g}")
    if inertia <= 0:
        raise ValueError(f"body.inertia must be > 0; got {inertia:g}")
    return mgh, inertia


def _lowpass(lowpass: Mapping[str, Any] | None) -> tuple[float, int, int] | None:
    """(cutoff Hz, order, passes) of a lowpass mapping, or None."""
    if lowpass is None:
        return None
    if not isinstance(lowpass, Mapping) or "cutoff_hz" not in lowpass:
        raise TypeError(
            "lowpass must be None or a mapping with cutoff_hz (and order, zero_phase); "
            f"got {lowpass!r}"
        )
    extra = set(lowpass) - {"cutoff_hz", "order", "zero_phase"}
    if extra:
        raise ValueError(f"lowpass has unknown keys {sorted(extra)}")
    cutoff = real("lowpass['cutoff_hz']", lowpass["cutoff_hz"], minimum=0, strict=True)
    order = integer("lowpass['order']", lowpass.get("order", 4), minimum=1)
    zero_phase = lowpass.get("zero_phase", True)
    if not isinstance(zero_phase, (bool, np.bool_)):
        raise TypeError(f"lowpass['zero_phase'] must be a bool; got {zero_phase!r}")
    return cutoff, order, 2 if zero_phase else 1


def filter_weight(
    g: FloatArray, lowpass: tuple[float, int, int] | None, rate: float | None
) -> FloatArray:
    """|H(g)|^(2 passes) of the Butterworth: analog if ``rate`` is None, else digital.

    The digital filter is ``scipy.signal.butter(order, cutoff, fs=rate)``: the analog
    prototype through the bilinear transform with the cutoff prewarped, whose power is
    exactly 1 / (1 + (tan(pi g / rate) / tan(pi cutoff / rate))^(2 order)) (its zeros
    at rate / 2, periodic in g with period rate); a test holds it to
    ``scipy.signal.sosfreqz``'s within 1e-12.
    """
    if lowpass is None:
        return np.ones_like(g)
    cutoff, order, passes = lowpass
    if rate is None:
        ratio = np.abs(g) / cutoff
    else:
        with np.errstate(divide="ignore"):  # tan is infinite at rate / 2: the zeros
            ratio = np.abs(np.tan(np.pi * g / rate)) / np.tan(np.pi * cutoff / rate)
    power = 1.0 / (1.0 + ratio ** (2 * order))
    return power**passes


class SpectrumModel:
    """The recorded channel's one-sided spectrum at fixed frequencies, for many parameters.

    Precomputes the alias grid, the filter's weights, the torque channel's factor
    |m g h + I (2 pi g)^2|^2 and the noise shapes, so that a fit evaluates
    :meth:`spectrum` quickly. Private to the Whittle module pair.
    """

    def __init__(
        self,
        f: FloatArray,
        fs: float,
        mgh: float,
        inertia: float,
        noise_taus: FloatArray,
        lowpass: tuple[float, int, int] | None,
        filter_rate: float | None,
        n_alias: int,
        derivative_n: float,
        channel: str = "lean",
    ) -> None:
        self.f, self.fs, self.mgh, self.inertia = f, fs, mgh, inertia
        self.derivative_n = derivative_n
        self.channel = channel if channel == CROSS else check_channel(channel)
        after_sampling = filter_rate is not None and abs(filter_rate - fs) < 1e-9 * fs
        ks = np.arange(-n_alias, n_alias + 1)
        g = f[None, :] + ks[:, None] * fs
        if after_sampling:
            weight = np.ones_like(g)
            self.post = filter_weight(f, lowpass, fs)
        else:
            weight = filter_weight(g, lowpass, filter_rate)
            self.post = np.ones_like(f)
            keep = (weight / np.maximum(weight[n_alias], 1e-300)).max(axis=1) > _ALIAS_TOL
            keep[n_alias] = True
            g, weight = g[keep], weight[keep]
        self.shape = g.shape
        self.s = (2j * np.pi * g).ravel()
        self.weight = weight.ravel()
        shapes = []
        for tc in noise_taus:
            if tc == 0:
                shapes.append(np.full(g.size, 1.0 / fs))
            else:
                shapes.append(2.0 * tc / (1.0 + (2.0 * np.pi * g.ravel() * tc) ** 2))
        self.noise_shape = np.array(shapes) * self.weight  # (3, n) per unit SD^2
        if self.channel == "torque":  # T = (m g h - I s^2) theta
            self.noise_shape *= np.abs(mgh - inertia * self.s**2) ** 2
        elif self.channel == CROSS:  # lean x torque: m g h - I s^2 is real on s = j w
            self.noise_shape *= (mgh - inertia * self.s**2).real
        s = self.s
        self.plant = inertia * s * s - mgh  # Delta without K + B s and the neural path
        self.inv_s = 1.0 / s
        self.dterm = s if np.isinf(derivative_n) else derivative_n * s / (s + derivative_n)
        self.fold = np.tile(np.arange(self.shape[1]), self.shape[0])  # point -> frequency

    def responses(self, p: Mapping[str, float]) -> FloatArray:
        """|H_theta_ni|^2 of the three noises at ``self.s``, shape (3, n).

        The closed-loop responses of
        :func:`~quietstance.models.pendulum_loop.closed_loop_noise_responses`, evaluated
        without its per-call checks (a test holds them equal)::

            Delta = I s^2 - m g h + K + B s + e^{-s tau} NMS(s) PID(s)
            |H1|^2 = |e^{-s tau} NMS PID / Delta|^2,  |H2|^2 = |NMS / Delta|^2,
            |H3|^2 = 1 / |Delta|^2
        """
        s = self.s
        nms = 1.0 / (1.0 + p["inv_omega_n"] * s) ** 2
        pid = p["kp"] + p["ki"] * self.inv_s + p["kd"] * self.dterm
        neural = pid * np.exp(-s * p["tau"]) * nms
        q = 1.0 / np.abs(self.plant + p["k"] + p["b"] * s + neural) ** 2
        return np.stack([np.abs(neural) ** 2 * q, np.abs(nms) ** 2 * q, q])

    def spectrum(self, p: Mapping[str, float]) -> FloatArray:
        """One-sided recorded spectrum (rad^2/Hz or N^2 m^2/Hz) at ``self.f``."""
        return self.spectrum_and_gradient(p, ())[0]

    def spectrum_and_gradient(
        self, p: Mapping[str, float], names: Sequence[str]
    ) -> tuple[FloatArray, FloatArray]:
        """Return the spectrum S at ``self.f`` and its derivatives by ``names``, (len, n_f).

        Derivatives in the fitted coordinates: by the gains, tau and 1/wn themselves, by
        the logarithm of each SD (:data:`LOG_PARAMETERS`). Closed form (:func:`_kernel`):
        per alias point the loop's part is c = q A, q = 1 / |Delta|^2 and
        A = w1 |N|^2 + w2 |G|^2 + w3 (w_i = sd_i^2 times the noise's shape and the
        filter's weight), N = PID e^{-s tau} G the neural path and G = 1 / (1 + s / wn)^2.
        A parameter x that moves Delta by X = dDelta/dx gives::

            dc/dx = q [dA/dx - 2 A Re(conj(Delta) X) q]

        with X = 1 (K), s (B), e^{-s tau} G (Kp), e^{-s tau} G / s (Ki),
        e^{-s tau} G D(s) (Kd), -s N (tau) and N dlog G / d(1/wn) (1/wn), and dA/dx =
        2 w1 Re(conj(N) dN/dx) + w2 d|G|^2/dx (dN/dx = X but for K and B, 0). By an
        SD's logarithm, dS = 2 S_i (the part of S of noise i, or of the sensor).
        """
        theta = np.array([p[name] for name in PARAMETERS], dtype=float)
        return self.evaluate(theta, np.array([PARAMETERS.index(n) for n in names], np.int64))

    def evaluate(
        self, theta: FloatArray, which: NDArray[np.int64]
    ) -> tuple[FloatArray, FloatArray]:
        """Return :meth:`spectrum_and_gradient` of a vector of :data:`PARAMETERS`.

        ``theta`` holds every parameter in that order; ``which`` the indices of those
        the derivatives are by.
        """
        return _kernel(theta, which, self.s, self.plant, self.inv_s, self.dterm,
                       self.noise_shape, self.fold, self.post, self.fs)  # fmt: skip


@njit(cache=True)
def _kernel(theta, which, s, plant, inv_s, dterm, shape, fold, post, fs):  # pragma: no cover
    """S and dS/dx (x: ``which``, indices of PARAMETERS) at each frequency (the method doc).

    One pass over the alias points (Numba: the fit calls it hundreds of times on a few
    hundred points, where NumPy's per-operation cost would dominate).
    """
    k, b, kp, ki, kd, tau, a = theta[0], theta[1], theta[2], theta[3], theta[4], theta[5], theta[6]
    v1, v2, v3 = theta[7] ** 2, theta[8] ** 2, theta[9] ** 2
    nf = post.size
    n_d = which.size
    spec = np.zeros(nf)
    ds = np.zeros((n_d, nf))
    for i in range(s.size):
        si = s[i]
        aw = a * si.imag
        r = complex(1.0, -aw) / (1.0 + aw * aw)  # 1 / (1 + a s), s = j w
        g = r * r
        eg = complex(np.cos(si.imag * tau), -np.sin(si.imag * tau)) * g
        neural = (kp + ki * inv_s[i] + kd * dterm[i]) * eg
        delta = plant[i] + k + b * si + neural
        q = 1.0 / (delta.real * delta.real + delta.imag * delta.imag)
        p1 = v1 * shape[0, i] * (neural.real * neural.real + neural.imag * neural.imag)
        p2 = v2 * shape[1, i] * (g.real * g.real + g.imag * g.imag)
        p3 = v3 * shape[2, i]
        amp = p1 + p2 + p3
        j = fold[i]
        spec[j] += 2.0 * amp * q
        if n_d == 0:
            continue
        v = -2.0 * q * q * amp * delta.conjugate()  # dc/dDelta: dc = Re(v X)
        u = 2.0 * q * v1 * shape[0, i] * neural.conjugate() + v  # dc/dN
        dlog_g = -2.0 * si * r
        for m in range(n_d):
            c = which[m]
            if c == 0:
                dc = v.real
            elif c == 1:
                dc = (v * si).real
            elif c == 2:
                dc = (u * eg).real
            elif c == 3:
                dc = (u * eg * inv_s[i]).real
            elif c == 4:
                dc = (u * eg * dterm[i]).real
            elif c == 5:
                dc = -(u * si * neural).real
            elif c == 6:  # |G|^2 moves too: d|G|^2 = 2 |G|^2 Re(dlog G)
                dc = (u * neural * dlog_g).real + 2.0 * q * p2 * dlog_g.real
            elif c == 7:
                dc = 2.0 * p1 * q
            elif c == 8:
                dc = 2.0 * p2 * q
            elif c == 9:
                dc = 2.0 * p3 * q
            else:
                dc = 0.0
            ds[m, j] += 2.0 * dc
    sensor = 2.0 * theta[10] ** 2 / fs
    for j in range(nf):
        spec[j] = (spec[j] + sensor) * post[j]
        for m in range(n_d):
            ds[m, j] = (2.0 * sensor if which[m] == 10 else ds[m, j]) * post[j]
    return spec, ds


def check_parameters(name: str, params: Any, *, complete: bool = True) -> dict[str, float]:
    """Return ``params`` (a mapping of :data:`PARAMETERS`) as floats, checked.

    Gains >= 0, tau and 1/wn > 0, SDs >= 0; unknown names refused; with ``complete``
    every parameter must be present.
    """
    if not isinstance(params, Mapping):
        raise TypeError(f"{name} must be a mapping of parameter names to values; got {params!r}")
    unknown = sorted(set(params) - set(PARAMETERS))
    if unknown:
        raise ValueError(f"{name} has unknown parameters {unknown}; known: {list(PARAMETERS)}")
    missing = [k for k in PARAMETERS if k not in params]
    if complete and missing:
        raise ValueError(f"{name} lacks the parameters {missing}")
    out = {}
    for k, v in params.items():
        strict = k in ("tau", "inv_omega_n")
        out[k] = real(f"{name}['{k}']", v, minimum=0, strict=strict)
    return out


def check_taus(noise_taus: ArrayLike) -> FloatArray:
    """Return the three noise time constants (s) as an array, each >= 0."""
    taus = array("noise_taus", noise_taus, ndim=1, minimum=0)
    if taus.size != 3:
        raise ValueError(f"noise_taus must hold 3 time constants (n1, n2, n3); got {taus.size}")
    return taus


def sway_spectrum(
    params: Mapping[str, float],
    f: ArrayLike,
    fs: float,
    body: Any,
    *,
    noise_taus: Sequence[float],
    lowpass: Mapping[str, Any] | None = None,
    filter_rate: float | None = None,
    n_alias: int = 3,
    derivative_n: float = np.inf,
    channel: str = "lean",
) -> FloatArray:
    """Return the model's one-sided PSD of the recorded lean or torque at frequencies f.

    Parameters
    ----------
    params : mapping of str to float
        Every name of :data:`PARAMETERS`: the gains k, b, kp, ki, kd (N m/rad, N m s/rad,
        N m/rad, N m/(rad s), N m s/rad), tau and inv_omega_n (s), the noise SDs sd_n1
        (rad), sd_n2 and sd_n3 (N m), and sd_sensor (per sample, in the channel's unit:
        rad for the lean, N m for the torque).
    f : array_like of float
        Frequencies (Hz), each in (0, fs / 2].
    fs : float
        Sampling rate (Hz).
    body : Anthropometry or mapping
        m (kg), h (m) and inertia (kg m^2), m g h > 0.
    noise_taus : sequence of 3 float
        The OU time constants of n1, n2, n3 (s); 0 is white noise (SD per sample at fs).
    lowpass : mapping or None, default None
        The lab's Butterworth: ``cutoff_hz``, ``order`` (default 4), ``zero_phase``
        (default True: |H|^4), as config's ``identification.recording.lowpass`` and
        :func:`quietstance.simulation.lab.lab_record`; None: no filter.
    filter_rate : float or None, default None
        The rate the digital filter runs at (Hz): None the analog Butterworth, above fs
        the filter of a body simulated at that rate and filtered before sampling (as
        ``lab_record`` at dt = 1 / filter_rate), equal to fs a filter of the sampled data
        (sensor noise included, as a database's authors filter offline).
    n_alias : int, default 3
        Folds kept on either side (the module doc gives the truncation).
    derivative_n : float, default inf
        The D-term's filter coefficient N (rad/s); inf the ideal derivative.
    channel : {"lean", "torque"}, default "lean"
        The recorded channel: the lean theta (rad), or the ankle torque T (N m; from a
        force plate T = m g COP), T = (m g h - I s^2) theta, whose continuous spectrum
        |m g h + I (2 pi g)^2|^2 S_theta(g) is folded and filtered as the lean's.

    Returns
    -------
    ndarray of float, shape of ``f``
        S(f) = 2 sum_k W(f + k fs) A(f + k fs) sum_i |H_theta_ni|^2 S_ni (f + k fs)
        + 2 sd_sensor^2 / fs (the module doc), A = 1 for the lean (rad^2/Hz) and
        |m g h + I (2 pi g)^2|^2 for the torque (N^2 m^2/Hz).

    Raises
    ------
    ValueError or TypeError
        Naming the argument: a parameter missing, negative or NaN; f outside (0, fs/2];
        a body with m g h <= 0; noise_taus not three values >= 0; a bad lowpass; an
        unknown channel.

    See Also
    --------
    quietstance.identification.whittle.fit_whittle : fits it to periodograms.
    quietstance.models.pendulum_loop.closed_loop_noise_responses : the loop's responses.

    Examples
    --------
    >>> p = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
    ...          sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)
    >>> body = {"m": 59.2, "h": 0.846, "inertia": 55.2}
    >>> s = sway_spectrum(p, [0.1, 1.0, 30.0], 100.0, body, noise_taus=[0.0, 0.0, 0.0],
    ...                   lowpass={"cutoff_hz": 10.0, "order": 4})
    >>> bool(s[0] > s[1] > s[2]), float(s[2] / (2 * 2e-5**2 / 100.0)).__round__(2)
    (True, 1.0)

    The torque at 0.1 Hz is (m g h + I (0.2 pi)^2) = 513.1 N m/rad times the lean, in
    amplitude (no fold: unfiltered, the torque's white n3 aliases undiminished):

    >>> kw = dict(noise_taus=[0, 0, 0], n_alias=0)
    >>> t = sway_spectrum(dict(p, sd_sensor=0.0), [0.1], 100.0, body, channel="torque", **kw)
    >>> lean = sway_spectrum(dict(p, sd_sensor=0.0), [0.1], 100.0, body, **kw)
    >>> round(float(np.sqrt(t[0] / lean[0])), 1)
    513.1
    """
    p = check_parameters("params", params)
    fs = real("fs", fs, minimum=0, strict=True)
    f = array("f", f, min_ndim=0)
    if np.any(f <= 0) or np.any(f > fs / 2 * (1 + 1e-12)):
        raise ValueError(f"every value of f must lie in (0, fs / 2] = (0, {fs / 2:g}] Hz")
    mgh, inertia = body_constants(body)
    rate = None if filter_rate is None else real("filter_rate", filter_rate, minimum=0, strict=True)
    model = SpectrumModel(
        np.atleast_1d(f).ravel(), fs, mgh, inertia, check_taus(noise_taus),
        _lowpass(lowpass), rate, integer("n_alias", n_alias, minimum=0),
        real("derivative_n", derivative_n, minimum=0, strict=True, allow_inf=True),
        check_channel(channel),
    )  # fmt: skip
    return model.spectrum(p).reshape(f.shape)
