"""Actuator models against hand-computed cases; signs for pushing/pulling, extending/retracting."""

import numpy as np
import pytest

from hexadyn import (
    Actuator,
    ActuatorLimits,
    ElectricActuator,
    Friction,
    HydraulicCylinder,
    ModelError,
    Motion,
    Sinusoid,
    inverse_dynamics,
)
from hexadyn.dynamics.actuation import actuator_demand

T = np.arange(4.0)
# columns: pushing & extending, pushing & retracting, pulling & extending, pulling & retracting, ...
F = np.array([[100.0, 100.0, -100.0, -100.0, 0.0, 50.0]] * 4)
V = np.array([[0.1, -0.1, 0.1, -0.1, 0.0, 0.2]] * 4)
A = np.zeros((4, 6))


def test_friction_opposes_motion_and_is_smooth():
    fr = Friction(viscous=20.0, coulomb=5.0, smoothing_speed=1e-3)
    out = actuator_demand(Actuator(friction=fr), T, F, V, A)
    np.testing.assert_allclose(out.friction[0], 20 * V[0] + 5 * np.tanh(V[0] / 1e-3))
    assert out.friction[0, 0] == pytest.approx(2.0 + 5.0)  # 20 N s/m * 0.1 m/s + Coulomb
    assert out.friction[0, 1] == pytest.approx(-7.0)
    assert out.friction[0, 4] == 0.0  # at rest: no friction, continuous
    np.testing.assert_allclose(out.force, F + out.friction)


def test_hydraulic_pressure_flow_and_power_by_hand():
    D, d, pb = 0.04, 0.02, 1e5
    cyl = HydraulicCylinder(bore=D, rod=d, back_pressure=pb)
    A_cap, A_rod = np.pi * D**2 / 4, np.pi * (D**2 - d**2) / 4
    out = actuator_demand(Actuator(hydraulic=cyl), T, F, V, A)
    p = out.pressure[0]
    assert p[0] == pytest.approx((100 + pb * A_rod) / A_cap)  # push: cap side drives
    assert p[2] == pytest.approx((100 + pb * A_cap) / A_rod)  # pull: rod side drives
    assert out.cap_side[0].tolist() == [True, True, False, False, True, True]
    q = out.flow[0]
    assert q[0] == pytest.approx(A_cap * 0.1) and q[1] == pytest.approx(A_rod * 0.1)  # into cap / rod side
    assert q[4] == 0.0
    P = out.hydraulic_power[0]
    assert P[0] == pytest.approx(p[0] * A_cap * 0.1)  # filling the driving chamber
    assert P[1] == pytest.approx(pb * A_rod * 0.1)  # overrunning: the rod side fills at back pressure
    assert P[3] == pytest.approx(p[3] * A_rod * 0.1)
    # without back pressure and rod, pressure is simply force / area
    plain = actuator_demand(Actuator(hydraulic=HydraulicCylinder(bore=D, rod=0.0)), T, F, V, A)
    np.testing.assert_allclose(plain.pressure[0], np.abs(F[0]) / A_cap)


def test_electric_torque_speed_and_power_by_hand():
    lead, G, eta = 0.01, 2.0, 0.8
    ea = ElectricActuator(lead=lead, gear_ratio=G, efficiency=eta, motor_inertia=1e-4, screw_inertia=4e-4, motor_efficiency=0.9)
    acc = np.full((4, 6), 2.0)
    out = actuator_demand(Actuator(electric=ea), T, F, V, acc)
    k = 2 * np.pi * G / lead
    j_eff = 1e-4 + 4e-4 / G**2
    np.testing.assert_allclose(out.motor_speed[0], k * V[0])
    # driving (F v > 0): torque = F lead / (2 pi G eta); back-driven: F lead eta / (2 pi G)
    assert out.motor_torque[0, 0] == pytest.approx(100 * lead / (2 * np.pi * G * eta) + j_eff * k * 2.0)
    assert out.motor_torque[0, 1] == pytest.approx(100 * lead * eta / (2 * np.pi * G) + j_eff * k * 2.0)
    mech = out.motor_torque[0] * out.motor_speed[0]
    np.testing.assert_allclose(out.mechanical_power[0], mech)
    np.testing.assert_allclose(out.electrical_power[0], np.where(mech >= 0, mech / 0.9, mech * 0.9))
    # with an ideal screw and no inertia, shaft power equals F v
    ideal = actuator_demand(Actuator(electric=ElectricActuator(lead=lead, efficiency=1.0)), T, F, V, A)
    np.testing.assert_allclose(ideal.mechanical_power, F * V, atol=1e-12)


