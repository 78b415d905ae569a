"""Walk the public API with bad values: every one gets an error naming its argument.

The catalogue in ``quietstance/__init__.py`` (its autosummary lists) is the public API.
Each catalogued callable is either walked here or in :data:`SKIP` with its reason, so
that a new public function cannot escape the walk. For each walked callable,
:data:`VALID` holds one valid call (tiny inputs); the walk then replaces one parameter
at a time by each bad value of its kind, the kind read from the parameter's type
annotation (:func:`kind_of`):

* numbers (``float``, ``int``): NaN, inf, ``'100'``, ``1+1j``, None (unless optional),
  and 0 and -1 for a rate or a step (``fs``, ``dt``);
* arrays (``ArrayLike``, ``np.ndarray``, ``Sequence[float]``): an empty array, the valid
  value with a NaN, the valid value made complex, a string, None (unless optional);
* lists of trials (``Sequence[ArrayLike]``): a bare 1-D, 2-D and 3-D array;
* tables (``pd.DataFrame``): the valid table with a column duplicated, and a bare array;
* (low, high) bounds (``tuple[float, float]``): too short, reversed, NaN, a number;
* names among choices (see :data:`CHOICES`): an unknown name;
* sequences of names (``Sequence[str]``): a bare string, the valid names run together
  (``("a", "b")`` as ``"ab"``, which would iterate as the same names);
* paths (``str | Path``): a number, None (unless optional).

An output folder in a valid call is :data:`OUT`, a fresh temporary folder per call.

The expectation: ``TypeError`` or ``ValueError`` whose message names the parameter. Any
other exception (IndexError, KeyError, LinAlgError, AttributeError, ...) or a return
fails. :data:`ALLOWED` lists the few (callable, parameter, bad value) that are valid
input, with the reason.
"""

from __future__ import annotations

import dataclasses
import functools
import importlib
import inspect
import re
import tempfile
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd
import pytest

import quietstance

# ------------------------------------------------------------------ the catalogue

CATALOGUE = re.findall(r"^   ([a-z_][\w.]*)\s+--", quietstance.__doc__, re.M)


def _resolve(name: str) -> Any:
    """The object a catalogued (or method) name stands for, relative to quietstance."""
    parts = name.split(".")
    for cut in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module("quietstance." + ".".join(parts[:cut]))
        except ImportError:
            continue
        for attr in parts[cut:]:
            obj = getattr(obj, attr)
        return obj
    raise ImportError(name)


def _callables() -> list[str]:
    out = []
    for name in CATALOGUE:
        obj = _resolve(name)
        if callable(obj):
            out.append(name)
    return out


# ------------------------------------------------------------------ valid example calls

RNG = np.random.default_rng


def _gains(**kw: Any):
    from quietstance.models.pendulum_loop import LoopGains

    return LoopGains(**{**_GAINS, **kw})


_GAINS = dict(kp=100.0, ki=100.0, kd=200.0, k=600.0, b=5.0, tau=0.08, inv_omega_n=0.1,
              mgh=491.3, inertia=55.2)  # fmt: skip


_WHITTLE = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
                sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)  # fmt: skip
_BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}


def _body():
    from quietstance.models.double_pendulum import DoublePendulum

    return DoublePendulum(25.89, 0.857, 0.582, 1.35, 42.2, 0.841, 0.328, 2.547)


@functools.cache
def _lin():
    from quietstance.models.double_pendulum import linearise

    return _frozen(linearise(_body()))


@functools.cache
def _k_x():
    from quietstance.models.double_pendulum import lqr_gain

    a_c, b_c = _lin()
    return _frozen(lqr_gain(a_c, b_c, np.eye(4), np.diag([5.0, 0.2])))


def _diff():
    from quietstance.posturography.differentiator import Differentiator

    return Differentiator()


def _systems():
    from quietstance.simulation.systems import BatchSystems

    one = lambda v: np.full(1, v)  # noqa: E731
    return BatchSystems(h=one(0.85), m=one(60.0), inertia=one(55.0), kp=one(100.0),
                        ki=one(100.0), kd=one(200.0), k=one(600.0), b=one(5.0),
                        tau=one(0.08), inv_omega_n=one(0.1), derivative_n=one(np.inf))  # fmt: skip


def _config_table() -> pd.DataFrame:
    return pd.DataFrame({"pendulum": ["a"], "h": [0.85], "m": [60.0], "inertia": [55.0],
                         "kp": [100.0], "ki": [100.0], "kd": [200.0], "k": [600.0],
                         "inv_omega_n": [0.1]})  # fmt: skip


def _plan() -> pd.DataFrame:
    from quietstance.simulation.plan import simulation_plan

    return simulation_plan(_config_table(), np.array([[5.0, 5.0, 0.25]]))


def _covariances() -> pd.DataFrame:
    from quietstance.simulation import QUANTITIES

    pairs = [("n1", "n1"), ("n1", "n2"), ("n1", "n3"), ("n2", "n2"), ("n2", "n3"), ("n3", "n3")]
    rows = [(0, q, i, j, 1.0 if i == j else 0.0) for q in QUANTITIES for i, j in pairs]
    return pd.DataFrame(rows, columns=["sim_id", "quantity", "source_i", "source_j", "cov"])


@functools.cache
def _sway(n: int = 3000, fs: float = 100.0) -> dict[str, np.ndarray]:
    t = np.arange(n) / fs
    com = 0.005 * np.sin(2 * np.pi * 0.3 * t) + 0.002 * np.sin(2 * np.pi * 0.11 * t)
    f_ap = 60.0 * -((2 * np.pi * 0.3) ** 2) * 0.005 * np.sin(2 * np.pi * 0.3 * t)
    cop = com + 0.001 * np.cos(2 * np.pi * 0.7 * t)
    return _frozen({"t": t, "com": com, "cop": cop, "f_ap": f_ap})


def _frozen(value: Any) -> Any:
    """Make cached arrays read-only: the walk's calls share them."""
    for a in (
        value.values()
        if isinstance(value, dict)
        else value
        if isinstance(value, tuple)
        else [value]
    ):
        a.setflags(write=False)
    return value


@functools.cache
def _lean(n: int = 3000) -> np.ndarray:
    from quietstance.models.double_pendulum import semi_implicit_from_continuous

    a = semi_implicit_from_continuous([[0.0, 1.0], [-200.0 / 60, -200.0 / 60]], 0.01)
    rng = RNG(2)
    x = np.zeros((n, 2))
    for k in range(1, n):
        x[k] = a @ x[k - 1] + [0.0, rng.normal(0, 1e-3)]
    return _frozen(x[:, 0].copy())


def _torque(theta: np.ndarray) -> np.ndarray:
    return _torque_of_lean(theta.size).copy()


@functools.cache
def _torque_of_lean(n: int) -> np.ndarray:
    from quietstance.identification.controller import pid_nms_regressors

    theta = _lean(n)
    x = pid_nms_regressors(theta, 100.0, 0.08, 0.1)
    return _frozen(x @ [600.0, 5.0, 100.0, 50.0, 200.0] + RNG(0).normal(0, 0.01, theta.size))


def _trial_table() -> pd.DataFrame:
    t = np.arange(1500) / 100.0
    sway = 0.005 * np.sin(2 * np.pi * 0.2 * t)
    return pd.DataFrame({"time": t, "cop_ap": sway, "f_ap": 2.0 * sway, "laser_d": sway,
                         "f_z": 600.0 + sway})  # fmt: skip


def _wide(n: int = 8) -> pd.DataFrame:
    rng = RNG(1)
    return pd.DataFrame({"a": rng.normal(1, 0.1, n), "b": rng.normal(2, 0.1, n),
                         "c": rng.normal(3, 0.1, n)})  # fmt: skip


