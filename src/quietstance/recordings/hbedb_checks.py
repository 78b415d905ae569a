"""The checks of the HBEDB's files (:mod:`.hbedb`): metadata, subjects, COP and moments.

Tools layer: imports NumPy, pandas and :mod:`.checks`; knows no study.

Every check raises :class:`.checks.RecordingError` naming the file and the line of
``BDSinfo.txt`` (its header is line 1) or the column of a trial file.
"""

from __future__ import annotations

from collections.abc import Sequence
from pathlib import Path

import numpy as np
import pandas as pd

from .checks import Plausibility, RecordingError

METADATA_COLUMNS = ["Trial", "Subject", "Vision", "Surface", "Age", "AgeGroup", "Gender",
                    "Height", "Weight"]  # fmt: skip


def read_metadata(folder: Path) -> pd.DataFrame:
    """Read ``BDSinfo.txt`` (latin-1, tab-separated, CRLF) and check its columns."""
    path = folder / "BDSinfo.txt"
    if not path.exists():
        raise RecordingError(f"{path}: no metadata file (BDSinfo.txt) in the HBEDB folder")
    start = path.read_bytes()[:4]
    for mark, name in ((b"\xef\xbb\xbf", "a UTF-8 byte-order mark"),
                       (b"\xff\xfe", "a UTF-16 byte-order mark"),
                       (b"\xfe\xff", "a UTF-16 byte-order mark")):  # fmt: skip
        if start.startswith(mark):
            raise RecordingError(
                f"{path}: starts with {name}; the HBEDB's metadata is tab-separated latin-1 "
                "text: save it again as plain (latin-1 or ASCII) text without a BOM"
            )
    if b"\x00" in start:
        raise RecordingError(
            f"{path}: holds NUL bytes (UTF-16 without a byte-order mark?); the HBEDB's "
            "metadata is tab-separated latin-1 text"
        )
    try:
        table = pd.read_csv(path, sep="\t", encoding="latin-1")
    except Exception as exc:  # noqa: BLE001 - every reader error, named by its file
        raise RecordingError(f"{path}: cannot be read as tab-separated text: {exc}") from None
    missing = [c for c in METADATA_COLUMNS if c not in table.columns]
    if missing:
        raise RecordingError(f"{path}: missing column(s) {missing}; expected {METADATA_COLUMNS}")
    repeated = table.loc[table["Trial"].duplicated(), "Trial"].tolist()
    if repeated:
        raise RecordingError(f"{path}: column 'Trial' repeats {repeated}")
    return table


def line(index: int) -> str:
    """Name the line of ``BDSinfo.txt`` of a metadata row (its header is line 1)."""
    return f"line {int(index) + 2}"


def canonical(rows: pd.DataFrame, col: str, allowed: Sequence[str], path: Path) -> pd.Series:
    """Return a condition column in the database's spelling, or raise naming the line."""
    spelling = {a.casefold(): a for a in allowed}
    text = rows[col].fillna("").astype(str).str.strip()
    canonical = text.str.casefold().map(spelling)
    if canonical.isna().any():
        index = canonical.index[canonical.isna()][0]
        raise RecordingError(
            f"{path}: {line(index)} (trial {rows.loc[index, 'Trial']}): column '{col}' is "
            f"{text[index]!r}, not one of {list(allowed)}"
        )
    return canonical


def group_values(
    metadata: pd.DataFrame,
    selected: pd.DataFrame,
    column: str,
    groups: Sequence[str] | None,
    path: Path,
) -> pd.Series:
    """Return the selected trials' groups as configured; raise naming the line or groups."""
    text = selected[column].fillna("").astype(str).str.strip()
    if (text == "").any():
        index = text.index[text == ""][0]
        raise RecordingError(
            f"{path}: {line(index)} (trial {selected.loc[index, 'Trial']}): column "
            f"{column!r} is empty; every subject needs a group"
        )
    if groups is None:
        return text
    existing = sorted(set(metadata[column].dropna().astype(str).str.strip()) - {""})
    folded = {e.casefold() for e in existing}
    unknown = [g for g in groups if str(g).casefold() not in folded]
    if unknown:
        raise ValueError(
            f"group(s) {unknown} are in no row of column {column!r} of {path} (a typo?); "
            f"the groups there are {existing}"
        )
    spelling = {str(g).casefold(): str(g) for g in groups}
    return text.str.casefold().map(spelling).fillna(text)


def check_subject_bounds(selected: pd.DataFrame, plaus: Plausibility, path: Path) -> None:
    """Raise naming the line of ``BDSinfo.txt`` if an age, height or mass is implausible."""
    for col, scale, bounds, unit in (
        ("Age", 1.0, plaus.age_years, "years"),
        ("Height", 0.01, plaus.height_m, "m (the HBEDB gives cm)"),
        ("Weight", 1.0, plaus.mass_kg, "kg"),
    ):
        values = pd.to_numeric(selected[col], errors="coerce") * scale
        low, high = bounds
        bad = values.notna() & ((values < low) | (values > high))
        if bad.any():
            index = bad.index[bad][0]
            raise RecordingError(
                f"{path}: {line(index)} (trial {selected.loc[index, 'Trial']}, subject "
                f"{selected.loc[index, 'Subject']}): column '{col}' is "
                f"{selected.loc[index, col]}, {values[index]:g} {unit}, outside the plausible "
                f"{bounds} (widen realdata.hbedb.plausibility in config if it is real)"
            )


def check_cop_moments(path: Path, numbers: dict[str, np.ndarray]) -> None:
    """Raise naming the file and column if the COP disagrees with the moments.

    The plate's COP is ``COPx = -My / Fz`` and ``COPy = Mx / Fz`` (m; checked on the
    data to 1e-8 m); the file's COP in cm must match them to 5 % of their RMS (plus
    0.1 mm), which catches a COP in m or mm where cm is expected, and moments or
    forces in the wrong unit.
    """
    fz = numbers["Fz[N]"]
    if (fz < 0.1 * np.median(fz)).any() or not np.median(fz) > 0:
        return  # off the plate: check_trial's f_z checks name the row when the mass is known
    for col, moment, sign in (("COPx[cm]", "My[Nm]", -1.0), ("COPy[cm]", "Mx[Nm]", 1.0)):
        expected = sign * numbers[moment] / fz
        cop = numbers[col] / 100.0
        error = float(np.sqrt(np.mean((cop - expected) ** 2)))
        size = float(np.sqrt(np.mean(expected**2)))
        if error > 0.05 * size + 1e-4:
            scale = float(np.dot(cop, expected) / np.dot(expected, expected))
            slip = ""
            for ratio, unit in ((1e-2, "m"), (1e1, "mm")):
                if scale > 0 and abs(np.log(scale / ratio)) < 0.2:
                    slip = f" (the COP in {unit} rather than cm?)"
            raise RecordingError(
                f"{path}: column '{col}' (in m: / 100) is {scale:.3g} times "
                f"{'-' if sign < 0 else ''}{moment} / Fz[N], the COP of the plate's moments "
                f"(RMS difference {error:.3g} m){slip}"
            )


def check_dead_channels(path: Path, numbers: dict[str, np.ndarray]) -> None:
    """Raise naming the file and column if a channel other than time is constant."""
    for col, values in numbers.items():
        if col != "Time[s]" and np.ptp(values) == 0:
            raise RecordingError(
                f"{path}: column '{col}' is constant at {values[0]:g} over all "
                f"{values.size} rows: a dead channel?"
            )
