"""The API walk's entries for :mod:`quietstance.identification.whittle_joint`."""

import numpy as np

_BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}
_TRUTH = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
              sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5, sd_torque=0.05)  # fmt: skip


def _pair(n: int = 1000) -> tuple[np.ndarray, np.ndarray]:
    """A sway-like lean (AR(1), 0.16 Hz corner) and its rigid pendulum's torque, noisy."""
    rng = np.random.default_rng(3)
    x = np.zeros(n)
    for i in range(1, n):
        x[i] = 0.99 * x[i - 1] + 1e-4 * rng.standard_normal()
    f = np.fft.rfftfreq(n, 0.01)
    torque = np.fft.irfft(np.fft.rfft(x) * (491.3 + 55.2 * (2 * np.pi * f) ** 2), n)
    return x, torque + 0.05 * rng.standard_normal(n)


VALID = {
    "identification.whittle_joint_data.pendulum_factor": lambda: dict(
        f=np.array([0.0, 1.0]), mgh=491.3, inertia=55.2
    ),
    "identification.whittle_joint.fit_whittle_joint": lambda: dict(
        leans=[_pair()[0]],
        torques=[_pair()[1]],
        fs=100.0,
        body=_BODY,
        noise_taus=[0.0, 0.0, 0.0],
        fixed={k: v for k, v in _TRUTH.items() if k not in ("sd_n3", "sd_sensor", "sd_torque")},
        start=None,
        bounds=None,
        n_starts=1,
        lowpass=None,
        filter_rate=None,
        band=(0.1, 20.0),
        bin_width=0.05,
        taper=0.2,
        n_alias=1,
        derivative_n=np.inf,
        max_relative_se=0.3,
        seed=0,
        skip_lowest=0,
    ),
    "identification.whittle_joint.whittle_crlb_joint": lambda: dict(
        params=_TRUTH,
        fs=100.0,
        body=_BODY,
        durations=[10.0],
        n_trials=1,
        free=["k", "sd_n3", "sd_torque"],
        noise_taus=[0.0, 0.0, 0.0],
        lowpass=None,
        filter_rate=None,
        band=(0.1, 20.0),
        n_alias=1,
        derivative_n=np.inf,
        max_relative_se=0.3,
        skip_lowest=0,
    ),
}

ALLOWED = {
    (f"identification.whittle_joint.{f}", "derivative_n", "inf"): "inf is the ideal derivative"
    for f in ("fit_whittle_joint", "whittle_crlb_joint")
}
