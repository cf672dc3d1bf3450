import numpy as np
import pytest

from hexadyn import Motion, MotionError, Sinusoid


def test_sinusoid_about_neutral_with_exact_derivatives(tanaka):
    m = Motion.sinusoidal(tanaka, {"surge": Sinusoid(0.09, 0.5), "yaw": [Sinusoid(0.1, 1.0, 0.3), Sinusoid(0.02, 3.0, offset=0.05)]}, duration=2.0, sample_rate=50)
    t = np.arange(101) / 50
    assert m.pose.shape == m.pose_rate.shape == m.pose_accel.shape == (101, 6)
    np.testing.assert_allclose(m.pose[:, 0], 0.09 * np.sin(np.pi * t), atol=1e-15)
    np.testing.assert_allclose(m.pose[:, 2], 0.25)
    w1, w3 = 2 * np.pi, 6 * np.pi
    np.testing.assert_allclose(m.pose[:, 5], 0.05 + 0.1 * np.sin(w1 * t + 0.3) + 0.02 * np.sin(w3 * t), atol=1e-15)
    np.testing.assert_allclose(m.pose_rate[:, 5], 0.1 * w1 * np.cos(w1 * t + 0.3) + 0.02 * w3 * np.cos(w3 * t), atol=1e-13)
    np.testing.assert_allclose(m.pose_accel[:, 0], -0.09 * np.pi**2 * np.sin(np.pi * t), atol=1e-14)


def test_derivatives_agree_with_finite_differences_including_fade_in(tanaka):
    comps = {"x": Sinusoid(0.05, 0.7, 0.4), "roll": Sinusoid(0.2, 1.3, -1.0, offset=0.01), "heave": Sinusoid(0.01, 2.0)}
    h = 1e-5
    t = np.linspace(0.0, 3.0, 301)
    def at(tt):
        return Motion.sinusoidal(tanaka, comps, time=tt, fade_in=1.5)
    m, mp, mm = at(t + 2 * h), at(t + h), at(t - h)
    m0 = at(t)
    np.testing.assert_allclose(m0.pose_rate, (mp.pose - mm.pose) / (2 * h), atol=1e-8)
    # the smoothstep's third derivative jumps at t = 0 and at the end of the fade (t = 1.5 s),
    # where a central difference of the acceleration is only first-order accurate
    smooth = np.ones(t.size, bool)
    smooth[[0, 150]] = False
    np.testing.assert_allclose(m0.pose_accel[smooth], ((mp.pose_rate - mm.pose_rate) / (2 * h))[smooth], atol=1e-6)
    del m


def test_fade_in_starts_at_rest(tanaka):
    m = Motion.sinusoidal(tanaka, {"x": Sinusoid(0.05, 1.0, phase=np.pi / 2, offset=0.01)}, duration=2.0, sample_rate=100, fade_in=1.0)
    assert m.pose[0, 0] == pytest.approx(0.01)
    assert m.pose_rate[0, 0] == 0.0 and m.pose_accel[0, 0] == 0.0
    # after the fade the motion is the plain sinusoid
    plain = Motion.sinusoidal(tanaka, {"x": Sinusoid(0.05, 1.0, phase=np.pi / 2, offset=0.01)}, duration=2.0, sample_rate=100)
    np.testing.assert_allclose(m.pose[150:], plain.pose[150:], atol=1e-15)


def test_from_samples_quintic_exact_for_quintic_polynomials():
    t = np.linspace(0, 2, 41)
    coeffs = np.random.default_rng(3).normal(size=(6, 6))
    pose = np.stack([np.polyval(c, t) for c in coeffs], axis=1) * 0.01
    m = Motion.from_samples(t, pose)
    rate = np.stack([np.polyval(np.polyder(c), t) for c in coeffs], axis=1) * 0.01
    acc = np.stack([np.polyval(np.polyder(c, 2), t) for c in coeffs], axis=1) * 0.01
    np.testing.assert_allclose(m.pose, pose, atol=1e-14)
    np.testing.assert_allclose(m.pose_rate, rate, atol=1e-10)
    np.testing.assert_allclose(m.pose_accel, acc, atol=1e-8)


