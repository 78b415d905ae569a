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
Two implementations share that magnitude response: the causal filter (``__call__``,
:class:`DifferentiatorState`), which the batched simulator runs on a stream and which
delays the signal by about 1.6 / (2 pi f_c) (26 ms at 10 Hz), and the zero-phase form
(:meth:`Differentiator.zero_phase`, D(f) = j |D(f)|, applied by FFT), which the analysis
of recordings uses. The delay changes no RMS of a single derivative, but sums of
series differentiated a different number of times (the right-hand sides of Masani et
al.'s Eqs. 1-2 with the laser's COMaccl) need the zero-phase form.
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

    def zero_phase(self, x: ArrayLike, fs: float, pad: float = 2.0) -> NDArray[np.float64]:
        """Differentiate ``x`` (..., n) at ``fs`` Hz without delay: the frequency response
        j |D(f)|, |D| that of the causal form (the digital filter's magnitude times
        2 fs sin(pi f / fs)), applied by FFT after padding ``pad`` seconds of mirrored
        signal at each end (removed again). Returns units per second.
        """
        from scipy.signal import sosfreqz

        x = np.asarray(x, dtype=float)
        n_pad = min(int(round(pad * fs)), x.shape[-1] - 1)
        padded = np.concatenate(
            [x[..., 1 : n_pad + 1][..., ::-1], x, x[..., -n_pad - 1 : -1][..., ::-1]], axis=-1
        )
        n = padded.shape[-1]
        freqs = np.fft.rfftfreq(n, d=1.0 / fs)
        _, h = sosfreqz(self.sos(fs), worN=freqs, fs=fs)
        response = 1j * np.abs(h) * 2.0 * fs * np.sin(np.pi * freqs / fs)
        out = np.fft.irfft(np.fft.rfft(padded, axis=-1) * response, n=n, axis=-1)
        return out[..., n_pad : n_pad + x.shape[-1]]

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
