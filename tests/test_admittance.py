"""Tests for aci_cli.control.admittance (Eq. 3)."""

from __future__ import annotations

import numpy as np
import pytest

from aci_cli.config import AdmittanceGains
from aci_cli.control.admittance import Admittance

PAPER = AdmittanceGains(mass=(6.0, 6.0, 6.0), damping=(30.0, 30.0, 30.0))
DT = 0.002


def test_step_response_is_exact_first_order():
    adm = Admittance(PAPER, DT)
    f = np.array([15.0, -30.0, 6.0])
    tau = 6.0 / 30.0
    for k in range(1, 501):
        v = adm.step(f)
        expected = f / 30.0 * (1.0 - np.exp(-k * DT / tau))
        np.testing.assert_allclose(v, expected, rtol=0, atol=1e-12)


def test_dc_gain_is_one_over_damping():
    adm = Admittance(PAPER, DT)
    for _ in range(5000):  # 10 s = 50 time constants
        v = adm.step([30.0, 0.0, -60.0])
    np.testing.assert_allclose(v, [1.0, 0.0, -2.0], atol=1e-9)


def test_axes_are_independent_with_their_own_gains():
    adm = Admittance(AdmittanceGains(mass=(1.0, 2.0, 4.0), damping=(10.0, 10.0, 40.0)), DT)
    v = adm.step([10.0, 10.0, 40.0])
    a = np.exp(-np.array([10.0, 10.0, 40.0]) * DT / np.array([1.0, 2.0, 4.0]))
    np.testing.assert_allclose(v, (1.0 - a) * np.array([1.0, 1.0, 1.0]), rtol=1e-12)
    np.testing.assert_allclose(adm.time_constant_s, [0.1, 0.2, 0.1])


def test_stable_for_a_period_longer_than_the_time_constant():
    adm = Admittance(PAPER, dt=1.0)  # 5 time constants per step
    v = [adm.step([30.0, 0.0, 0.0])[0] for _ in range(20)]
    assert all(0.0 < x <= 1.0 for x in v)
    assert v[-1] == pytest.approx(1.0, abs=1e-12)


def test_no_force_no_motion_and_decay_without_force():
    adm = Admittance(PAPER, DT)
    np.testing.assert_array_equal(adm.step(np.zeros(3)), np.zeros(3))
    for _ in range(100):
        adm.step([30.0, 0.0, 0.0])
    v_before = adm.v_adm[0]
    v_after = adm.step(np.zeros(3))[0]
    assert v_after == pytest.approx(v_before * np.exp(-30.0 * DT / 6.0))


def test_reset_returns_to_rest():
    adm = Admittance(PAPER, DT)
    adm.step([30.0, 30.0, 30.0])
    adm.reset()
    np.testing.assert_array_equal(adm.v_adm, np.zeros(3))


def test_step_returns_a_copy():
    adm = Admittance(PAPER, DT)
    v = adm.step([30.0, 0.0, 0.0])
    v[:] = 100.0
    assert adm.v_adm[0] < 1.0


@pytest.mark.parametrize("f", [np.zeros(2), np.zeros((3, 1)), [0.0, np.nan, 0.0], [np.inf, 0.0, 0.0]])
def test_bad_force_is_rejected(f):
    with pytest.raises(ValueError, match="force"):
        Admittance(PAPER, DT).step(f)


@pytest.mark.parametrize("dt", [0.0, -0.002, float("nan")])
def test_bad_dt_is_rejected(dt):
    with pytest.raises(ValueError, match="dt"):
        Admittance(PAPER, dt)
