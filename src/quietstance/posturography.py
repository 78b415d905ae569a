"""Posturographic signal processing shared by the simulation and the experiment.

One differentiator serves every derivative in the project (COP and COM velocity, COM
acceleration from the laser, jerk, the torque and channel derivatives), so that the
simulated and the measured quantities are band-limited alike:

    D = 4th-order Butterworth low-pass at f_c (10 Hz by default), then the backward
        difference (x[k] - x[k-1]) fs

Its magnitude is |D(f)| = 2 fs |sin(pi f / fs)| / sqrt(1 + (f / f_c)^8): the exact
derivative 2 pi f to within 0.2 % below 2 Hz (the sway band) at f_c = 10 Hz and 1 kHz,
and falling as f^-3 above f_c, so that the RMS of a derivative does not depend on the
sampling rate once fs >> f_c (even the derivative of white-ish noise stays finite).
The filter is causal, so that the batched simulator can run exactly the same arithmetic
on a stream; it delays the signal by about 1.6 / (2 pi f_c) (26 ms at 10 Hz), which
changes no RMS value or correlation of RMS values.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray
from scipy.signal import butter, sosfilt, sosfilt_zi

__all__ = ["Differentiator", "DifferentiatorState", "rms"]


@dataclass(frozen=True)
class Differentiator:
    """The project's differentiator (see module doc).

    Attributes
    ----------
    cutoff_hz : float
        Low-pass cut-off f_c (Hz), its -3 dB point.
    order : int
        Butterworth order (4 by default).
    """

    cutoff_hz: float = 10.0
    order: int = 4

    def sos(self, fs: float) -> NDArray[np.float64]:
        """Second-order sections of the low-pass at sampling rate ``fs`` (Hz)."""
        if not 0 < self.cutoff_hz < fs / 2:
            raise ValueError(
                f"differentiator cut-off {self.cutoff_hz} Hz must lie below the Nyquist "
                f"frequency {fs / 2} Hz"
            )
        return butter(self.order, self.cutoff_hz, fs=fs, output="sos")

    def magnitude(self, f: ArrayLike, fs: float) -> NDArray[np.float64]:
        """|D(f)| in 1/s: the (analogue) low-pass magnitude times the difference's gain."""
        f = np.asarray(f, dtype=float)
        lp = 1.0 / np.sqrt(1.0 + (f / self.cutoff_hz) ** (2 * self.order))
        return lp * 2.0 * np.abs(np.sin(np.pi * f / fs)) * fs

    def __call__(self, x: ArrayLike, fs: float, axis: int = -1) -> NDArray[np.float64]:
        """Differentiate ``x`` (any unit U) sampled at ``fs`` Hz: returns U/s.

        The filter starts in the steady state of the first sample, so a constant offset
        produces no start-up transient.
        """
        x = np.moveaxis(np.asarray(x, dtype=float), axis, -1)
        state = DifferentiatorState(self, fs, x[..., 0])
        return np.moveaxis(state.step(x), -1, axis)


class DifferentiatorState:
    """The differentiator run block by block on a stream, with its state carried.

    ``DifferentiatorState(d, fs, first).step(block)`` over consecutive blocks gives the
    same result as ``d(whole, fs)`` on their concatenation.
    """

    def __init__(self, differentiator: Differentiator, fs: float, first: ArrayLike):
        self.fs = float(fs)
        self.sos = differentiator.sos(self.fs)
        first = np.asarray(first, dtype=float)
        zi = sosfilt_zi(self.sos)  # (n_sections, 2), steady state for a unit input
        self.zi = zi.reshape(zi.shape[0], *([1] * first.ndim), 2) * first[..., None]
        self.previous = first.copy()

    def step(self, block: ArrayLike) -> NDArray[np.float64]:
        """Differentiate the next block (..., L); returns (..., L) in units per second."""
        block = np.asarray(block, dtype=float)
        filtered, self.zi = sosfilt(self.sos, block, axis=-1, zi=self.zi)
        out = np.empty_like(filtered)
        out[..., 0] = filtered[..., 0] - self.previous
        out[..., 1:] = np.diff(filtered, axis=-1)
        self.previous = filtered[..., -1].copy()
        return out * self.fs


def rms(x: ArrayLike, axis: int = -1) -> NDArray[np.float64]:
    """Root mean square after removing the mean (Masani et al., Section 2.1.3)."""
    x = np.asarray(x, dtype=float)
    return np.sqrt(np.mean((x - x.mean(axis=axis, keepdims=True)) ** 2, axis=axis))
