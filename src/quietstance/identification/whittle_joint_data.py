"""The data side of the joint lean and torque fit: the torque as a lean, and its checks.

Tools layer: imports NumPy and SciPy; knows no study. :mod:`.whittle_joint` fits what
this module computes: each trial's periodogram matrix of the lean x and of the torque
turned into a lean, y~ = y / P (P the rigid pendulum's torque per lean,
:func:`pendulum_factor`), both tapered alike, and refuses torques that are not the
lean's (units, sign, timing).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import ArrayLike, NDArray

from .._checks import array, real

__all__ = ["pendulum_factor"]

FloatArray = NDArray[np.float64]

_LAG_TRIAL = 20.0  # s: the shortest trial whose lean-torque phase tells their lag


def pendulum_factor(f: ArrayLike, mgh: float, inertia: float) -> FloatArray:
    """Return P(f) = m g h + I (2 pi f)^2, the rigid pendulum's torque per lean (N m / rad).

    Parameters
    ----------
    f : array_like
        Frequencies (Hz), finite.
    mgh : float
        m g h (N m / rad), > 0.
    inertia : float
        I about the ankle (kg m^2), > 0.

    Returns
    -------
    ndarray
        P at each f, of f's shape.

    Notes
    -----
    I theta'' = m g h theta - T gives T = (m g h - I s^2) theta, and on s = j 2 pi f the
    factor m g h + I (2 pi f)^2 is real and positive: the torque is in phase with the lean.

    Examples
    --------
    >>> float(pendulum_factor(0.0, 491.3, 55.2)), round(float(pendulum_factor(1.0, 491.3, 55.2)))
    (491.3, 2671)
    """
    mgh = real("mgh", mgh, minimum=0, strict=True)
    inertia = real("inertia", inertia, minimum=0, strict=True)
    return mgh + inertia * (2.0 * np.pi * array("f", f, ndim=(0, 1, 2))) ** 2


def _periodogram_matrices(leans, torques, fs, band, taper, skip, mgh, inertia):
    """Return the band's ordinates, their periodogram matrices and the taper's inflation.

    Rows: I_xx, Re I_xy~, I_y~y~, Im I_xy~, and whether the ordinate's trial is long
    enough for the lag check (1 or 0). y~ is the torque as a lean (y / P by the DFT of
    the mirrored trial), tapered like the lean.
    """
    from scipy.signal.windows import tukey

    fr, mats, inflation = [], [], []
    for x, y in zip(leans, torques, strict=True):
        n = x.size
        w = tukey(n, taper) if taper > 0 else np.ones(n)
        f = np.arange(1, (n - 1) // 2 + 1) * fs / n
        ok = (f > band[0]) & (f <= band[1]) & (np.arange(f.size) >= skip)
        top = (n - 1) // 2 + 1
        # y / P on the mirrored trial (no jump where the DFT wraps it round: the
        # deconvolution's kernel, e^(-|t| sqrt(mgh / I)), would spread one into the trial)
        mirrored = np.fft.rfft(np.concatenate([y, y[::-1]]) - y.mean())
        factor = pendulum_factor(np.fft.rfftfreq(2 * n, 1.0 / fs), mgh, inertia)
        y = np.fft.irfft(mirrored / factor, 2 * n)[:n]
        fx = np.fft.rfft(w * (x - x.mean()))[1:top]
        fy = np.fft.rfft(w * y)[1:top]
        norm = 2.0 / (fs * np.sum(w * w))
        cross = fx * fy.conj()
        block = np.array([np.abs(fx) ** 2, cross.real, np.abs(fy) ** 2, cross.imag]) * norm
        block = np.vstack([block, np.full(fx.size, float(n >= _LAG_TRIAL * fs))])
        fr.append(f[ok])
        mats.append(block[:, ok])
        inflation.append(n * np.sum(w**4) / np.sum(w * w) ** 2)
    return np.concatenate(fr), np.concatenate(mats, axis=1), float(np.mean(inflation))


def _check_pairing(f: FloatArray, mats: FloatArray, fs: float) -> None:
    """Refuse torques that are not the lean's T = P theta: units, sign or timing.

    Below 1 Hz the sway stands far above both sensors, so Re I_xy~ / I_xx (y~ = y / P)
    is about 1 (0.93-1.07 on 5 s trials of the tests' oracle); and a lag d of the torque
    behind the lean turns I_xy~ by 2 pi f d, measured on the trials of at least
    :data:`_LAG_TRIAL` s (on 5 s the taper's ramps alone turn it by up to 12 ms).
    """
    low = f < 1.0
    if not low.any():
        return
    ratio = mats[1, low].sum() / mats[0, low].sum()
    if not 1.0 / 3.0 < ratio < 3.0:
        raise ValueError(
            f"torques do not match leans as a rigid pendulum's T = (m g h + I w^2) theta "
            f"would: their cross-spectrum below 1 Hz is {ratio:.3g} times the lean's, where "
            "about 1 is expected. Give torques in N m (m g COP with COP in m, positive "
            "forward with a forward lean) and leans in rad, of the same body"
        )
    # one signal twice (a lean computed from this very torque, e.g. a COM estimate from
    # the plate's COP): the pooled coherence is 1 where two sensors' noises keep it below
    top = f >= 0.5 * f.max()
    if top.sum() >= 20:
        xx, xy, yy = (mats[k, top].sum() for k in range(3))
        quad = mats[3, top].sum()
        if 1.0 - (xy * xy + quad * quad) / (xx * yy) < 1e-6:
            raise ValueError(
                "leans and torques are one signal (their coherence is 1 in the band's top "
                "half): a lean computed from this torque (a COM estimate from the same "
                "plate's COP) is not a second sensor; fit one of them alone (fit_whittle)"
            )
    band = (f >= 0.3) & (f <= 3.0) & (mats[4] > 0)
    if not band.any():
        return
    w = 2.0 * np.pi * f[band]
    lag = (mats[3, band] * w).sum() / (mats[1, band] * w * w).sum()
    if abs(lag) > 0.5 / fs:
        raise ValueError(
            f"torques {'lag' if lag > 0 else 'lead'} leans by about {abs(lag) * 1e3:.3g} ms "
            f"(the phase of their cross-spectrum, 0.3-3 Hz); the joint fit takes them "
            f"synchronous and through the same filter: align them to within "
            f"{0.5e3 / fs:g} ms (half a sample)"
        )
