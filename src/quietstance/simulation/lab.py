"""A lab's recording of a simulated body: its anti-alias low-pass, then its sampling rate.

Tools layer: imports NumPy, SciPy and Numba; knows no study.

A body moves between samples. A synthetic recording is therefore simulated at a fine
step dt and recorded as a lab records: every channel passes the lab's low-pass filter
(a Butterworth, zero-phase as a database's authors apply it offline, or causal as an
analog anti-alias filter acts), and every (1 / (dt fs))-th value is kept
(:func:`lab_record`). Simulating at the sampling step instead makes the controller
constant between samples, which no body's is.

The filter runs in a compiled loop that gives SciPy's ``sosfiltfilt`` (and ``sosfilt``)
bit for bit: the same odd extension at each end (``sosfiltfilt``'s default length), the
same initial states (``sosfilt_zi`` times the first input of each direction) and the
same arithmetic in each section. Only the order of the loops differs: two sections at a
time run over the whole signal, two signals together, their states in registers (a
cascade's sections depend on each other only through their inputs, so the order changes
no value), and only every stride-th output is kept.
"""

from __future__ import annotations

import functools

import numpy as np
from numba import njit
from numpy.typing import ArrayLike, NDArray

from .._checks import array, integer, real

__all__ = ["lab_record", "sampling_stride"]

FloatArray = NDArray[np.float64]


def sampling_stride(dt: float, fs: float) -> int:
    """Return 1 / (dt fs): the simulation steps per recorded sample.

    Parameters
    ----------
    dt : float
        Simulation step (s), > 0.
    fs : float
        Recording rate (Hz), > 0.

    Returns
    -------
    int
        The stride, >= 1.

    Raises
    ------
    ValueError
        If 1 / (dt fs) is not a whole number >= 1 (to 1e-6).

    Examples
    --------
    >>> sampling_stride(0.001, 100.0)
    10
    """
    dt = real("dt", dt, minimum=0, strict=True)
    fs = real("fs", fs, minimum=0, strict=True)
    stride = 1.0 / (dt * fs)
    if abs(stride - round(stride)) > 1e-6 or round(stride) < 1:
        raise ValueError(
            f"the recording rate fs = {fs} Hz must divide the simulation rate 1/dt = "
            f"{1.0 / dt:g} Hz by a whole number"
        )
    return int(round(stride))


@functools.lru_cache(maxsize=32)
def _butter(order: int, cutoff_hz: float, rate: float) -> tuple[FloatArray, FloatArray]:
    """Return the Butterworth's sections and their unit-step initial states (read-only)."""
    from scipy.signal import butter, sosfilt_zi  # when used: it costs ~1 s to import

    sos = butter(order, cutoff_hz, fs=rate, output="sos")
    zi = sosfilt_zi(sos)
    sos.flags.writeable = zi.flags.writeable = False
    return sos, zi


@njit(cache=True)
def _sections(sos, z_init, y, first, reverse):  # pragma: no cover
    """Run sections ``first`` and ``first + 1`` (if any) over both rows of ``y`` in place.

    ``y`` (2, m): two signals, run together (independent chains, in parallel);
    ``z_init`` (2, n_sections, 2): their initial states; backwards with ``reverse``.
    Each section adds the same products in the same order as a sample-by-sample
    cascade, its states in registers.
    """
    two = first + 1 < sos.shape[0]
    b = first + 1 if two else first
    a0, a1, a2, a4, a5 = sos[first, 0], sos[first, 1], sos[first, 2], sos[first, 4], sos[first, 5]
    b0, b1, b2, b4, b5 = sos[b, 0], sos[b, 1], sos[b, 2], sos[b, 4], sos[b, 5]
    pa0, pa1, pb0, pb1 = z_init[0, first, 0], z_init[0, first, 1], z_init[0, b, 0], z_init[0, b, 1]
    qa0, qa1, qb0, qb1 = z_init[1, first, 0], z_init[1, first, 1], z_init[1, b, 0], z_init[1, b, 1]
    m = y.shape[1]
    start, step = (m - 1, -1) if reverse else (0, 1)
    if two:
        for i in range(m):
            k = start + step * i
            v, w = y[0, k], y[1, k]
            out, wout = a0 * v + pa0, a0 * w + qa0
            pa0, qa0 = a1 * v - a4 * out + pa1, a1 * w - a4 * wout + qa1
            pa1, qa1 = a2 * v - a5 * out, a2 * w - a5 * wout
            v, w = out, wout
            out, wout = b0 * v + pb0, b0 * w + qb0
            pb0, qb0 = b1 * v - b4 * out + pb1, b1 * w - b4 * wout + qb1
            pb1, qb1 = b2 * v - b5 * out, b2 * w - b5 * wout
            y[0, k], y[1, k] = out, wout
    else:
        for i in range(m):
            k = start + step * i
            v, w = y[0, k], y[1, k]
            out, wout = a0 * v + pa0, a0 * w + qa0
            pa0, qa0 = a1 * v - a4 * out + pa1, a1 * w - a4 * wout + qa1
            pa1, qa1 = a2 * v - a5 * out, a2 * w - a5 * wout
            y[0, k], y[1, k] = out, wout