def test_inverse_dynamics_result_carries_actuation_and_margins(tanaka):
    act = Actuator(
        friction=Friction(viscous=30.0, coulomb=1.0),
        hydraulic=HydraulicCylinder(bore=0.025, rod=0.012, back_pressure=3e5),
        limits=ActuatorLimits(force=20.0, speed=0.15, pressure=20e5, flow=2e-4),
    )
    h = tanaka.with_actuator(act)
    m = Motion.sinusoidal(h, {"surge": Sinusoid(0.09, 1.0)}, duration=1.0, sample_rate=100)
    r = inverse_dynamics(h, m)
    a = r.actuation
    np.testing.assert_allclose(a.force, r.leg_forces + a.friction)
    df = r.to_dataframe()
    assert {"actuator_force_3_N", "friction_3_N", "pressure_3_bar", "flow_3_L_per_min", "hydraulic_power_3_W"} <= set(df.columns)
    np.testing.assert_allclose(df["pressure_2_bar"], a.pressure[:, 1] * 1e-5)
    s = a.summary()
    leg2 = s["legs"][1]
    assert leg2["peak_pressure_bar"] == pytest.approx(a.pressure[:, 1].max() * 1e-5)
    assert leg2["rms_actuator_force_N"] == pytest.approx(np.sqrt((a.force[:, 1] ** 2).mean()))
    assert leg2["margins"]["force"] == pytest.approx(1 - np.abs(a.force[:, 1]).max() / 20.0)
    assert leg2["margins"]["speed"] == pytest.approx(1 - np.abs(r.leg_velocities[:, 1]).max() / 0.15)
    assert s["supply_flow_needed_L_per_min"] == pytest.approx(a.flow.sum(axis=1).max() * 6e4)
    assert ("speed" in s["over_limit"]) == (np.abs(r.leg_velocities).max() > 0.15)
    assert inverse_dynamics(tanaka, m).actuation is None


@pytest.mark.parametrize(
    "build, message",
    [
        (lambda: HydraulicCylinder(bore=0.02, rod=0.03), r"HydraulicCylinder.rod: leg 1 rod 0.03 m must be smaller than the bore 0.02 m"),
        (lambda: ElectricActuator(efficiency=1.2), r"ElectricActuator.efficiency: leg 1 is 1.2; must be <= 1.0"),
        (lambda: Friction(viscous=[1, 1, 1, -1, 1, 1]), r"Friction.viscous: leg 4 is -1.0 N s/m; must be >= 0"),
        (lambda: ActuatorLimits(force=-5), r"ActuatorLimits.force: must be a positive finite number"),
        (lambda: Actuator(hydraulic=HydraulicCylinder(), electric=ElectricActuator()), "either hydraulic or electric, not both"),
        (lambda: Actuator(friction="dry"), "Actuator.friction: expected a Friction, got str"),
    ],
)
def test_validation(build, message):
    with pytest.raises(ModelError, match=message):
        build()


def test_summary_over_chunks_equals_summary_of_the_whole(tanaka):
    from hexadyn.dynamics.actuation import ActuatorSummary

    act = Actuator(friction=Friction(viscous=10.0), electric=ElectricActuator(lead=0.004, motor_inertia=2e-5),
                   limits=ActuatorLimits(torque=0.05, motor_speed=300.0, force=15.0))
    h = tanaka.with_actuator(act)
    m = Motion.sinusoidal(h, {"yaw": Sinusoid(0.5, 1.0), "heave": Sinusoid(0.02, 2.0)}, duration=1.0, sample_rate=300)
    whole = inverse_dynamics(h, m).actuation.summary()
    acc = ActuatorSummary()
    for start in range(0, len(m), 70):
        acc.add(inverse_dynamics(h, m[start:start + 70]).actuation)
    chunked = acc.as_dict()
    assert chunked.keys() == whole.keys()
    for a, b in zip(chunked["legs"], whole["legs"]):
        assert a.keys() == b.keys()
        for k in a:
            if k != "margins":
                assert a[k] == pytest.approx(b[k], rel=1e-12)
        assert a["margins"] == pytest.approx(b["margins"], rel=1e-12)
    assert whole["peak_total_electrical_power_W"] == pytest.approx(chunked["peak_total_electrical_power_W"])
