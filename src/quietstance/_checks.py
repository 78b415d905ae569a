"""Argument checks shared by the public functions: each error names the argument.

Tools layer, private: imports NumPy only. Every public function of the library validates
the shape, finiteness, range and integer-ness of its arguments with these helpers, so
that a bad argument raises ``TypeError`` or ``ValueError`` naming it, instead of
broadcasting silently or returning NaN.
"""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
from numpy.typing import NDArray


def real(
    name: str,
    value: Any,
    *,
    minimum: float | None = None,
    strict: bool = False,
    maximum: float | None = None,
    allow_inf: bool = False,
) -> float:
    """Return ``value`` as a float, checking that it is a real number in range.

    ``strict`` makes ``minimum`` exclusive. NaN is always refused; infinity only unless
    ``allow_inf``.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Real):
        raise TypeError(f"{name} must be a real number; got {value!r}")
    out = float(value)
    if np.isnan(out) or (np.isinf(out) and not allow_inf):
        raise ValueError(f"{name} must be a finite number; got {value!r}")
    if minimum is not None and (out <= minimum if strict else out < minimum):
        relation = ">" if strict else ">="
        raise ValueError(f"{name} must be {relation} {minimum:g}; got {value!r}")
    if maximum is not None and out > maximum:
        raise ValueError(f"{name} must be <= {maximum:g}; got {value!r}")
    return out


def integer(name: str, value: Any, *, minimum: int | None = None) -> int:
    """Return ``value`` as an int, refusing non-integers (1.9, "2", True)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        if isinstance(value, numbers.Real) and float(value).is_integer():
            value = int(value)
        else:
            raise TypeError(f"{name} must be an integer; got {value!r}")
    out = int(value)
    if minimum is not None and out < minimum:
        raise ValueError(f"{name} must be >= {minimum}; got {out}")
    return out


def array(
    name: str,
    value: Any,
    *,
    ndim: int | tuple[int, ...] | None = None,
    min_ndim: int | None = None,
    finite: bool = True,
    minimum: float | None = None,
    strict: bool = False,
    nonempty: bool = True,
    allow_inf: bool = False,
) -> NDArray[np.float64]:
    """Return ``value`` as a float array after checking its shape and values."""
    try:
        out = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be an array of numbers; got {value!r}") from None
    if ndim is not None:
        allowed = (ndim,) if isinstance(ndim, int) else ndim
        if out.ndim not in allowed:
            raise ValueError(
                f"{name} must have {' or '.join(map(str, allowed))} dimension(s); "
                f"got shape {out.shape}"
            )
    if min_ndim is not None and out.ndim < min_ndim:
        raise ValueError(f"{name} must have at least {min_ndim} dimensions; got shape {out.shape}")
    if nonempty and out.size == 0:
        raise ValueError(f"{name} is empty")
    if finite:
        bad = np.isnan(out) if allow_inf else ~np.isfinite(out)
        if bad.any():
            raise ValueError(f"{name} contains NaN or infinite values")
    if minimum is not None:
        low = out <= minimum if strict else out < minimum
        if np.any(low):
            relation = ">" if strict else ">="
            raise ValueError(f"every value of {name} must be {relation} {minimum:g}")
    return out


def same_length(**arrays: Any) -> int:
    """Check that 1-D batches have one common length (no silent broadcasting)."""
    lengths = {k: np.shape(v)[0] for k, v in arrays.items() if np.ndim(v) > 0}
    if len(set(lengths.values())) > 1:
        raise ValueError(f"arguments of different lengths: {lengths}")
    return next(iter(lengths.values()), 1)


def choices(name: str, values: Any, allowed: tuple[str, ...]) -> tuple[str, ...]:
    """Return ``values``, distinct names each in ``allowed`` (at least one), as a tuple.

    A bare string is refused: it would iterate as characters.
    """
    if isinstance(values, str):
        raise TypeError(f"{name} must be a sequence of names, e.g. ({values!r},); got {values!r}")
    out = tuple(values)
    if not out or len(set(out)) != len(out) or any(v not in allowed for v in out):
        raise ValueError(
            f"{name} must be distinct names among {', '.join(map(repr, allowed))}, at least "
            f"one; got {values!r}"
        )
    return out