def _xy(n: int = 10) -> pd.DataFrame:
    rng = RNG(3)
    x = rng.normal(size=n)
    return pd.DataFrame({"g": ["a", "b"] * (n // 2), "x": x, "y": x + rng.normal(0, 0.3, n)})


@functools.cache
def _ar_data() -> np.ndarray:
    rng = RNG(0)
    x = np.zeros((2, 400, 1))
    for t in range(1, 400):
        x[:, t] = 0.8 * x[:, t - 1] + rng.standard_normal((2, 1))
    return _frozen(x + 0.1 * rng.standard_normal(x.shape))


def _r_ar1(lags: int = 4) -> np.ndarray:
    a = 0.8
    return np.array([a**k / (1 - a * a) for k in range(lags)])[:, None, None]


def _scalar_noise():
    from quietstance.models.scalar import draw_scalar_noise

    return draw_scalar_noise(RNG(0), (), 2, 50)


def _pairwise_wilcoxon(wide: pd.DataFrame) -> pd.DataFrame:
    from quietstance.stats import pairwise_wilcoxon

    return pairwise_wilcoxon(wide, 0.05)


def _subject() -> dict[str, float]:
    return {"mass": 60.0, "height": 1.7, "laser_height": 1.0}


# every field of a BatchSystems (the dataclass's own list, not a copy of it)
_BATCH_FIELDS = tuple(
    f.name
    for f in dataclasses.fields(
        importlib.import_module("quietstance.simulation.systems").BatchSystems
    )
)
SAMPLE = Path(quietstance.__file__).parents[2] / "data" / "hbedb_sample"
OUT = Path("<a fresh temporary folder>")
"""A valid argument replaced, in each call, by a fresh temporary folder (an output)."""


@functools.cache
def _hbedb():
    from dataclasses import replace

    from quietstance.recordings.hbedb import open_hbedb

    db = open_hbedb(SAMPLE)
    return replace(db, trials=db.trials.iloc[:1])  # one trial: a conversion stays fast


@functools.cache
def _noise(n: int = 3000) -> np.ndarray:
    return _frozen(RNG(5).standard_normal(n))


_LOOP = {"b": 5.0, "tau": 0.08, "g": 9.81, "derivative_n": float("inf")}
_PENDULUM = {"name": "p", "h": 0.85, "m": 60.0, "inertia": 55.0}
_MIX_OPTIONS = dict(alpha=0.05, duration=150.0, bound_m=0.125)


def _synthetic_subject() -> dict[str, Any]:
    return {"id": "Y01", "group": "young", "mass": 62.0, "height": 1.7, "true_m": 60.0,
            "true_h": 0.87, "true_inertia": 61.0, "kp": 100.0, "ki": 100.0, "kd": 200.0,
            "k": 600.0, "inv_omega_n": 0.1, "laser_height": 0.99, "sd_n1": 0.005,
            "sd_n2": 4.5, "sd_n3": 0.2}  # fmt: skip


def _ml_estimates() -> pd.DataFrame:
    return pd.DataFrame({"id": ["A", "B"], "design": "white", "fit": "f", "n_trials": 1,
                         "duration_s": 300.0, "hold": "truth", "body": "truth",
                         "quantity": "k_plus_kp", "estimate": [690.0, 705.0], "true": 700.0,
                         "error_pct": [-1.43, 0.71], "ci_low": [670.0, 685.0],
                         "ci_high": [710.0, 725.0], "crlb_se": 10.0, "crlb_relative_se": 0.014,
                         "status": "identified", "converged": True, "at_bound": False})  # fmt: skip


def _gains_table() -> pd.DataFrame:
    return pd.DataFrame({"id": ["Y1", "E1"], "k": 600.0, "kp": 100.0, "ki": 50.0,
                         "kd": 200.0, "inv_omega_n": 0.1})  # fmt: skip


def _estimates() -> pd.DataFrame:
    row = dict(
        design="white",
        duration_s=300.0,
        laser_sd_m=0.0,
        cop_sd_m=0.0,
        model=2,
        estimator="OLS",
        quantity="k_plus_kp",
        estimate=700.0,
        se=7.0,
        true=690.0,
    )
    return pd.DataFrame([row | {"cohort": "default", "id": i} for i in ("Y1", "Y2")]
                        + [row | {"cohort": "variant", "id": "Y2", "estimate": 800.0}])  # fmt: skip


def _bodies() -> pd.DataFrame:
    return pd.DataFrame({"id": ["Y1", "Y2"], "mass": 70.0, "height": 1.75, "true_m": 68.0,
                         "true_h": 0.91})  # fmt: skip


@functools.cache
def _scalar_estimates(which: str) -> pd.DataFrame:
    from quietstance.studies.lee2021.scalar import cr_hyperparameter_study, scalar_method_comparison

    if which == "fig1":
        return scalar_method_comparison([0.5], [1.0], n_trials=2, n_samples=50, iterations=2,
                                        m_values=[1], seed=1)  # fmt: skip
    return cr_hyperparameter_study([0.5], m_values=[1], n_trials_fixed=2, n_trials_values=[1],
                                   m_fixed=1, n_samples=50, iterations=2, seed=1)  # fmt: skip


def _fig1_estimates() -> pd.DataFrame:
    return _scalar_estimates("fig1").copy()


def _fig2_estimates() -> pd.DataFrame:
    return _scalar_estimates("fig2").copy()


def _plate_trial(n: int = 600) -> pd.DataFrame:
    t = np.arange(n) / 100.0
    return pd.DataFrame({"cop_ap": 0.005 * np.sin(t), "f_ap": -0.3 * np.sin(t)})


def _anthropometry():
    from quietstance.models.body import anthropometry

    return anthropometry(60.0, 1.7)


def _cohort_group() -> dict[str, Any]:
    return {"n": 2, "n_female": 1, "age": [27.2, 4.5], "height_cm": [168.0, 9.0],
            "weight_kg": [62.3, 10.9],
            "gains": {"kp": [100.0, 40.0], "ki": [100.0, 40.0], "kd": [200.0, 40.0],
                      "k": [600.0, 100.0], "inv_omega_n": [0.1, 0.01]},
            "noise_sd": {"n1": [0.005, 0.3], "n2": [4.5, 0.3], "n3": [0.2, 0.3]}}  # fmt: skip


def _measures_table() -> pd.DataFrame:
    from quietstance.studies.masani2014.experiment.analysis import MEASURES

    return pd.DataFrame({m: RNG(0).uniform(1, 2, 8) for m in MEASURES})


def _grid() -> pd.DataFrame:
    from quietstance.studies.masani2014.simulation.grid import build_grid

    return build_grid([_PENDULUM], kp=[100.0], ki=[0.0], kd=[200.0], k=[0.0, 600.0],
                      inv_omega_n=[0.1])  # fmt: skip


@functools.cache
def _screened_once() -> pd.DataFrame:
    from quietstance.studies.masani2014.simulation.grid import screen_grid

    return screen_grid(_grid(), b=5.0, tau=0.08, derivative_n=np.inf, phase_margin_deg=5.0,
                       gain_margin_db=2.0, omega=np.logspace(-2, 2, 200))  # fmt: skip


def _screened() -> pd.DataFrame:
    return _screened_once().copy()


@functools.cache
def _covariances_once() -> pd.DataFrame:
    from quietstance.simulation import QUANTITIES

    pairs = [("n1", "n1"), ("n1", "n2"), ("n1", "n3"), ("n2", "n2"), ("n2", "n3"), ("n3", "n3")]
    rng = RNG(1)
    rows = [(s, q, i, j, rng.uniform(1, 2) * 1e-6 if i == j else 0.0)
            for s in range(20) for q in QUANTITIES for i, j in pairs]  # fmt: skip
    return pd.DataFrame(rows, columns=["sim_id", "quantity", "source_i", "source_j", "cov"])


def _covariances_20() -> pd.DataFrame:
    return _covariances_once().copy()


def _map_claims(value: Any = True) -> list[dict[str, Any]]:
    from quietstance.studies.masani2014.simulation.verdicts import MAP_CLAIMS

    criterion = {"equals": True} if value is True else {"tolerance": 0.01}
    return [{"id": i, "paper_value": value, "criterion": criterion} for i in MAP_CLAIMS]


def _cells_table() -> pd.DataFrame:
    from quietstance.studies.masani2014.simulation.verdicts import MAP_CLAIMS

    return pd.DataFrame({c: [0.9] for c in MAP_CLAIMS.values()})


def _fig4_rms() -> pd.DataFrame:
    return pd.DataFrame({"com_disp_rms_mm": [1.0, 2, 3, 4], "cop_disp_rms_mm": [1.1, 2, 3, 4],
                         "com_vel_rms_mm_s": [4.0, 1, 3, 2], "cop_vel_rms_mm_s": [1.0, 2, 3, 4],
                         "com_acc_rms_mm_s2": [2.0, 4, 6, 8]})  # fmt: skip


def _fig5_rms() -> pd.DataFrame:
    from quietstance.studies.masani2014.simulation.tables import TERMS, TOTAL

    rng = RNG(0)
    weights = zip(TERMS.values(), [1, 2, 8, 4, 0.5], strict=True)
    rms = pd.DataFrame({c: rng.uniform(1, 2, 12) * w for c, w in weights})
    rms["sim_id"] = range(12)
    rms[TOTAL] = rms[list(TERMS.values())].sum(axis=1)
    return rms


def _claim_r() -> pd.DataFrame:
    return pd.DataFrame({"pair": ["COP vel - COM vel", "COP vel - COMaccf"], "n": [5, 5],
                         "r": [0.7, 0.9]})  # fmt: skip


def _icc_table() -> pd.DataFrame:
    x = RNG(0).normal(0.0, 1.0, (4, 3)) + np.arange(4)[:, None]
    return pd.DataFrame([(i, j, x[i, j]) for i in range(4) for j in range(3)],
                        columns=["t", "r", "x"])  # fmt: skip


def _ml_units() -> pd.DataFrame:
    from quietstance.studies.identification.realdata_ml import hbedb_ml_units

    return hbedb_ml_units(_hbedb())


def _ml_fits(fit: str) -> pd.DataFrame:
    """Fit rows of K + Kp: 3 subjects, eyes open and closed, 3 trials (or pooled)."""
    rows = []
    for s in "123":
        for v in ("Open", "Closed"):
            for j in range(3 if fit == "trial" else 1):
                e = 600.0 + 100 * int(s) + 10 * j + (30 if v == "Closed" else 0)
                rows.append(dict(subject=s, vision=v, surface="Firm", signal="torque",
                                 reading="population", fit=fit,
                                 trial=f"T{s}{v}{j}" if fit == "trial" else "pooled",
                                 quantity="k+kp", estimate=e, se=10.0, status="identified",
                                 normalised_estimate=e / 500, normalised_se=0.02,
                                 relative_se=0.02))  # fmt: skip
    return pd.DataFrame(rows)


def _ml_differences() -> pd.DataFrame:
    from quietstance.studies.identification.realdata_ml_tables import vision_differences

    return vision_differences(_ml_fits("pooled"))


def _ml_summary() -> pd.DataFrame:
    from quietstance.studies.identification.realdata_ml_tables import identifiability_summary

    return identifiability_summary(_ml_fits("pooled"))


def _hbedb_measures() -> pd.DataFrame:
    cols = ["cop_disp_rms_mm", "com_disp_rms_mm", "cop_vel_rms_mm_s", "com_vel_rms_mm_s",
            "com_acc_f_rms_mm_s2", "dcom_acc_f_rms_mm_s3"]  # fmt: skip
    out = pd.DataFrame({c: RNG(0).uniform(1, 2, 6) for c in cols})
    out["group"] = ["Young"] * 5 + ["Old"]
    return out


S = np.array([0.1j, 1j, 10j])

VALID: dict[str, Callable[[], dict[str, Any]]] = {
    # models
    "models.body.anthropometry": lambda: dict(mass=62.3, height=1.68),
    "models.pendulum_loop.LoopGains": lambda: dict(_GAINS),
    "models.pendulum_loop.loop_gain": lambda: dict(gains=_gains(), s=S),
    "models.pendulum_loop.closed_loop_noise_responses": lambda: dict(gains=_gains(), s=S),
    "models.pendulum_loop.neural_pid": lambda: dict(gains=_gains(), s=S),
    "models.pendulum_loop.nms": lambda: dict(gains=_gains(), s=S),
    "models.neuromuscular.nms_response": lambda: dict(s=S, inv_omega_n=0.1),
    "models.neuromuscular.nms_state_space": lambda: dict(inv_omega_n=np.array([0.1, 0.2])),
    "models.neuromuscular.nms_discrete": lambda: dict(inv_omega_n=0.1, dt=0.01),
    "models.pendulum_loop.derivative": lambda: dict(s=S, derivative_n=100.0),
    "models.pendulum_loop.derivative_coefficient": lambda: dict(form="filtered", filter_n=100.0),
    "models.double_pendulum.DoublePendulum": lambda: dict(
        m1=25.89, l1=0.857, c1=0.582, j1=1.35, m2=42.2, l2=0.841, c2=0.328, j2=2.547
    ),
    "models.double_pendulum.energy": lambda: dict(body=_body(), x=np.zeros(4)),
    "models.double_pendulum.lqr_gain": lambda: dict(
        a_c=_lin()[0], b_c=_lin()[1], q=np.eye(4), r=np.diag([5.0, 0.2])
    ),
    "models.double_pendulum.closed_loop": lambda: dict(a_c=_lin()[0], b_c=_lin()[1], k_x=_k_x()),
    "models.double_pendulum.simulate_dip": lambda: dict(
        body=_body(),
        k_x=_k_x(),
        sigma_e=0.01,
        sigma_eta=0.01,
        sigma_v=0.0,
        n_steps=20,
        dt=0.01,
        rng=RNG(0),
        batch_shape=(2,),
    ),  # fmt: skip
    "models.double_pendulum.semi_implicit_from_continuous": lambda: dict(
        a_c=np.array([[0.0, 1.0], [-1.0, 0.0]]), dt=0.1
    ),
    "models.double_pendulum.continuous_from_semi_implicit": lambda: dict(
        a_d=np.array([[1.0, 0.01], [-0.04, 0.995]]), dt=0.01
    ),
    "models.double_pendulum.gains_from_discrete": lambda: dict(
        a_d=np.array([[0.99880, 0.00995], [-0.12, 0.995]]),
        a_c=np.array([[0.0, 1.0], [8.0, 0.0]]),
        b_c=np.array([[0.0], [1.0]]),
        dt=0.01,
    ),
    "models.scalar.simulate_scalar": lambda: dict(
        a=np.array([0.2, 0.9]), n_trials=2, n_samples=50, rng=RNG(2), sigma_v=0.5
    ),
    "models.scalar.scalar_response": lambda: dict(a=0.5, noise=_scalar_noise(), sigma_v=0.5),
    "models.scalar.draw_scalar_noise": lambda: dict(
        rng=RNG(1), batch_shape=(), n_trials=2, n_samples=5
    ),
    "models.scalar.ar1_filter": lambda: dict(a=0.5, u=np.array([1.0, 0.0, 0.0]), x0=2.0),
    "models.scalar.scalar_stationary_variance": lambda: dict(a=0.5, g=1.0, sigma_w=1.0),
    # screening
    "screening.screen": lambda: dict(gains=_gains(kp=[100.0]), omega=np.logspace(-2, 2, 200)),
    "screening.frequency_grid": lambda: dict(omega_min=0.1, omega_max=10.0, points_per_decade=10),
    # simulation
    "simulation.kernel.discretised_loop": lambda: dict(
        inv_omega_n=np.full(1, 0.1),
        mgh=np.full(1, 500.0),
        k=np.full(1, 600.0),
        b=np.full(1, 5.0),
        inertia=np.full(1, 55.0),
        derivative_n=None,
        dt=0.001,
    ),  # fmt: skip
    "simulation.noise.ou_innovations": lambda: dict(rng=RNG(0), n_steps=5),
    "simulation.lab.sampling_stride": lambda: dict(dt=0.001, fs=100.0),
    "simulation.lab.lab_record": lambda: dict(
        signals=RNG(0).standard_normal((2, 400)), dt=0.001, fs=100.0, cutoff_hz=10.0
    ),
    "simulation.noise.ou_from_innovations": lambda: dict(
        xi=RNG(0).standard_normal((50, 3)), taus=np.array([0.01, 0.01, 0.01]), dt=0.001
    ),
    "simulation.systems.BatchSystems": lambda: {f: getattr(_systems(), f) for f in _BATCH_FIELDS},
    "simulation.batch.simulate_batch": lambda: dict(
        systems=_systems(),
        noise_taus=np.array([[5.0, 5.0, 0.25]]),
        keys=[(0,)],
        seed=1,
        dt=0.001,
        duration=0.3,
        transient=0.1,
        differentiator=_diff(),
    ),  # fmt: skip
    "simulation.recording.record_batch": lambda: dict(
        systems=_systems(),
        noise_taus=np.array([[5.0, 5.0, 0.25]]),
        amplitudes=np.array([[0.002, 2.0, 0.5]]),
        keys=[(0,)],
        seed=1,
        dt=0.001,
        duration=0.3,
        transient=0.1,
    ),  # fmt: skip
    "simulation.plan.simulation_plan": lambda: dict(
        accepted=_config_table(), settings=np.array([[5.0, 5.0, 0.25]])
    ),
    "simulation.plan.find_simulations": lambda: dict(
        plan=_plan(),
        configurations=[
            dict(pendulum="a", kp=100, ki=100, kd=200, k=600, inv_omega_n=0.1, noise_setting=0)
        ],
    ),  # fmt: skip
    "simulation.plan.run_plan": lambda: dict(
        plan=_plan(),
        g=9.81,
        b=5.0,
        tau=0.08,
        derivative_n=np.inf,
        seed=1,
        stream="demo",
        dt=0.001,
        duration=0.3,
        transient=0.1,
        differentiator=_diff(),
    ),  # fmt: skip
    "simulation.mix.mix_rms": lambda: dict(covariances=_covariances(), sd=[3e-3, 4e-3, 0.0]),
    "simulation.mix.mix_rms_batch": lambda: dict(
        cov=np.eye(3) * np.ones((1, 12, 1, 1)), sds=np.array([[3e-3, 4e-3, 0.0]])
    ),
    "simulation.mix.covariance_array": lambda: dict(covariances=_covariances()),
    # posturography
    "posturography.differentiator.Differentiator": lambda: dict(cutoff_hz=10.0, order=4),
    "posturography.differentiator.Differentiator.__call__": lambda: dict(
        self=_diff(), x=_sway()["cop"], fs=100.0
    ),
    "posturography.differentiator.Differentiator.zero_phase": lambda: dict(
        self=_diff(), x=_sway()["cop"], fs=100.0
    ),
    "posturography.differentiator.Differentiator.sos": lambda: dict(self=_diff(), fs=100.0),
    "posturography.differentiator.Differentiator.magnitude": lambda: dict(
        self=_diff(), f=np.array([0.1, 1.0]), fs=100.0
    ),
    "posturography.differentiator.DifferentiatorState": lambda: dict(
        differentiator=_diff(), fs=100.0, first=np.zeros(2)
    ),
    "posturography.differentiator.rms": lambda: dict(x=np.array([1.0, 3.0, 1.0, 3.0])),
    "posturography.cop.mean_speed": lambda: dict(ap=_sway()["cop"], ml=_sway()["com"], fs=100.0),
    "posturography.cop.ellipse_area": lambda: dict(ap=_sway()["cop"], ml=_sway()["com"]),
    "posturography.com.com_by_double_integration": lambda: dict(
        cop=_sway()["cop"], f_ap=_sway()["f_ap"], mass=60.0, fs=100.0
    ),
    "posturography.com.com_by_lowpass": lambda: dict(cop=_sway()["cop"], fs=100.0, omega0=2.9),
    "posturography.com.zero_force_points": lambda: dict(f_ap=_sway()["f_ap"], fs=100.0),
    "posturography.com.natural_frequency": lambda: dict(mass=70.0, com_height=1.0, inertia=70.0),
    "posturography.com.com_from_force_plate": lambda: dict(
        cop=_sway()["cop"],
        f_ap=_sway()["f_ap"],
        fs=100.0,
        mass=65.0,
        com_height=0.9,
        inertia=55.0,
        estimator="integration",
    ),  # fmt: skip
    # recordings
    "recordings.checks.Plausibility": lambda: dict(),
    "recordings.checks.check_trial": lambda: dict(
        table=_trial_table(), path="demo.csv", fs=100.0, min_duration=10.0, mass=61.2
    ),
    "recordings.hbedb.open_hbedb": lambda: dict(folder=SAMPLE, groups=["Young", "Old"]),
    "recordings.hbedb.hbedb_recordings": lambda: dict(folder=SAMPLE, groups=["Young", "Old"]),
    "recordings.hbedb.is_hbedb_folder": lambda: dict(folder=SAMPLE),
    "studies.config_sources.yaml_syntax_error": lambda: dict(
        path=SAMPLE.parents[1] / "config/config.yaml"
    ),
    "recordings.hbedb.read_hbedb_trial": lambda: dict(
        path=_hbedb().trials["path"].iloc[0], mass=54.2
    ),
    "recordings.hbedb.hbedb_subjects": lambda: dict(trials=_hbedb().trials),
    "recordings.hbedb.convert_hbedb": lambda: dict(db=_hbedb(), folder=OUT),
    # identification
    "identification.linear.autocorrelation": lambda: dict(z=_ar_data(), max_lag=3),
    "identification.linear.cr_estimate": lambda: dict(r=_r_ar1(), m=2),
    "identification.linear.cr_estimate_from_data": lambda: dict(z=_ar_data(), m=2),
    "identification.linear.ols_estimate": lambda: dict(z=_ar_data()),
    "identification.linear.ols_from_autocorrelation": lambda: dict(r=_r_ar1(2)),
    "identification.linear.relative_error": lambda: dict(true=np.eye(2), estimate=1.1 * np.eye(2)),
    "identification.yule_walker.yule_walker_var": lambda: dict(z=None, p=2, r=_r_ar1(3)),
    "identification.yule_walker.yule_walker_order": lambda: dict(z=_ar_data(), max_order=3),
    "identification.delay_free.delay_free_gains": lambda: dict(
        a_d=np.array([[0.96667, 0.00667], [-3.333, 0.6667]]), mgh=500.0, inertia=60.0, dt=0.01
    ),
    "identification.delay_free.fit_delay_free": lambda: dict(
        thetas=[_lean()], fs=100.0, mgh=500.0, inertia=60.0, m=4
    ),
    "identification.controller.nms_filter": lambda: dict(inv_omega_n=0.1, fs=100.0),
    "identification.controller.pid_nms_regressors": lambda: dict(
        theta=_lean(400), fs=100.0, tau=0.08, inv_omega_n=0.1
    ),
    "identification.controller.fit_delayed_pid": lambda: dict(
        thetas=[_lean()], torques=[_torque(_lean())], fs=100.0, tau=0.08, inv_omega_n=0.1
    ),
    "identification.regressors.delay_steps": lambda: dict(tau=0.08, fs=100.0),
    "identification.regressors.max_theta_lag": lambda: dict(n_delay=8, hold="foh"),
    "identification.regressors.delayed_pid_columns": lambda: dict(
        theta=np.ones(200),
        fs=100.0,
        tau=0.08,
        inv_omega_n=0.1,
        out=np.empty((200, 3)),
        direct=False,
    ),  # fmt: skip
    "identification.grid_fits.fit_delayed_pid_grid": lambda: dict(
        theta_parts=[np.stack([_lean(), _noise()])],
        torque_parts=[_torque(_lean())[None]],
        weights=[([1.0, 0.0], [1.0]), ([1.0, 1e-4], [1.0])],
        fs=100.0,
        tau=0.08,
        inv_omega_n=0.1,
    ),  # fmt: skip
    "identification.grid_fits.fit_delay_free_grid": lambda: dict(
        theta_parts=[np.stack([_lean(), _noise()])],
        weights=[[1.0, 0.0], [1.0, 1e-5]],
        fs=100.0,
        mgh=500.0,
        inertia=60.0,
        estimators=("cr", "ols"),
        m=4,
    ),  # fmt: skip
    "identification.grid_fits.scan_inv_omega_n": lambda: dict(
        thetas=[_lean()], torques=[_torque(_lean())], fs=100.0, tau=0.08, grid=[0.08, 0.1]
    ),
    "identification.choose_inv_omega_n": lambda: dict(
        thetas=[_lean()], torques=[_torque(_lean())], fs=100.0, tau=0.08, grid=[0.08, 0.1]
    ),
    "identification.gram.fit_setup": lambda: dict(
        estimators=("iv",),
        fs=100.0,
        tau=0.08,
        discard_s=1.0,
        theta_lags=None,
        torque_lags=(1, 2),
    ),  # fmt: skip
    "identification.information.controller_information": lambda: dict(
        gains={"k": 600.0, "b": 5.0, "kp": 100.0, "ki": 100.0, "kd": 200.0},
        mgh=500.0,
        inertia=55.0,
        tau=0.08,
        inv_omega_n=0.1,
        omega=np.linspace(0.1, 20.0, 50),
    ),  # fmt: skip
    "identification.whittle_spectrum.sway_spectrum": lambda: dict(
        params=_WHITTLE,
        f=np.array([0.1, 1.0, 10.0]),
        fs=100.0,
        body=_BODY,
        noise_taus=[0.0, 0.0, 0.0],
        lowpass={"cutoff_hz": 10.0},
        filter_rate=None,
        n_alias=1,
        derivative_n=np.inf,
    ),  # fmt: skip
    "identification.whittle_spectrum.body_constants": lambda: dict(body=_BODY, g=9.81),
    "identification.whittle.fit_whittle": lambda: dict(
        thetas=[_lean(1000)],
        fs=100.0,
        body=_BODY,
        noise_taus=[0.0, 0.0, 0.0],
        fixed={k: v for k, v in _WHITTLE.items() if k not in ("sd_n3", "sd_sensor")},
        start=None,
        bounds=None,
        n_starts=1,
        lowpass=None,
        filter_rate=None,
        band=(0.1, 20.0),
        bin_width=0.05,
        taper=0.2,
        difference=False,
        n_alias=1,
        derivative_n=np.inf,
        max_relative_se=0.3,
        seed=0,
    ),  # fmt: skip
    "identification.whittle_bound.whittle_crlb": lambda: dict(
        params=_WHITTLE,
        fs=100.0,
        body=_BODY,
        durations=[10.0],
        n_trials=1,
        free=["k", "sd_n3"],
        noise_taus=[0.0, 0.0, 0.0],
        lowpass=None,
        filter_rate=None,
        band=(0.1, 20.0),
        n_alias=1,
        derivative_n=np.inf,
        max_relative_se=0.3,
    ),  # fmt: skip
    "identification.scalar.scalar_autocorrelation": lambda: dict(
        z=np.array([[1.0, 2.0, 3.0, 2.0]]), max_lag=1
    ),
    "identification.scalar.scalar_cr_estimate": lambda: dict(r=np.array([9.0, 3.0, 1.5]), m=1),
    "identification.scalar.scalar_ols_estimate": lambda: dict(z=np.array([[1.0, 0.5, 0.25, 0.3]])),
    "identification.scalar.scalar_ols_expected": lambda: dict(a=0.8, sigma_w=1.0, sigma_v=1.0),
    # statistics
    "stats.correlations": lambda: dict(table=_xy(), pairs=[("x-y", "x", "y")]),
    "stats.group_tests": lambda: dict(table=_xy(), measures=["x"], group="g", levels=("a", "b")),
    "stats.regressions": lambda: dict(table=_xy(), pairs=[("x-y", "x", "y")]),
    "stats.friedman": lambda: dict(wide=_wide()),
    "stats.pairwise_wilcoxon": lambda: dict(wide=_wide(), alpha=0.05),
    "stats.contributions": lambda: dict(
        table=_xy().assign(t=lambda d: d.x + d.y), terms={"x": "x", "y": "y"}, total="t"
    ),
    "stats.summarise": lambda: dict(estimates=_xy(), by=["g"], value="x"),
    "stats_batch.pearson_batch": lambda: dict(x=_xy()["x"].to_numpy(), y=_xy()["y"].to_numpy()),
    "stats_batch.wilcoxon_batch": lambda: dict(
        x=_wide()["a"].to_numpy(), y=_wide()["b"].to_numpy()
    ),
    "stats_batch.friedman_batch": lambda: dict(x=_wide().to_numpy()),
    "stats_batch.expected_peak": lambda: dict(rms=1.0, rate_rms=2.0, duration=60.0),
    # support
    "rng.value_key": lambda: dict(value=0.25),
    "rng.make_rng": lambda: dict(seed=1),
    "simulation.plan.noise_settings": lambda: dict(
        time_constants={"n1": [5, 100], "n2": [5, 100], "n3": [0.025, 0.25]}, design="levels"
    ),
    "stats.dominance_order": lambda: dict(wide=_wide(), pairs=_pairwise_wilcoxon(_wide())),
    # studies
    "studies.masani2014.experiment.analysis.analyse_trial": lambda: dict(
        trial=_trial_table().drop(columns="f_z"),
        subject=_subject(),
        fs=100.0,
        differentiator=_diff(),
        discard=1.0,
    ),  # fmt: skip
    "studies.masani2014.experiment.cohort.passive_damping": lambda: dict(
        subject={"k": 600.0, "mass": 60.0, "height": 1.7}, b=5.0
    ),
    "studies.realdata.com_validation.com_accuracy": lambda: dict(
        estimate=_sway()["com"] + 1e-4, truth=_sway()["com"]
    ),
    "studies.realdata.com_validation.downsample": lambda: dict(
        table=_trial_table(), fs=100.0, target_fs=50.0
    ),
    "studies.identification.fits.identify_trials": lambda: dict(
        thetas=[_lean()],
        torques=[_torque(_lean())],
        fs=100.0,
        tau=0.08,
        inv_omega_n=0.1,
        mgh=500.0,
        inertia=60.0,
        model1={"m": 4, "first_lag": 2},
        model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]},
    ),  # fmt: skip
    "studies.masani2014.simulation.noise_map.map_mixes": lambda: dict(
        sd=[0.005, 4.5, 0.2], rho21=[1.0, 2.0], rho32=[1.0, 0.5]
    ),
    # studies: identification
    "studies.identification.fits.identify_grid": lambda: dict(
        lean_parts=[[_lean(), _noise()]],
        torque_parts=[[_torque(_lean())]],
        cells=[([1.0, 0.0], [1.0]), ([1.0, 1e-4], [1.0])],
        fs=100.0,
        tau=0.08,
        inv_omega_n=0.1,
        mgh=500.0,
        inertia=60.0,
        model1={"m": 4, "first_lag": 2},
        model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]},
    ),  # fmt: skip
    "studies.identification.realdata.identify_hbedb": lambda: dict(
        db=_hbedb(),
        tau=0.08,
        inv_omega_n_grid=[0.1],
        model1={"m": 4, "first_lag": 2},
        model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]},
        com_estimator="lowpass",
        min_duration=10.0,
    ),  # fmt: skip
    "studies.identification.realdata.normalised_summary": lambda: dict(
        table=pd.DataFrame(
            {"model": 1, "estimator": "CR", "quantity": "k_eff", "normalised": [1.1, 1.3, 1.2]}
        )  # fmt: skip
    ),
    # --- the HBEDB by ML
    "stats_icc.icc": lambda: dict(table=_icc_table(), target="t", rater="r", value="x"),
    "studies.identification.realdata_ml.hbedb_ml_units": lambda: dict(db=_hbedb()),
    "studies.identification.realdata_ml.fit_hbedb_ml": lambda: dict(
        db=_hbedb(),
        units=_ml_units(),
        signals=["lean"],
        readings=["population"],
        trial_readings=[],
        tau=0.08,
        inv_omega_n=0.1,
        noise_taus=[100.0, 100.0, 0.25],
        lowpass=None,
        com_estimator="lowpass",
        discard_s=0.5,
        min_duration=10.0,
        starts={"population": 1},
    ),  # fmt: skip
    "studies.identification.realdata_ml_tables.retest_agreement": lambda: dict(
        table=_ml_fits("trial")
    ),
    "studies.identification.realdata_ml_tables.vision_differences": lambda: dict(
        table=_ml_fits("pooled")
    ),
    "studies.identification.realdata_ml_tables.vision_paired_tests": lambda: dict(
        differences=_ml_differences()
    ),
    "studies.identification.realdata_ml_tables.identifiability_summary": lambda: dict(
        table=_ml_fits("pooled")
    ),
    "studies.identification.realdata_ml_tables.identifiability_note": lambda: dict(
        summary=_ml_summary()
    ),
    "studies.identification.synthetic.changed_subjects": lambda: dict(
        default=_gains_table(), variant=_gains_table().assign(k=[600.0, 750.0])
    ),
    "studies.identification.synthetic.identify_subject": lambda: dict(
        subject=_synthetic_subject(),
        designs=["white"],
        durations=[4.0],
        laser_sds=[0.0],
        cop_sds=[0.0],
        default_sensors={"laser_d": 0.0, "cop_ap": 0.0},
        n_trials=1,
        transient=0.5,
        fs=100.0,
        loop=_LOOP,
        noise_taus=[100.0, 100.0, 0.25],
        white_sd_n3=15.0,
        inv_omega_n_grid=[0.1],
        model1={"m": 4, "first_lag": 2},
        model2={"discard_s": 1.0, "torque_lags": [1, 2, 3]},
        seed=1,
    ),  # fmt: skip
    "studies.identification.synthetic.simulate_subject": lambda: dict(
        subject=_synthetic_subject(),
        design="white",
        n_trials=1,
        duration=0.5,
        transient=0.2,
        fs=100.0,
        loop=_LOOP,
        noise_taus=[100.0, 100.0, 0.25],
        white_sd_n3=15.0,
        seed=1,
    ),  # fmt: skip
    "studies.identification.synthetic.recorded_leans": lambda: dict(
        subject=_synthetic_subject(),
        trials=[pd.DataFrame({"laser_d": [0.01, 0.02, 0.03]})],
        design="white",
        laser_sd=1e-5,
        seed=1,
    ),  # fmt: skip
    "studies.identification.ml.ml_truth": lambda: dict(
        subject=_synthetic_subject(),
        design="cohort",
        loop=_LOOP,
        white_sd_n3=15.0,
        sensor_sd=1e-5,
    ),  # fmt: skip
    "studies.identification.ml.fit_ml": lambda: dict(
        subject=_synthetic_subject(),
        design="white",
        thetas=[np.cumsum(RNG(0).normal(0.0, 1e-4, 1000))],
        fits=[{"name": "1x10", "n_trials": 1, "duration": 10.0, "hold": "truth", "body": "truth"}],
        fs=100.0,
        loop=_LOOP,
        noise_taus=[100.0, 100.0, 0.25],
        white_sd_n3=15.0,
        laser_sd=1e-5,
        population_inv_omega_n=0.1,
        n_starts=1,
        max_relative_se=0.3,
        bin_width=0.02,
        taper=0.2,
        seed=1,
    ),  # fmt: skip
    "studies.identification.ml_tables.ml_summary": lambda: dict(
        ml_estimates=_ml_estimates(),
        estimates=_estimates().assign(cohort="default", error_pct=1.0),
        default_sensors={"laser_d": 0.0, "cop_ap": 0.0},
        max_relative_se=0.3,
    ),  # fmt: skip
    "studies.identification.ml_tables.ml_targets": lambda: dict(
        summary=pd.DataFrame(
            {
                "design": "cohort",
                "fit": "f",
                "hold": "population",
                "quantity": "k_plus_kp",
                "ml_median_abs_error_pct": [3.0],
                "spread_to_crlb": 1.1,
                "coverage": 0.94,
                "identifiable": True,
            }
        ),
        max_k_plus_kp_error_pct=5.0,
        max_spread_to_crlb=1.5,
        coverage=[0.9, 0.98],
    ),  # fmt: skip
    "studies.identification.tables.delay_free_bias": lambda: dict(
        summary=pd.DataFrame(
            {
                "design": "white",
                "duration_s": 60.0,
                "laser_sd_m": [0.0, 1e-5],
                "cop_sd_m": 0.0,
                "model": 1,
                "estimator": "CR",
                "quantity": "k_eff",
                "n_subjects": 3,
                "median_abs_error_pct": 40.0,
                "median_error_pct": 40.0,
                "iqr_error_pct": 5.0,
            }
        )  # fmt: skip
    ),
    "studies.identification.tables.error_summary": lambda: dict(
        estimates=pd.DataFrame(
            {
                "design": "white",
                "duration_s": 60.0,
                "laser_sd_m": 0.0,
                "cop_sd_m": 0.0,
                "model": 1,
                "estimator": "CR",
                "quantity": "k_eff",
                "error_pct": [-10.0, 5.0, 20.0],
            }
        )  # fmt: skip
    ),
    "studies.identification.tables.group_comparison": lambda: dict(
        estimates=pd.DataFrame(
            {
                "cohort": "default",
                "design": "white",
                "model": 1,
                "estimator": "CR",
                "quantity": "k_eff",
                "group": ["young"] * 5 + ["elderly"] * 5,
                "id": range(10),
                "estimate": RNG(0).normal(700, 50, 10),
                "true": RNG(1).normal(700, 40, 10),
            }
        ),  # fmt: skip
        levels=["young", "elderly"],
    ),
    "studies.identification.tables.group_estimates": lambda: dict(
        estimates=_estimates(),
        cohorts={"default": _bodies(), "variant": _bodies()},
        default_sensors={"laser_d": 0.0, "cop_ap": 0.0},
    ),  # fmt: skip
    "studies.identification.tables.identifiability_summary": lambda: dict(
        table=pd.DataFrame(
            {
                "record_s": 300.0,
                "quantity": "kd",
                "rel_se": [0.1, 0.2],
                "distinguishable": [True, False],
                "record_needed_s": [300, 1200],
            }
        )  # fmt: skip
    ),
    "studies.identification.tables.per_mgh": lambda: dict(
        estimates=_estimates().iloc[:1], cohort=_bodies()
    ),
    "studies.identification.truth.identifiability": lambda: dict(
        subject=_synthetic_subject(),
        loop={"b": 5.0, "tau": 0.08},
        record_s=[300.0],
        target=0.1,
    ),  # fmt: skip
    "studies.identification.truth.true_values": lambda: dict(
        subject={"k": 600.0, "kp": 100.0, "ki": 50.0, "kd": 200.0}, b=5.0
    ),
    # studies: lee2021
    "studies.lee2021.dip.identification_study": lambda: dict(
        body=_body(),
        k_x=_k_x(),
        sigma_e_values=[0.02],
        sigma_v_values=[0.001],
        sigma_eta=0.01,
        n_trials=2,
        n_steps=200,
        dt=0.01,
        iterations=1,
        m=3,
        yw_max_order=2,
        rng=RNG(0),
    ),  # fmt: skip
    "studies.lee2021.dip.summary_tables": lambda: dict(
        errors=pd.DataFrame(
            {
                "case": "case1",
                "sigma_e": 0.01,
                "sigma_v": 0.001,
                "sigma_eta": 0.01,
                "iteration": [0, 1],
                "estimator": "OLS",
                "order": 1,
                "e_A": [0.1, 0.3],
                "e_K": [0.2, 0.2],
            }
        )  # fmt: skip
    ),
    "studies.lee2021.scalar.cr_hyperparameter_study": lambda: dict(
        a_values=[0.5],
        m_values=[1],
        n_trials_fixed=2,
        n_trials_values=[1],
        m_fixed=1,
        n_samples=50,
        iterations=2,
        seed=1,
    ),  # fmt: skip
    "studies.lee2021.scalar.scalar_method_comparison": lambda: dict(
        a_values=[0.5],
        sigma_r_values=[1.0],
        n_trials=2,
        n_samples=50,
        iterations=2,
        m_values=[1],
        seed=1,
    ),  # fmt: skip
    "studies.lee2021.scalar.fig1_tables": lambda: dict(estimates=_fig1_estimates()),
    "studies.lee2021.scalar.fig2_tables": lambda: dict(estimates=_fig2_estimates()),
    # studies: masani2014 experiment
    "studies.masani2014.experiment.analysis.analyse_force_plate_trial": lambda: dict(
        trial=_plate_trial(),
        subject={"mass": 60.0, "height": 1.7},
        fs=100.0,
        differentiator=_diff(),
        discard=1.0,
        com_estimator="lowpass",
    ),  # fmt: skip
    "studies.masani2014.experiment.analysis.estimate_com": lambda: dict(
        trial=_plate_trial(), body=_anthropometry(), fs=100.0, estimator="lowpass"
    ),
    "studies.masani2014.experiment.cohort.draw_cohort": lambda: dict(
        groups={"young": _cohort_group()},
        body_cfg={"deviation_sd": {"m": 0.01, "h": 0.02, "k": 0.05}, "laser_height_fraction": 0.59},
        screening={"phase_margin_deg": 5.0, "gain_margin_db": 2.0, "gain_margin_reading": "upper"},
        seed=1,
        b=5.0,
        tau=0.08,
    ),  # fmt: skip
    "studies.masani2014.experiment.cohort.record_subject": lambda: dict(
        subject=_synthetic_subject(),
        n_trials=1,
        duration=0.3,
        transient=0.1,
        fs=100.0,
        b=5.0,
        tau=0.08,
        noise_taus=[100.0, 100.0, 0.25],
        sensor_sd={"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5},
        seed=1,
    ),  # fmt: skip
    "studies.masani2014.experiment.tables.fig2_tables": lambda: dict(
        subjects=_measures_table().assign(group=["young"] * 4 + ["elderly"] * 4),
        groups=["young", "elderly"],
    ),
    "studies.masani2014.experiment.tables.fig3_tables": lambda: dict(subjects=_measures_table()),
    # studies: masani2014 simulation
    "studies.masani2014.simulation.grid.build_grid": lambda: dict(
        pendulums=[_PENDULUM],
        kp=[100.0],
        ki=[0.0],
        kd=[200.0],
        k=[0.0, 600.0],
        inv_omega_n=[0.1],
    ),  # fmt: skip
    "studies.masani2014.simulation.grid.gains_from_table": lambda: dict(
        table=_grid(), b=5.0, tau=0.08, derivative_n=np.inf
    ),
    "studies.masani2014.simulation.grid.screen_grid": lambda: dict(
        grid=_grid(),
        b=5.0,
        tau=0.08,
        derivative_n=np.inf,
        phase_margin_deg=5.0,
        gain_margin_db=2.0,
        omega=np.logspace(-2, 2, 200),
    ),  # fmt: skip
    "studies.masani2014.simulation.grid.require_accepted": lambda: dict(
        table=_screened(), reading="upper"
    ),
    "studies.masani2014.simulation.grid.screening_counts": lambda: dict(
        table=_screened(), readings=["upper"]
    ),
    "studies.masani2014.simulation.grid.stable_ranges": lambda: dict(
        table=_screened(), readings=["upper"]
    ),
    "studies.masani2014.simulation.noise_map.map_marks": lambda: dict(
        covariances=_covariances_20(),
        sd=[1.0, 1.0, 1.0],
        cohort=pd.DataFrame(
            {"group": ["y", "y"], "sd_n1": [1.0, 1.0], "sd_n2": [2.0, 8.0], "sd_n3": [1.0, 1.0]}
        ),
        claims=_map_claims(),
        **_MIX_OPTIONS,
        exclude=False,
    ),  # fmt: skip
    "studies.masani2014.simulation.noise_map.noise_map": lambda: dict(
        covariances=_covariances_20(),
        sd=[1.0, 1.0, 1.0],
        rho21=[0.5, 2.0],
        rho32=[1.0],
        claims=_map_claims(),
        **_MIX_OPTIONS,
        exclude=False,
    ),  # fmt: skip
    "studies.masani2014.simulation.noise_map.sensitivity_tables": lambda: dict(
        covariances=_covariances_20(),
        sd=[1.0, 1.0, 1.0],
        scales=[0.5, 2.0],
        **_MIX_OPTIONS,
        exclude=False,
    ),  # fmt: skip
    "studies.masani2014.simulation.noise_map.sway_settings": lambda: dict(
        covariances=_covariances_20(),
        sd=[1.0, 1.0, 1.0],
        claims=_map_claims(),
        **_MIX_OPTIONS,
    ),  # fmt: skip
    "studies.masani2014.simulation.verdicts.mix_verdicts": lambda: dict(
        covariances=_covariances_20(),
        sds=np.array([[1.0, 1.0, 1.0]]),
        **_MIX_OPTIONS,
        exclude=False,
    ),  # fmt: skip
    "studies.masani2014.simulation.verdicts.judge_cells": lambda: dict(
        table=_cells_table(), claims=_map_claims(0.9)
    ),
    "studies.masani2014.simulation.plausibility.figure_simulations": lambda: dict(
        simulations=pd.DataFrame({"sim_id": range(4), "plausible": [True, True, False, True]}),
        exclude=True,
    ),
    "studies.masani2014.simulation.plausibility.plausibility_table": lambda: dict(
        simulations=pd.DataFrame(
            {
                "pendulum": ["a", "a", "b"],
                "cop_disp_rms_mm": [5.0, 50, 130],
                "cop_peak_mm": [20.0, 200, 500],
            }
        ),  # fmt: skip
        bound_m=0.125,
    ),
    "studies.masani2014.simulation.tables.fig4_tables": lambda: dict(rms=_fig4_rms()),
    "studies.masani2014.simulation.tables.fig5_tables": lambda: dict(rms=_fig5_rms(), alpha=0.05),
    # studies: realdata
    "studies.realdata.com_validation.validate_com_estimators": lambda: dict(
        cohort=pd.DataFrame([{**_synthetic_subject(), "mass": 62.0, "height": 1.68}]),
        n_trials=1,
        duration=11.0,
        transient=0.5,
        fs=100.0,
        rates=[100.0, 50.0],
        noise_taus=[100.0, 100.0, 0.25],
        sensor_sd={"cop_ap": 5e-5, "f_ap": 0.02, "laser_d": 1e-5},
        seed=1,
        loop=_LOOP,
        discard=0.5,
    ),  # fmt: skip
    "studies.realdata.com_validation.validation_summary": lambda: dict(
        table=pd.DataFrame(
            {
                "estimator": ["lowpass", "integration"] * 2,
                "fs_hz": 100.0,
                "rms_error_pct": [2.0, 3.0, 2.5, 3.5],
                "r": [0.99, 0.98, 0.99, 0.97],
            }
        )  # fmt: skip
    ),
    "studies.realdata.hbedb.central_claim": lambda: dict(
        subject_correlations=_claim_r(), trial_correlations=_claim_r()
    ),
    "studies.realdata.hbedb.empty_selection": lambda: dict(db=_hbedb()),
    "studies.realdata.hbedb.hbedb_tables": lambda: dict(
        trials=_hbedb_measures(),
        subjects=_hbedb_measures(),
        groups=["Young", "Old"],
        min_group_size=3,
    ),  # fmt: skip
    "studies.realdata.hbedb.measure_trials": lambda: dict(
        db=_hbedb(),
        rows=[0],
        differentiator=_diff(),
        discard=0.5,
        min_duration=10.0,
        com_estimator="lowpass",
    ),  # fmt: skip
    "studies.realdata.hbedb.subject_means": lambda: dict(
        trials=pd.DataFrame(
            {
                "trial": ["a", "b"],
                "subject": ["1", "1"],
                "vision": "Open",
                "surface": "Firm",
                "group": "Young",
                "cop_disp_rms_mm": [2.0, 4.0],
            }
        ),
        subjects=pd.DataFrame({"id": ["1"], "sex": "F", "age": 30.0, "mass": 60.0, "height": 1.7}),
    ),  # fmt: skip
}

