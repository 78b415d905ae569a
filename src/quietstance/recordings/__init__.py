"""Recordings: file formats, their readers and validation.

Tools layer: knows no study.

- :mod:`.format` -- the project's own format (a folder of trial files and a subjects
  table; force plate with or without a laser, any sampling rate) and its readers;
- :mod:`.checks` -- the checks every recording meets, whatever its file format, and
  the plausibility bounds;
- :mod:`.writers` -- its writers;
- :mod:`.hbedb` -- the Human Balance Evaluation Database (Santos & Duarte 2016): its
  folder, its subjects and trials in the recording format, its converter.
"""

from .checks import (
    OPTIONAL_TRIAL_COLUMNS,
    TRIAL_COLUMNS,
    Plausibility,
    RecordingError,
    check_trial,
)
from .format import SUBJECT_COLUMNS, list_trials, load_subjects, read_trial, trial_files
from .hbedb import (
    HBEDBFolder,
    convert_hbedb,
    hbedb_recordings,
    hbedb_subjects,
    is_hbedb_folder,
    open_hbedb,
    read_hbedb_trial,
)
from .writers import write_recordings, write_subjects, write_trials

__all__ = [
    "HBEDBFolder",
    "OPTIONAL_TRIAL_COLUMNS",
    "SUBJECT_COLUMNS",
    "TRIAL_COLUMNS",
    "Plausibility",
    "RecordingError",
    "check_trial",
    "convert_hbedb",
    "hbedb_recordings",
    "hbedb_subjects",
    "is_hbedb_folder",
    "list_trials",
    "load_subjects",
    "open_hbedb",
    "read_hbedb_trial",
    "read_trial",
    "trial_files",
    "write_recordings",
    "write_subjects",
    "write_trials",
]
