"""Streaming inverse dynamics: chunk results equal the one-shot result, memory stays flat."""

import sys
import tracemalloc

import numpy as np
import pytest

from _memory import peak_rss_of
from conftest import random_poses
from hexadyn import (
    ExternalLoad,
    ModelError,
    Motion,
    MotionError,
    SingularPoseError,
    UnreachablePoseError,
    inverse_dynamics,
    inverse_dynamics_chunks,
)

LOAD = [ExternalLoad(force=[5.0, 0.0, -20.0], point=[0.1, 0.0, 0.05])]


def _motion(hexapod, rng, n):
    return Motion(np.arange(n) * 1e-3, random_poses(rng, hexapod, n), rng.normal(size=(n, 6)), rng.normal(size=(n, 6)))


def test_chunks_cover_the_motion(tanaka, rng):
    motion = _motion(tanaka, rng, 25)
    pieces = list(motion.chunks(10))
    assert [len(p) for p in pieces] == [10, 10, 5]
    np.testing.assert_array_equal(np.concatenate([p.pose for p in pieces]), motion.pose)
    with pytest.raises(ValueError, match="size: must be >= 1, got 0"):
        motion.chunks(0)


@pytest.mark.parametrize("outputs", [None, ("leg_forces", "leg_lengths", "leg_velocities")])
def test_chunked_results_concatenate_to_the_one_shot_result_bit_for_bit(tanaka, rng, outputs):
    motion = _motion(tanaka, rng, 1000)
    whole = inverse_dynamics(tanaka, motion, loads=LOAD, outputs=outputs)
    parts = list(inverse_dynamics_chunks(tanaka, motion.chunks(137), loads=LOAD, outputs=outputs))
    assert len(parts) == 8
    names = ("leg_forces", "leg_lengths", "leg_velocities") + (("leg_force_parts",) if outputs is None else ())
    for name in names:
        axis = 1 if name == "leg_force_parts" else 0
        np.testing.assert_array_equal(np.concatenate([getattr(p, name) for p in parts], axis=axis), getattr(whole, name))


def test_errors_count_samples_from_the_start_of_the_stream(tanaka, rng):
    motion = _motion(tanaka, rng, 300)
    pose = motion.pose.copy()
    pose[250] = tanaka.neutral_pose + [0, 0, 0, 0, 0, np.pi / 2]
    singular = Motion(motion.time, pose, motion.pose_rate, motion.pose_accel)
    with pytest.raises(SingularPoseError, match=r"^sample 250 \(t = 0.25 s\): .* \[chunk 2: samples 200-299 of the stream\]") as info:
        for _ in inverse_dynamics_chunks(tanaka, singular.chunks(100)):
            pass
    assert info.value.samples == (250,)
    limited = tanaka.with_leg_limits((0.18, 0.21))
    with pytest.raises(UnreachablePoseError) as whole:
        inverse_dynamics(limited, motion)
    with pytest.raises(UnreachablePoseError) as streamed:
        list(inverse_dynamics_chunks(limited, motion.chunks(7), outputs=("leg_forces",)))
    assert streamed.value.sample == whole.value.sample
    assert str(streamed.value).startswith(str(whole.value).split(" (")[0])



def test_shifted_errors_keep_their_attributes_and_number_every_sample_from_the_start():
    from hexadyn.dynamics.stream import _shifted

    crossing = SingularPoseError("between samples 3 and 4 (t = 1 .. 1.1 s) the motion passes a singular pose",
                                 samples=(3, 4), condition=(1e9,), interval=(1.02, 1.03))
    moved = _shifted(crossing, 1000, 2, 500)
    assert str(moved) == ("between samples 1003 and 1004 (t = 1 .. 1.1 s) the motion passes a singular pose "
                          "[chunk 2: samples 1000-1499 of the stream]")
    assert moved.samples == (1003, 1004) and moved.interval == (1.02, 1.03) and moved.condition == (1e9,)
    implausible = UnreachablePoseError("motion: sample 7 (t = 2 s): implausible pose; 1 of 10 samples",
                                       sample=7, leg=2, length=9.0, limits=(0.1, 0.5))
    implausible.pose = np.arange(6.0)
    moved = _shifted(implausible, 20, 1, 10)
    assert str(moved).startswith("motion: sample 27 (t = 2 s): implausible pose; 1 of 10 samples [chunk 1: ")
    assert (moved.sample, moved.leg, moved.limits) == (27, 2, (0.1, 0.5))
    np.testing.assert_array_equal(moved.pose, np.arange(6.0))