CHOICES = {"form", "estimator", "design", "reading", "fmt", "case", "com_estimator"}
"""String parameters whose value is one of a few names (the others are free text)."""

RATES = {"fs", "dt", "target_fs"}
"""Numbers that are a sampling rate or step: 0 and -1 are bad values too."""

# ------------------------------------------------------------------ kinds and bad values


def kind_of(annotation: Any) -> tuple[str | None, bool]:
    """The kind of a parameter from its annotation, and whether None is valid."""
    text = str(annotation).replace(" ", "")
    optional = "|None" in text or text.startswith("Optional[")
    base = text.replace("|None", "")
    if base in ("float", "int", "float|str"):
        return ("int" if base == "int" else "float"), optional
    if base.startswith(("Sequence[ArrayLike]", "Sequence[np.ndarray]", "Sequence[FloatArray]")):
        return "trials", optional
    if base in ("ArrayLike", "np.ndarray", "FloatArray", "NDArray[np.float64]", "Sequence[float]"):
        return "array", optional
    if base == "pd.DataFrame":
        return "frame", optional
    if base == "tuple[float,float]":
        return "bounds", optional
    if base == "str":
        return "str", optional
    if base == "Sequence[str]":
        return "names", optional
    if base == "str|Path":
        return "path", optional
    return None, optional


