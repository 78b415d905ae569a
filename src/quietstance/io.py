"""File output for the workflow scripts: atomic writes, reproducible figures, logging.

Tools layer: imports pandas only; knows no study. Nothing here does science: it exists
so that every script writes its outputs the same way, to a temporary file beside the
target, renamed into place only once complete, so that an interrupted job never leaves
a half-written table or figure behind.
"""

from __future__ import annotations

import contextlib
import glob
import logging
import os
import re
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import IO, Any

import pandas as pd

__all__ = ["atomic_path", "save_figure", "setup_logging", "write_table"]


@contextlib.contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; on success rename it onto ``path``.

    On an exception the temporary file is removed and ``path`` is left untouched. A
    job killed outright (SIGKILL, a node lost) cannot remove its temporary file, so
    temporaries of an earlier attempt at the same ``path`` (``.<name>.XXXXXXXX<suffix>``)
    are removed first: the rerun Snakemake makes of the killed job leaves none behind.
    Snakemake never runs two jobs writing the same file at once, so they are stale.

    Parameters
    ----------
    path : str or PathLike
        The target file; its folder is created if missing.

    Yields
    ------
    Path
        The temporary file to write.

    Examples
    --------
    >>> import tempfile
    >>> target = Path(tempfile.mkdtemp()) / "t.txt"
    >>> with atomic_path(target) as tmp:
    ...     _ = tmp.write_text("done")
    >>> target.read_text()
    'done'
    """
    target = Path(path)
    target.parent.mkdir(parents=True, exist_ok=True)
    stale = re.compile(rf"\.{re.escape(target.name)}\.[A-Za-z0-9_]{{8}}{re.escape(target.suffix)}")
    for old in target.parent.glob(f".{glob.escape(target.name)}.*"):
        if stale.fullmatch(old.name) and old.is_file():
            old.unlink(missing_ok=True)
    fd, tmp_name = tempfile.mkstemp(
        prefix=f".{target.name}.", suffix=target.suffix, dir=target.parent
    )
    os.close(fd)
    tmp = Path(tmp_name)
    try:
        yield tmp
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(tmp, 0o666 & ~umask)  # mkstemp creates 0600; give the usual mode
        os.replace(tmp, target)
    except BaseException:
        tmp.unlink(missing_ok=True)
        raise


def write_table(table: pd.DataFrame, path: str | os.PathLike[str]) -> None:
    r"""Write a tidy table as CSV atomically (no index, full float precision).

    Parameters
    ----------
    table : DataFrame
        The table.
    path : str or PathLike
        The CSV file.

    Examples
    --------
    >>> import tempfile
    >>> path = Path(tempfile.mkdtemp()) / "t.csv"
    >>> write_table(pd.DataFrame({"a": [1 / 3]}), path)
    >>> path.read_text()
    'a\n0.3333333333333333\n'
    """
    with atomic_path(path) as tmp:
        table.to_csv(tmp, index=False, lineterminator="\n")


def save_figure(fig: Any, paths: list[str] | tuple[str, ...], dpi: int = 200) -> None:
    """Save a Matplotlib figure to each path (format from the suffix), atomically.

    PDF metadata carries no creation date, so the same figure gives the same bytes.

    Parameters
    ----------
    fig : matplotlib.figure.Figure
        The figure.
    paths : list or tuple of str
        Files, e.g. ``["fig.png", "fig.pdf"]``.
    dpi : int, default 200
        Resolution of raster formats.

    Examples
    --------
    >>> import tempfile
    >>> from quietstance.plotting import plt
    >>> folder = Path(tempfile.mkdtemp())
    >>> save_figure(plt.figure(), [str(folder / "f.png"), str(folder / "f.pdf")], dpi=50)
    >>> sorted(p.suffix for p in folder.iterdir())
    ['.pdf', '.png']
    """
    # the tight bounding box once for every format (with bbox_inches="tight" each save
    # would draw the figure twice), padded as "tight" pads (0.1 in)
    get_renderer = getattr(fig.canvas, "get_renderer", None)
    bbox = fig.get_tightbbox(get_renderer()).padded(0.1) if get_renderer else "tight"
    for path in paths:
        suffix = Path(path).suffix.lower().lstrip(".")
        metadata = {"CreationDate": None} if suffix == "pdf" else None
        with atomic_path(path) as tmp:
            fig.savefig(tmp, format=suffix, dpi=dpi, metadata=metadata, bbox_inches=bbox)


def setup_logging(log_path: str | os.PathLike[str] | None) -> logging.Logger:
    """Send stderr and the ``quietstance`` loggers to ``log_path`` (a Snakemake log).

    Parameters
    ----------
    log_path : str or PathLike or None
        The log file; None logs to stderr.

    Returns
    -------
    logging.Logger
        The logger the calling script should use.

    Examples
    --------
    >>> setup_logging(None).name
    'quietstance.workflow'
    """
    handlers: list[logging.Handler]
    stream: IO[str]
    if log_path:
        Path(log_path).parent.mkdir(parents=True, exist_ok=True)
        stream = open(log_path, "w", buffering=1)  # noqa: SIM115 - lives as long as the job
        sys.stderr = stream
    else:
        stream = sys.stderr
    handlers = [logging.StreamHandler(stream)]
    logging.basicConfig(
        level=logging.INFO,
        format="%(asctime)s %(levelname)s %(name)s: %(message)s",
        handlers=handlers,
        force=True,
    )
    logging.captureWarnings(True)
    sys.excepthook = _report_error
    return logging.getLogger("quietstance.workflow")


def _report_error(kind: type[BaseException], error: BaseException, tb: Any) -> None:
    """Write an uncaught error to the log: the message first, as the user needs it.

    A :class:`~quietstance.recordings.RecordingError` is about the user's data, never
    a bug: its message (naming the file, column and row) is all that is written. Any
    other error gets its message, then the traceback for a bug report.
    """
    import traceback

    message = f"ERROR: {kind.__name__}: {error}"
    if kind.__name__ == "RecordingError":
        print(message, file=sys.stderr)
        return
    print(message + "\n\ntraceback (for a bug report):", file=sys.stderr)
    traceback.print_exception(kind, error, tb, file=sys.stderr)