def test_stream_arguments_are_checked(tanaka, rng):
    with pytest.raises(ModelError, match=r"loads\[0\]: has 5 rows; streamed loads must be constant"):
        inverse_dynamics_chunks(tanaka, [], loads=[ExternalLoad(force=np.zeros((5, 3)))])
    with pytest.raises(TypeError, match=r"motion_chunks\[0\]: expected a hexadyn.Motion, got ndarray"):
        list(inverse_dynamics_chunks(tanaka, [np.zeros((3, 6))]))
    motion = _motion(tanaka, rng, 10)
    with pytest.raises(MotionError, match=r"motion_chunks\[1\]: time must keep increasing across chunks"):
        list(inverse_dynamics_chunks(tanaka, [motion, motion]))


def test_a_long_stream_runs_in_flat_memory(tanaka, rng):
    """2e6 samples through the stream: numpy's peak allocation stays that of a few chunks.

    The one-shot result would need about 97 doubles per sample (1.5 GB); the limit is 40 MB.
    """
    chunk, count = 20_000, 100
    base = _motion(tanaka, rng, chunk)

    def chunks():
        for k in range(count):
            yield Motion(base.time + k * chunk * 1e-3, base.pose, base.pose_rate, base.pose_accel)

    peak_force = 0.0
    tracemalloc.start()
    try:
        for result in inverse_dynamics_chunks(tanaka, chunks(), loads=LOAD, outputs=("leg_forces",)):
            peak_force = max(peak_force, float(np.abs(result.leg_forces).max()))
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert peak < 40e6, f"peak {peak / 1e6:.0f} MB"
    one = inverse_dynamics(tanaka, base, loads=LOAD, outputs=("leg_forces",)).leg_forces
    assert peak_force == float(np.abs(one).max())


def test_a_streamed_summary_holds_a_bounded_number_of_candidates_and_answers_the_same(tanaka, monkeypatch):
    """Over many periods the refinement candidates are compacted as they come (the _KEEP best
    of each quantity); the summary is the same, bit for bit, as with every candidate kept."""
    from hexadyn import Sinusoid
    from hexadyn.dynamics import summary as summary_module
    from hexadyn.dynamics.inverse import Analysis, gravity_vector

    motion = Motion.sinusoidal(tanaka, {"x": Sinusoid(0.03, 1.3), "yaw": Sinusoid(0.1, 0.7, 0.4)},
                               duration=200.0, sample_rate=100.0)
    analysis = Analysis(tanaka, motion, (), gravity_vector(9.81), 1e6)

    def summarise():
        s = summary_module.LegSummary(analysis)
        for piece in motion.chunks(300):
            s.add(inverse_dynamics(tanaka, piece))
        held = s._candidates.size
        return s.as_dict(), held

    kept_all, held_all = summarise()
    monkeypatch.setattr(summary_module, "_COMPACT_AFTER", 200)
    compacted, held = summarise()
    # compacted: at most _KEEP per quantity (37 here), plus one chunk's
    assert held_all > 10_000 and held <= summary_module._KEEP * 37 + 300, (held_all, held)
    assert compacted == kept_all


STREAM = """
import sys
import numpy as np
import hexadyn
from hexadyn import Motion, Sinusoid

n, chunk = int(float(sys.argv[1])), 100_000
h = hexadyn.presets.tanaka2015()
parts = {"surge": Sinusoid(amplitude=0.09, frequency=0.5), "heave": Sinusoid(amplitude=0.02, frequency=1.5)}

def chunks():
    for start in range(0, n, chunk):
        m = Motion.sinusoidal(h, parts, time=np.arange(start, min(start + chunk, n)) / 1000.0)
        yield Motion(m.time, m.pose, m.pose_rate, m.pose_accel)  # its samples (no crossing scan)

count, peak = 0, 0.0
for res in hexadyn.inverse_dynamics_chunks(h, chunks(), outputs=("leg_forces",)):
    count += len(res)
    peak = max(peak, float(np.abs(res.leg_forces).max()))
assert count == n, count
print(peak)
"""


@pytest.mark.slow
def test_a_1e7_sample_stream_runs_in_the_memory_of_a_1e5_sample_one(tmp_path):
    """The API's streaming path over a generated sinusoidal motion of 1e7 samples peaks within
    60 MB of a 1e5-sample one; the motion and forces whole would need 1e7 x (19 + 6) doubles
    = 2 GB (the full result: 97 doubles, 7.8 GB)."""
    script = tmp_path / "stream.py"
    script.write_text(STREAM)
    small = peak_rss_of([sys.executable, str(script), "1e5"], tmp_path)
    large = peak_rss_of([sys.executable, str(script), "1e7"], tmp_path)
    whole = 10_000_000 * (19 + 6) * 8
    assert large - small < 60e6, f"peak RSS {small / 1e6:.0f} MB -> {large / 1e6:.0f} MB (whole: {whole / 1e6:.0f} MB)"