def _complexify(value: Any) -> Any:
    return np.asarray(1.0 if value is None else value).real + 1j


def _with_nan(value: Any) -> Any:
    out = np.array(1.0 if value is None else value)
    out = out.astype(complex if out.dtype.kind == "c" else float)
    if out.ndim == 0:
        return np.nan
    out.flat[0] = np.nan
    return out


def _duplicated(table: pd.DataFrame) -> pd.DataFrame:
    return pd.concat([table, table.iloc[:, [-1]]], axis=1)


def bad_values(param: str, kind: str, optional: bool, valid: Any) -> dict[str, Any]:
    """The bad values of a parameter's kind, by label."""
    out: dict[str, Any] = {}
    if kind in ("float", "int"):
        out = {"nan": np.nan, "inf": np.inf, "str": "100", "complex": 1 + 1j}
        if param in RATES:
            out |= {"zero": 0.0, "negative": -1.0}
    elif kind == "array":
        out = {"empty": np.zeros(0), "nan": _with_nan(valid), "complex": _complexify(valid),
               "str": "abc"}  # fmt: skip
    elif kind == "trials":
        out = {"bare-1d": np.zeros(200), "bare-2d": np.zeros((2, 200)),
               "bare-3d": np.zeros((1, 2, 200))}  # fmt: skip
    elif kind == "frame":
        out = {"duplicated-column": _duplicated(valid), "array": np.zeros((3, 3))}
    elif kind == "bounds":
        out = {"short": (1.0,), "reversed": (2.0, 1.0), "nan": (np.nan, 1.0), "number": 1.0}
    elif kind == "str" and param in CHOICES:
        out = {"unknown": "no-such-name"}
    elif kind == "names":
        # a bare string iterates as its characters: the valid names run together
        out = {"bare-str": "".join(valid) if valid and not isinstance(valid, str) else "abc"}
    elif kind == "path":
        out = {"number": 1.0, "none": None} if not optional else {"number": 1.0}
    if kind in ("float", "int", "array") and not optional:
        out["none"] = None
    return out