@njit(cache=True)
def _filter_sampled(sos, zi, x, zero_phase, stride):  # pragma: no cover
    """Filter each row of ``x`` (n_signals, n) as :func:`lab_record`; every stride-th value."""
    n_sig, n = x.shape
    n_sec = sos.shape[0]
    n_out = (n + stride - 1) // stride
    out = np.empty((n_sig, n_out))
    if zero_phase:
        # sosfiltfilt's default odd extension; lab_record checked that it fits
        taps = 2 * n_sec + 1 - min(np.sum(sos[:, 2] == 0), np.sum(sos[:, 5] == 0))
        edge = 3 * taps
    else:
        edge = 0
    m = n + 2 * edge
    y = np.empty((2, m))
    z = np.zeros((2, n_sec, 2))
    for pair in range(0, n_sig, 2):
        rows = (pair, min(pair + 1, n_sig - 1))  # an odd last row runs beside itself
        for j in range(2):
            xs = x[rows[j]]
            for k in range(edge):
                y[j, k] = 2 * xs[0] - xs[edge - k]
                y[j, edge + n + k] = 2 * xs[n - 1] - xs[n - 2 - k]
            y[j, edge : edge + n] = xs
            if zero_phase:
                first = y[j, 0]
                for sec in range(n_sec):
                    z[j, sec, 0] = zi[sec, 0] * first
                    z[j, sec, 1] = zi[sec, 1] * first
        for sec in range(0, n_sec, 2):
            _sections(sos, z, y, sec, False)
        if zero_phase:
            for j in range(2):
                last = y[j, m - 1]
                for sec in range(n_sec):
                    z[j, sec, 0] = zi[sec, 0] * last
                    z[j, sec, 1] = zi[sec, 1] * last
            for sec in range(0, n_sec, 2):
                _sections(sos, z, y, sec, True)
        for j in range(2):
            for i in range(n_out):
                out[rows[j], i] = y[j, edge + i * stride]
    return out


def lab_record(
    signals: ArrayLike,
    dt: float,
    fs: float,
    *,
    cutoff_hz: float | None = None,
    order: int = 4,
    zero_phase: bool = True,
) -> FloatArray:
    """Record signals simulated at step ``dt`` as a lab does: low-pass, then sample at fs.

    Parameters
    ----------
    signals : array_like, shape (..., n)
        The simulated channels, one value per step along the last axis.
    dt : float
        Simulation step (s).
    fs : float
        Recording rate (Hz); 1 / (dt fs) a whole number (:func:`sampling_stride`).
    cutoff_hz : float or None, default None
        The low-pass's cutoff (Hz), below fs / 2; None records without a filter (and
        aliases whatever lies above fs / 2).
    order : int, default 4
        The Butterworth's order (each pass's, when zero-phase).
    zero_phase : bool, default True
        Filter forward and backward (``scipy.signal.sosfiltfilt``'s values, bit for
        bit: no lag, the squared magnitude), as offline processing does; False: once
        forward (``sosfilt``'s), as an analog anti-alias filter does.

    Returns
    -------
    ndarray, shape (..., ceil(n / stride))
        Every stride-th filtered value, the first at step 0.

    Raises
    ------
    ValueError
        If the rates do not divide, the cutoff is not below fs / 2, the order < 1, or
        ``signals`` is empty, not finite, or too short for the zero-phase filter's edges.
    TypeError
        If ``signals`` holds no real numbers.

    Examples
    --------
    >>> t = np.arange(20000) * 0.001
    >>> slow_and_fast = np.sin(2 * np.pi * 0.5 * t) + np.sin(2 * np.pi * 80 * t)
    >>> x = lab_record(slow_and_fast, 0.001, 100.0, cutoff_hz=10.0)
    >>> x.shape, bool(np.abs(x[200:-200] - np.sin(np.pi * t[::10][200:-200])).max() < 1e-3)
    ((2000,), True)
    """
    x = array("signals", signals, min_ndim=1)
    stride = sampling_stride(dt, fs)
    if cutoff_hz is not None:
        cutoff_hz = real("cutoff_hz", cutoff_hz, minimum=0, strict=True)
        if cutoff_hz >= fs / 2:
            raise ValueError(f"cutoff_hz = {cutoff_hz} Hz must lie below fs / 2 = {fs / 2} Hz")
        sos, zi = _butter(integer("order", order, minimum=1), float(cutoff_hz), 1.0 / dt)
        if zero_phase:
            # sosfiltfilt's edge padding (its default padlen) must fit inside the signal
            taps = 2 * len(sos) + 1 - min((sos[:, 2] == 0).sum(), (sos[:, 5] == 0).sum())
            if x.shape[-1] <= 3 * taps:
                raise ValueError(
                    f"signals must hold more than {3 * taps} steps along their last axis for "
                    f"the zero-phase filter's edges; got shape {x.shape}"
                )
        rows = np.ascontiguousarray(x.reshape(-1, x.shape[-1]))
        out = _filter_sampled(sos, zi, rows, bool(zero_phase), stride)
        return out.reshape(*x.shape[:-1], out.shape[-1])
    return np.ascontiguousarray(x[..., ::stride])
