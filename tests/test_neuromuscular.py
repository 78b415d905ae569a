"""The neuromuscular filter's one definition against SciPy's LTI tools (an independent oracle)."""

from __future__ import annotations

import numpy as np
import pytest
from scipy import signal

from quietstance.models.neuromuscular import nms_discrete, nms_response, nms_state_space
from quietstance.models.pendulum_loop import LoopGains, nms

CASES = [(0.1, 0.001), (0.15, 0.01), (0.07, 0.004), (0.3, 0.001)]


def _tf(inv_wn):
    wn = 1.0 / inv_wn
    return [wn * wn], [1.0, 2.0 * wn, wn * wn]


@pytest.mark.parametrize("inv_wn", [0.05, 0.1, 0.2])
def test_the_frequency_response_is_scipys_freqresp(inv_wn):
    w = np.geomspace(0.01, 1e3, 200)
    _, expected = signal.freqresp(signal.TransferFunction(*_tf(inv_wn)), w)
    np.testing.assert_allclose(nms_response(1j * w, inv_wn), expected, rtol=1e-12)
    gains = LoopGains(kp=0, ki=0, kd=0, k=0, b=0, tau=0.1, inv_omega_n=inv_wn, mgh=1, inertia=1)
    np.testing.assert_array_equal(nms(gains, 1j * w), nms_response(1j * w, inv_wn))


def test_the_state_space_realises_the_transfer_function():
    for inv_wn in (0.05, 0.1, 0.2):
        a, b, c = nms_state_space(inv_wn)
        num, den = signal.ss2tf(a, b, c, np.zeros((1, 1)))
        np.testing.assert_allclose(num[0][1:], [0.0, _tf(inv_wn)[0][0]], atol=1e-9)
        np.testing.assert_allclose(den, _tf(inv_wn)[1], rtol=1e-14)
    batch = nms_state_space(np.array([0.1, 0.2]))
    np.testing.assert_array_equal(batch[0][1], nms_state_space(0.2)[0])


@pytest.mark.parametrize(("inv_wn", "dt"), CASES)
def test_both_discrete_forms_are_scipys_zero_order_hold(inv_wn, dt):
    num, den, _ = signal.cont2discrete(_tf(inv_wn), dt, method="zoh")
    b, a = nms_discrete(inv_wn, dt)
    np.testing.assert_array_equal(b[1:], np.ravel(num)[1:])  # the same operations: same bits
    np.testing.assert_array_equal(a, den)
    assert b[0] == 0.0
    bs, as_ = nms_discrete(inv_wn, dt, form="state_space")
    np.testing.assert_allclose(bs, np.ravel(num), rtol=1e-12, atol=1e-16)
    np.testing.assert_allclose(as_, den, rtol=1e-13)
    np.testing.assert_allclose(a, np.poly([np.exp(-dt / inv_wn)] * 2), rtol=1e-13)


def test_an_unknown_form_is_refused():
    with pytest.raises(ValueError, match="form must be one of"):
        nms_discrete(0.1, 0.001, form="bilinear")