_S_FUNCTIONS = (
    "models.pendulum_loop.loop_gain", "models.pendulum_loop.closed_loop_noise_responses",
    "models.pendulum_loop.neural_pid", "models.pendulum_loop.nms",
    "models.neuromuscular.nms_response", "models.pendulum_loop.derivative",
)  # fmt: skip

ALLOWED: dict[tuple[str, str, str], str] = {
    # complex frequencies: s is complex by definition
    **{
        (f, "s", bad): reason
        for f in _S_FUNCTIONS
        for bad, reason in (
            ("complex", "s is a complex frequency"),
            ("empty", "no frequency, no response: the screen evaluates empty subsets"),
        )
    },
    ("identification.regressors.delayed_pid_columns", "out", "nan"): "out is overwritten",
    ("rng.value_key", "value", "inf"): "an infinite number has its key (derivative_n = inf)",
    ("models.pendulum_loop.derivative", "derivative_n", "inf"): "inf is the ideal derivative",
    ("models.pendulum_loop.derivative", "derivative_n", "empty"): "as s: empty subsets",
    ("models.neuromuscular.nms_response", "inv_omega_n", "empty"): "as s: empty subsets",
    ("models.pendulum_loop.derivative_coefficient", "filter_n", "inf"): "inf: no filter",
    ("simulation.plan.run_plan", "derivative_n", "inf"): "inf is the ideal derivative",
    **{
        (f"identification.{f}", "derivative_n", "inf"): "inf is the ideal derivative"
        for f in (
            "whittle_spectrum.sway_spectrum",
            "whittle.fit_whittle",
            "whittle_bound.whittle_crlb",
        )
    },  # fmt: skip
    **{
        (f, "derivative_n", "inf"): "inf is the ideal derivative"
        for f in (
            "studies.masani2014.experiment.cohort.draw_cohort",
            "studies.masani2014.experiment.cohort.record_subject",
            "studies.masani2014.simulation.grid.gains_from_table",
            "studies.masani2014.simulation.grid.screen_grid",
        )
    },
    ("models.pendulum_loop.LoopGains", "kp", "empty"): "an empty batch of gains (screen refuses)",
    **{
        ("models.pendulum_loop.LoopGains", f, "empty"): "an empty batch of gains"
        for f in ("ki", "kd", "k", "b", "tau", "inv_omega_n", "mgh", "inertia", "derivative_n")
    },
    **{
        ("simulation.systems.BatchSystems", f, "empty"): "an empty batch of systems"
        for f in _BATCH_FIELDS
    },
}
"""(callable, parameter, bad value) that are valid input, with the reason."""


