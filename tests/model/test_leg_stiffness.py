"""Leg stiffness and damping: strut, oil column (closed form), series combination, validation."""

import numpy as np
import pytest

from hexadyn import Actuator, ActuatorLimits, HydraulicCylinder, ModelError


def test_oil_column_mid_stroke_closed_form():
    # D = 50 mm, d = 25 mm, beta = 1.4 GPa, stroke 200 mm, no dead volume, piston at mid-stroke:
    # both chambers hold A * 0.1 m, so k = beta (A_cap + A_rod) / 0.1 m
    cyl = HydraulicCylinder(bore=0.05, rod=0.025, bulk_modulus=1.4e9, stroke=0.2)
    A_cap = np.pi * 0.05**2 / 4  # 1.963495e-3 m^2
    A_rod = np.pi * (0.05**2 - 0.025**2) / 4  # 1.472622e-3 m^2
    k = cyl.stiffness(0.1)
    assert k.shape == (6,)
    np.testing.assert_allclose(k, 1.4e9 * (A_cap + A_rod) / 0.1, rtol=1e-14)
    assert k[0] == pytest.approx(4.81056e7, rel=1e-5)  # by hand: 1.4e10 * 3.436117e-3 / 0.1
    # the oil-column frequency of a 100 kg mass on it, f = sqrt(k / m) / (2 pi)
    assert np.sqrt(k[0] / 100.0) / (2 * np.pi) == pytest.approx(110.387, abs=0.001)


def test_oil_column_minimum_and_dead_volume():
    beta, s = 1.0e9, 0.3
    cyl = HydraulicCylinder(bore=0.04, rod=0.02, bulk_modulus=beta, stroke=s)
    A_c, A_r = cyl.cap_area[0], cyl.rod_area[0]
    x = np.linspace(0.01, 0.29, 2801)
    k = cyl.stiffness(np.tile(x[:, None], (1, 6)))[:, 0]
    # k = beta (A_c / x + A_r / (s - x)) is least at x* = s sqrt(A_c) / (sqrt(A_c) + sqrt(A_r))
    x_star = s * np.sqrt(A_c) / (np.sqrt(A_c) + np.sqrt(A_r))
    assert x[np.argmin(k)] == pytest.approx(x_star, abs=1e-4)
    assert k.min() == pytest.approx(beta * (np.sqrt(A_c) + np.sqrt(A_r)) ** 2 / s, rel=1e-6)
    # dead volumes per chamber soften it: V_cap = V0c + A_c x, V_rod = V0r + A_r (s - x)
    soft = HydraulicCylinder(bore=0.04, rod=0.02, bulk_modulus=beta, stroke=s, dead_volume=(1e-4, 2e-4))
    kk = soft.stiffness(0.1)[0]
    assert kk == pytest.approx(beta * (A_c**2 / (1e-4 + A_c * 0.1) + A_r**2 / (2e-4 + A_r * 0.2)), rel=1e-14)
    assert soft.dead_volume.shape == (6, 2)
    # the ends of the stroke need a dead volume
    with pytest.raises(ModelError, match="dead_volume"):
        cyl.stiffness(0.0)
    assert np.all(np.isfinite(soft.stiffness(0.0)))
    with pytest.raises(ValueError, match="position: leg 1"):
        cyl.stiffness(0.31)


def test_series_compliance_and_leg_limits():
    cyl = HydraulicCylinder(bore=0.05, rod=0.025, bulk_modulus=1.4e9, dead_volume=5e-5)
    limits = (0.4, 0.6)  # fully retracted at 0.4 m, stroke 0.2 m
    L = np.full(6, 0.47)
    k_oil = cyl.stiffness(0.07, stroke=0.2)
    act = Actuator(hydraulic=cyl, stiffness=2e7)
    np.testing.assert_allclose(act.leg_stiffness(L, limits), 1.0 / (1.0 / 2e7 + 1.0 / k_oil), rtol=1e-14)
    # oil only; the actuator's own stroke limits take precedence over the hexapod's limits
    only_oil = Actuator(hydraulic=cyl, limits=ActuatorLimits(stroke=limits))
    np.testing.assert_allclose(only_oil.leg_stiffness(L, leg_limits=(0.1, 2.0)), k_oil, rtol=1e-14)
    with pytest.raises(ModelError, match="leg_limits"):
        Actuator(hydraulic=cyl).leg_stiffness(L)
    # strut only, per leg; a batch of lengths
    ks = np.arange(1.0, 7.0) * 1e6
    np.testing.assert_allclose(Actuator(stiffness=ks).leg_stiffness(np.ones((3, 6))), np.tile(ks, (3, 1)))
    # nothing compliant: force-source legs
    assert not Actuator().compliant
    np.testing.assert_array_equal(Actuator().leg_stiffness(L), np.zeros(6))
    np.testing.assert_array_equal(Actuator(damping=[1, 2, 3, 4, 5, 6]).leg_damping, np.arange(1.0, 7.0))


def test_validation_names_the_field():
    with pytest.raises(ModelError, match=r"Actuator.stiffness: leg 3 .* must be > 0"):
        Actuator(stiffness=[1, 1, 0, 1, 1, 1])
    with pytest.raises(ModelError, match=r"Actuator.damping: leg 1 .* must be >= 0"):
        Actuator(damping=-1.0)
    with pytest.raises(ModelError, match="Actuator.stiffness: expected one value or one per leg"):
        Actuator(stiffness=[1.0, 2.0])
    with pytest.raises(ModelError, match="HydraulicCylinder.bulk_modulus: leg 1"):
        HydraulicCylinder(bulk_modulus=0.0)
    with pytest.raises(ModelError, match="HydraulicCylinder.dead_volume: leg 2 rod side"):
        HydraulicCylinder(dead_volume=[[0, 0], [0, -1], [0, 0], [0, 0], [0, 0], [0, 0]])
    with pytest.raises(ModelError, match="HydraulicCylinder.dead_volume: expected"):
        HydraulicCylinder(dead_volume=[1, 2, 3])
    with pytest.raises(ModelError, match="HydraulicCylinder.bulk_modulus: needed"):
        HydraulicCylinder(stroke=0.1).stiffness(0.05)
    with pytest.raises(ModelError, match="HydraulicCylinder.stroke: needed"):
        HydraulicCylinder(bulk_modulus=1e9).stiffness(0.05)
    # equality compares the arrays
    assert Actuator(stiffness=1e6, damping=10.0) == Actuator(stiffness=1e6, damping=10.0)
    assert Actuator(stiffness=1e6) != Actuator(stiffness=2e6)
    assert Actuator(stiffness=1e6) != Actuator()
    assert HydraulicCylinder(bulk_modulus=1e9) == HydraulicCylinder(bulk_modulus=1e9)


def test_piston_outside_a_short_stroke_names_the_field():
    cyl = HydraulicCylinder(bulk_modulus=1e9, dead_volume=1e-5, stroke=0.05)
    with pytest.raises(ModelError, match="Actuator.hydraulic.stroke: .*leg 1 piston position 0.07"):
        Actuator(hydraulic=cyl).leg_stiffness(np.full(6, 0.47), (0.4, 0.6))