def test_from_samples_unwraps_yaw_and_smoothing_follows_trend():
    t = np.linspace(0, 1, 201)
    yaw = np.angle(np.exp(1j * (3.0 + 1.0 * t)))  # crosses +pi -> -pi
    pose = np.zeros((t.size, 6))
    pose[:, 5] = yaw
    m = Motion.from_samples(t, pose)
    np.testing.assert_allclose(m.pose_rate[:, 5], 1.0, atol=1e-8)
    noisy = pose.copy()
    noisy[:, 0] = 0.01 * np.sin(2 * np.pi * t) + np.random.default_rng(4).normal(0, 1e-5, t.size)
    s = Motion.from_samples(t, noisy, method="smoothing")
    inner = slice(20, -20)
    np.testing.assert_allclose(s.pose_rate[inner, 0], 0.02 * np.pi * np.cos(2 * np.pi * t[inner]), atol=2e-3)


def test_from_csv_converts_units(tmp_path):
    t = np.linspace(0, 1, 11)
    path = tmp_path / "poses.csv"
    lines = ["t [ms],surge_mm,y_m,z_mm,roll_deg,pitch_rad,yaw_deg"]
    lines += [f"{1000 * ti},{90 * ti},0,250,{10 * ti},0,0" for ti in t]
    path.write_text("\n".join(lines))
    m = Motion.from_csv(path)
    np.testing.assert_allclose(m.time, t, atol=1e-15)
    np.testing.assert_allclose(m.pose[:, 0], 0.09 * t, atol=1e-15)
    np.testing.assert_allclose(m.pose[:, 2], 0.25)
    np.testing.assert_allclose(m.pose_rate[:, 3], np.deg2rad(10), rtol=1e-10)


@pytest.mark.parametrize(
    "header, row, message",
    [
        ("time_s,x_m,y_m,z_m,roll_rad,pitch_rad", "0,0,0,0,0,0", r"missing column\(s\) yaw"),
        ("time_s,x_kg,y_m,z_m,roll_rad,pitch_rad,yaw_rad", "0,0,0,0,0,0,0", r"column 'x_kg': unit 'kg' is not a length"),
        ("time_s,x,y_m,z_m,roll_rad,pitch_rad,yaw_rad", "0,0,0,0,0,0,0", r"column 'x' has no unit"),
        ("time_s,x_m,y_m,z_m,roll_rad,pitch_rad,yaw_rad", "0,zero,0,0,0,0,0", r"column 'x_m', data row 1: not a finite number"),
    ],
)
def test_from_csv_errors_name_file_and_column(tmp_path, header, row, message):
    path = tmp_path / "bad.csv"
    path.write_text(header + "\n" + "\n".join([row] * 8))
    with pytest.raises(MotionError, match=message):
        Motion.from_csv(path)


def test_from_csv_missing_file(tmp_path):
    with pytest.raises(MotionError, match="no such file"):
        Motion.from_csv(tmp_path / "none.csv")


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(time=[0, 1, 1]), r"time: must be strictly increasing; sample 2"),
        (dict(pose=np.zeros((3, 5))), r"pose: expected shape \(3, 6\), got \(3, 5\)"),
        (dict(pose_rate=np.full((3, 6), np.nan)), r"pose_rate: every value must be finite"),
        (dict(time=[[0, 1, 2]]), r"time: expected shape \(N,\)"),
    ],
)
def test_motion_validation(kwargs, message):
    args = dict(time=[0, 1, 2], pose=np.zeros((3, 6)), pose_rate=np.zeros((3, 6)), pose_accel=np.zeros((3, 6)))
    args.update(kwargs)
    with pytest.raises(MotionError, match=message):
        Motion(**args)


def test_sinusoidal_errors(tanaka):
    with pytest.raises(MotionError, match="unknown axis 'spin'; valid axes: x, y, z, roll, pitch, yaw, surge"):
        Motion.sinusoidal(tanaka, {"spin": Sinusoid(1, 1)}, duration=1, sample_rate=10)
    with pytest.raises(MotionError, match="frequency: must be >= 0 Hz"):
        Sinusoid(1.0, -1.0)
    with pytest.raises(MotionError, match="give duration"):
        Motion.sinusoidal(tanaka, {"x": Sinusoid(1, 1)}, duration=1)
    with pytest.raises(MotionError, match="needs at least 6 samples"):
        Motion.from_samples([0, 1, 2], np.zeros((3, 6)))


def test_motion_slicing_and_at_rest(tanaka):
    m = Motion.at_rest(np.tile(tanaka.neutral_pose, (4, 1)))
    assert len(m) == 4 and m.n_samples == 4
    assert len(m[1:3]) == 2 and len(m[-1]) == 1
    assert not m.pose_rate.any()