_RECORD = "a result or settings record (dataclass / NamedTuple) built by checked functions"
_EXC = "an exception class: raised, not called with user data"
_PLOT = "draws a table its *_tables function returns; the walk checks that function's inputs"
_CONFIG = "takes the config mapping, checked key by key in test_config_checks / test_bad_input"
_FILES = "takes paths and files (I/O); bad files are test_bad_input's recordings cases"
_TEXT = "formats a number or a note for a table: NaN and text are valid input"
_CLAIMS = "takes the claims spec (YAML) and result tables; checked by test_claims"
_GRAM = "the Gram-matrix internals of fit_delayed_pid, whose arguments it builds and checks"
_KERNEL = "the numba kernel: takes the checked records simulate_batch builds"
_OBJECT = "takes only a checked object or a mapping (no number, array or table of the user)"

SKIP: dict[str, str] = {
    **dict.fromkeys(
        [
            "identification.controller.ControllerFit",
            "identification.delay_free.DelayFreeFit",
            "recordings.hbedb.HBEDBFolder",
            "identification.gram.ControllerFit",
            "identification.gram.FitSetup",
            "identification.whittle.WhittleFit",
            "identification.whittle_bound.WhittleBound",
            "stats_icc.ICCResult",
            "models.body.Anthropometry",
            "models.scalar.ScalarNoise",
            "models.scalar.ScalarSimulation",
            "simulation.batch.SimulationResult",
            "simulation.kernel_inputs.Accumulators",
            "simulation.kernel_inputs.NoiseInputs",
            "simulation.kernel_inputs.RunSettings",
            "simulation.kernel_inputs.SystemCoefficients",
            "studies.lee2021.settings.DipCaseSettings",
            "studies.lee2021.settings.ScalarSettings",
            "studies.masani2014.settings.LoopSettings",
            "studies.masani2014.settings.RunSettings",
            "studies.masani2014.settings.ScreenSettings",
        ],
        _RECORD,
    ),
    **dict.fromkeys(
        [
            "recordings.checks.RecordingError",
            "studies.config.ConfigError",
            "identification.whittle_bound.SingularInformationError",
        ],
        _EXC,
    ),
    **dict.fromkeys([n for n in CATALOGUE if ".plots.plot_" in n or "_plots.plot_" in n], _PLOT),
    **dict.fromkeys(
        [
            "studies.config.check_config",
            "studies.config.moved_keys",
            "studies.config.plain",
            "studies.config.schema_errors",
            "studies.config.validate",
            "studies.config_checks.input_folders",
            "studies.config_sources.coerce_overrides",
            "studies.config_sources.duplicate_keys",
        ],
        _CONFIG,
    ),
    **dict.fromkeys(
        [
            "io.atomic_path",
            "io.save_figure",
            "io.setup_logging",
            "io.write_table",
            "recordings.format.list_trials",
            "recordings.format.load_subjects",
            "recordings.format.read_trial",
            "recordings.format.trial_files",
            "recordings.writers.write_recordings",
            "recordings.writers.write_subjects",
            "recordings.writers.write_trials",
            "studies.masani2014.experiment.analysis.analyse_recordings",
        ],
        _FILES,
    ),
    **dict.fromkeys(["plotting.fraction_label", "plotting.number_text", "plotting.p_text"], _TEXT),
    **dict.fromkeys(["claims.evaluate", "claims.judge", "claims.to_markdown"], _CLAIMS),
    **dict.fromkeys(
        [
            "identification.gram.fit_from_gram",
            "identification.gram.gram_of_parts",
            "identification.gram.solve_normal",
        ],
        _GRAM,
    ),
    "simulation.kernel.run_system": _KERNEL,
    **dict.fromkeys(
        ["models.double_pendulum.linearise", "simulation.plan.simulation_key", "rng.stable_key"],
        _OBJECT,
    ),
    "studies.masani2014.settings.noise_sd": _CONFIG,
}
"""Catalogued callables not walked, each with its reason."""

