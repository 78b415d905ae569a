"""The API walk's entries for :mod:`quietstance.identification.whittle_inputs`."""

import numpy as np

_BODY = {"m": 59.2, "h": 0.846, "inertia": 55.2}
_TRUTH = dict(k=600.0, b=5.0, kp=100.0, ki=100.0, kd=200.0, tau=0.08, inv_omega_n=0.1,
              sd_n1=0.0, sd_n2=0.0, sd_n3=15.0, sd_sensor=2e-5)  # fmt: skip

VALID = {
    "identification.whittle_inputs.input_uncertainty": lambda: dict(
        params=_TRUTH,
        fs=100.0,
        body=_BODY,
        durations=[10.0],
        n_trials=1,
        free=["k", "kp", "sd_n3"],
        inputs_sd={"inv_omega_n": 0.01, "m": 0.01, "h": 0.02, "shape": 0.05},
        noise_taus=[0.0, 0.0, 0.0],
        lowpass=None,
        filter_rate=None,
        band=(0.1, 20.0),
        n_alias=1,
        derivative_n=np.inf,
        max_relative_se=0.3,
        channel="lean",
        skip_lowest=0,
        covariance=np.eye(3),
        lean_from_torque=False,
    ),
}

SKIP = {
    "identification.whittle_inputs.InputUncertainty": "a frozen record of results: "
    "input_uncertainty makes it, no user value goes in",
}

ALLOWED = {
    ("identification.whittle_inputs.input_uncertainty", "derivative_n", "inf"): (
        "inf is the ideal derivative"
    ),
}