# Each family of the posturography measures keeps its own entries in a module
# ``tests/walk_<name>.py`` (dicts ``VALID``, ``ALLOWED``, ``SKIP``, ``CHOICES``), so that
# the families' authors do not edit one table at once.
for _extra in sorted(Path(__file__).parent.glob("walk_*.py")):
    _module = importlib.import_module(_extra.stem)
    VALID.update(getattr(_module, "VALID", {}))
    ALLOWED.update(getattr(_module, "ALLOWED", {}))
    SKIP.update(getattr(_module, "SKIP", {}))
    CHOICES |= set(getattr(_module, "CHOICES", ()))


# ------------------------------------------------------------------ the walk


def _call(name: str, kwargs: dict[str, Any]) -> Any:
    obj = _resolve(name)
    if any(v is OUT for v in kwargs.values()):
        with tempfile.TemporaryDirectory() as tmp:
            return _call(name, {k: Path(tmp) if v is OUT else v for k, v in kwargs.items()})
    if "self" in kwargs:
        kwargs = dict(kwargs)
        return obj(kwargs.pop("self"), **kwargs)
    return obj(**kwargs)


def _parameters(name: str) -> list[tuple[str, str, bool]]:
    """(parameter, kind, optional) of each walkable parameter of a callable."""
    obj = _resolve(name)
    hints = inspect.signature(obj.__init__ if inspect.isclass(obj) else obj).parameters
    out = []
    for param in hints.values():
        if param.name == "self" or param.kind in (param.VAR_POSITIONAL, param.VAR_KEYWORD):
            continue
        kind, optional = kind_of(param.annotation)
        if kind is not None:
            out.append((param.name, kind, optional))
    return out


def _cases() -> list[tuple[str, str, str]]:
    cases = []
    for name in VALID:
        valid = VALID[name]()
        for param, kind, optional in _parameters(name):
            default = inspect.signature(_resolve(name)).parameters[param].default
            value = valid.get(param, default)
            if value is inspect.Parameter.empty:
                continue
            for label in bad_values(param, kind, optional, value):
                if (name, param, label) not in ALLOWED:
                    cases.append((name, param, label))
    return cases


CASES = _cases()


def test_every_valid_example_call_runs():
    """The table's valid calls are valid: each bad value then is the only thing wrong."""
    failed = {}
    for name, make in VALID.items():
        try:
            _call(name, make())
        except Exception as err:  # noqa: BLE001 - collect every failure
            failed[name] = f"{type(err).__name__}: {err}"
    assert not failed, failed


@pytest.mark.bad_input(
    "library",
    "Any public function or class given one bad argument: NaN, infinity, the string "
    "`'100'`, a complex number, `None`, an empty or complex array, a bare array for a "
    "list of trials, a duplicated column, a malformed bound, an unknown choice, a rate of "
    "0 or below",
    "a `TypeError` or `ValueError` whose message names the argument, never a "
    "`ComplexWarning`; the few exceptions (a complex `s` is a frequency) are listed with "
    "their reasons",
)
@pytest.mark.filterwarnings("error::numpy.exceptions.ComplexWarning")
@pytest.mark.parametrize(("name", "param", "label"), CASES, ids=["-".join(c) for c in CASES])
def test_class8_every_public_callable_names_a_bad_argument(name, param, label):
    valid = VALID[name]()
    default = inspect.signature(_resolve(name)).parameters[param].default
    kind, optional = dict((p, (k, o)) for p, k, o in _parameters(name))[param]
    bad = bad_values(param, kind, optional, valid.get(param, default))[label]
    with pytest.raises((TypeError, ValueError)) as err:
        _call(name, {**valid, param: bad})
    message = str(err.value)
    assert re.search(rf"(?<![\w]){re.escape(param)}(?![\w])", message), (
        f"{name}({param}={label}) raised {type(err.value).__name__} without naming "
        f"{param!r}: {message}"
    )


def test_every_public_callable_is_walked_or_skipped_with_a_reason():
    callables = set(_callables())
    walked = {n for n in VALID if n in callables}
    methods = {n for n in VALID if n not in callables}
    assert all(_resolve(m) for m in methods)  # walked methods of catalogued classes
    missing = sorted(callables - walked - set(SKIP))
    assert not missing, f"neither walked nor skipped: {missing}"
    both = sorted(walked & set(SKIP))
    assert not both, f"walked and skipped: {both}"
    assert all(len(reason) > 20 for reason in SKIP.values())
    assert set(SKIP) <= callables, sorted(set(SKIP) - callables)


def test_the_walk_tries_every_kind():
    kinds = {kind for name in VALID for _, kind, _ in _parameters(name)}
    assert {"float", "int", "array", "trials", "frame", "bounds", "str", "names", "path"} <= kinds
