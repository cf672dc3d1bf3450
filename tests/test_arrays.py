"""The boundary helpers (hexadyn._arrays) and the error family (hexadyn.errors)."""

import numpy as np
import pytest

from hexadyn import _arrays
from hexadyn._arrays import (
    as_array,
    as_batch,
    as_bool,
    as_choice,
    as_float,
    as_instance,
    as_int,
    check_memory,
    format_bytes,
    parse_bytes,
    per_leg,
    sample_count,
)
from hexadyn.errors import (
    ArgumentError,
    ArgumentTypeError,
    HexadynError,
    MemoryBudgetError,
    ModelError,
    ModelTypeError,
    MotionError,
    ShapeError,
    SingularPoseError,
    UnreachablePoseError,
    type_error_for,
)


def test_every_error_class_is_a_value_or_type_error():
    import hexadyn.errors as errors

    for name in errors.__all__:
        cls = getattr(errors, name)
        if isinstance(cls, type) and issubclass(cls, Warning):
            assert not issubclass(cls, HexadynError), name  # a warning, not an error
        elif isinstance(cls, type) and cls is errors.MissingExtraError:
            # not a bad value or type: an optional package is missing
            assert issubclass(cls, (HexadynError, ImportError)), name
        elif isinstance(cls, type) and cls is not HexadynError:
            assert issubclass(cls, HexadynError), name
            assert issubclass(cls, (ValueError, TypeError)), name


def test_singular_pose_error_is_caught_by_except_value_error():
    with pytest.raises(ValueError):
        raise SingularPoseError("singular", samples=[3], condition=[1e17])
    assert issubclass(SingularPoseError, ArithmeticError)
    assert issubclass(UnreachablePoseError, ValueError)


def test_type_error_variants_stay_in_their_family():
    assert issubclass(type_error_for(ModelError), ModelError)
    assert issubclass(type_error_for(ModelError), TypeError)
    assert issubclass(type_error_for(MotionError), MotionError)
    assert type_error_for(ArgumentError) is ArgumentTypeError
    assert type_error_for(ModelTypeError) is ModelTypeError


@pytest.mark.parametrize("value, kind, text", [
    (10**400, ValueError, "too large for a float"),
    ([1.0, 10**400, 2.0], ValueError, "too large for a float"),
    ([1j, 2.0, 3.0], TypeError, "complex"),
    (np.array([1.0, 2.0, 3.0]) + 0j, TypeError, "complex"),
    ("90 mm", TypeError, "got '90 mm'"),
    (["1", "2", "3"], TypeError, "strings"),
    (None, TypeError, "None"),
    ([1.0, None, 2.0], TypeError, "None"),
    ({"x": 1}, TypeError, "dict"),
    ([True, False, True], TypeError, "booleans"),
    ([[1.0, 2.0], [3.0]], ValueError, "not a regular array"),
    ([1.0, 2.0], ValueError, r"expected shape \(3,\), got \(2,\)"),
    ([1.0, np.nan, 2.0], ValueError, r"com\[1\] is nan"),
    ([1.0, np.inf, 2.0], ValueError, "finite"),
])
def test_as_array_refuses_what_is_not_real_numbers_and_names_the_argument(value, kind, text):
    with pytest.raises(ShapeError, match=text) as info:
        as_array(value, (3,), "com")
    assert isinstance(info.value, kind)
    assert str(info.value).startswith("com: ")


def test_as_array_accepts_numbers_and_copies():
    src = np.arange(3)
    out = as_array(src, (3,), "com")
    assert out.dtype == np.float64 and out.flags.c_contiguous and out is not src
    assert as_array([[1, 2], [3, 4]], (None, 2), "q").shape == (2, 2)
    with pytest.raises(ShapeError, match="N >= 1"):
        as_array(np.empty((0, 2)), (None, 2), "q")


def test_as_array_range_and_error_family():
    with pytest.raises(ModelError, match=r"size: every value must be > 0 m; size\[1\] is -2.0"):
        as_array([1.0, -2.0, 3.0], (3,), "size", dim="length", gt=0, error=ModelError)
    with pytest.raises(ModelTypeError):
        as_array("x", (3,), "size", error=ModelError)


def test_as_array_converts_quantities_of_the_declared_dimension():
    pint = pytest.importorskip("pint")
    from hexadyn.units import _registry

    Q = _registry().Quantity
    np.testing.assert_allclose(as_array(Q([30, 0, 80], "mm"), (3,), "com", dim="length"), [0.03, 0.0, 0.08])
    with pytest.raises(ShapeError, match="com: .*not a length"):
        as_array(Q([30, 0, 80], "kg"), (3,), "com", dim="length")
    with pytest.raises(TypeError, match="com: got a quantity in millimeter; this argument takes plain numbers"):
        as_array(Q([30, 0, 80], "mm"), (3,), "com")  # never strip a unit silently
    assert pint is not None


def test_as_batch_single_and_many():
    batch, single = as_batch([0.0] * 6, (6,), "pose")
    assert single and batch.shape == (1, 6)
    batch, single = as_batch(np.zeros((4, 6)), (6,), "pose")
    assert not single and batch.shape == (4, 6)
    with pytest.raises(ShapeError, match=r"pose: expected shape \(6,\) or \(N, 6\)"):
        as_batch(np.zeros((4, 5)), (6,), "pose")
    with pytest.raises(TypeError, match="pose: .*complex"):
        as_batch(np.zeros((4, 6)) * 1j, (6,), "pose")


def test_scalars():
    assert as_float(3, "tol", gt=0) == 3.0
    assert as_float(np.float32(2.5), "tol") == 2.5
    with pytest.raises(ArgumentError, match="max_condition: must be > 1, got 0.0"):
        as_float(0, "max_condition", gt=1)
    with pytest.raises(ArgumentError, match="too large"):
        as_float(10**400, "duration")
    with pytest.raises(ArgumentError, match="finite"):
        as_float(float("inf"), "duration")
    assert as_float(float("inf"), "limit", allow_inf=True) == float("inf")
    with pytest.raises(ArgumentTypeError, match=r"tol: expected a number, got '1e-9'"):
        as_float("1e-9", "tol")
    with pytest.raises(ArgumentTypeError, match="tol: expected a number"):
        as_float([1.0, 2.0], "tol")
    with pytest.raises(ArgumentTypeError, match="tol: expected a number"):
        as_float(1 + 2j, "tol")
    assert as_int(5.0, "max_iter") == 5
    with pytest.raises(ArgumentError, match="max_iter: must be <= "):
        as_int(10**400, "max_iter")
    with pytest.raises(ArgumentError, match="max_iter: must be >= 1, got 0"):
        as_int(0, "max_iter", ge=1)
    with pytest.raises(ArgumentError, match="expected an integer, got 2.5"):
        as_int(2.5, "max_iter")
    for bad in (True, None, "3", 1j):
        with pytest.raises(ArgumentTypeError, match="max_iter"):
            as_int(bad, "max_iter")
    assert as_bool(np.True_, "sequential") is True
    with pytest.raises(ArgumentTypeError, match="sequential: expected True or False, got 'yes'"):
        as_bool("yes", "sequential")
    assert as_choice("nan", "on_singular", ("raise", "nan")) == "nan"
    with pytest.raises(ArgumentError, match="on_singular: expected 'raise' or 'nan', got 'x'"):
        as_choice("x", "on_singular", ("raise", "nan"))
    with pytest.raises(ArgumentError, match="method: expected one of 'a', 'b', 'c', got 3"):
        as_choice(3, "method", ("a", "b", "c"))
    with pytest.raises(ArgumentError, match="frame: expected 'base' or 'platform', got an array"):
        as_choice(np.array([]), "frame", ("base", "platform"))
    with pytest.raises(ArgumentTypeError, match="hexapod: expected a Hexapod, got None"):
        class Hexapod:
            pass
        as_instance(None, "hexapod", Hexapod)


def test_per_leg_names_owner_and_leg():
    assert per_leg("LegModel", "mass", 2.0, "kg").shape == (6,)
    with pytest.raises(ModelError, match=r"LegModel.mass: leg 3 is -1.0 kg; must be >= 0"):
        per_leg("LegModel", "mass", [1, 1, -1, 1, 1, 1], "kg", nonneg=True)
    with pytest.raises(ModelTypeError, match="LegModel.mass"):
        per_leg("LegModel", "mass", 1j, "kg")


def test_memory_budget_is_settable_and_refuses_up_front(monkeypatch):
    monkeypatch.delenv(_arrays.BUDGET_VARIABLE, raising=False)
    assert _arrays.memory_budget() == int(_arrays.DEFAULT_BUDGET_FRACTION * _arrays.machine_memory())
    monkeypatch.setenv(_arrays.BUDGET_VARIABLE, "1 MiB")
    assert _arrays.memory_budget() == 2**20
    with pytest.raises(MemoryBudgetError, match=r"would need about 2 MiB, more than the memory budget of 1 MiB "
                                                 r"\(HEXADYN_MEMORY_BUDGET=1 MiB\); try less") as info:
        check_memory(2 * 2**20, "the request", "try less")
    assert info.value.needed == 2 * 2**20 and info.value.budget == 2**20
    with _arrays.budget("10 GiB"):
        check_memory(2 * 2**20, "the request")
        assert _arrays.memory_budget() == 10 * 2**30
    assert _arrays.memory_budget() == 2**20
    monkeypatch.setenv(_arrays.BUDGET_VARIABLE, "a lot")
    with pytest.raises(ArgumentError, match="HEXADYN_MEMORY_BUDGET: expected a size"):
        _arrays.memory_budget()


def test_parse_and_format_bytes():
    assert parse_bytes("4 GiB") == 4 * 2**30
    assert parse_bytes("500MB") == 500 * 10**6
    assert parse_bytes("2e9") == 2 * 10**9
    assert parse_bytes("50%") == _arrays.machine_memory() // 2
    for bad in ("-1 GiB", "0", "x", "4 parsecs"):
        with pytest.raises(ArgumentError):
            parse_bytes(bad)
    assert format_bytes(74.5 * 2**30) == "74.5 GiB"
    assert format_bytes(100) == "100 B"


def test_sample_count_checks_before_allocating():
    assert sample_count(2.0, 100.0) == 201
    with _arrays.budget("1 GiB"):
        with pytest.raises(MemoryBudgetError, match=r"1e\+10 samples \(duration = 100000 s, sample_rate = 100000 Hz\)"
                                                     r" would need about 74.5 GiB"):
            sample_count(1e5, 1e5, bytes_per_sample=8)
    with pytest.raises(ArgumentError, match="too many samples"):
        sample_count(1e300, 100.0)
    with pytest.raises(ArgumentError, match="T: must be > 0 s"):
        sample_count(0.0, 100.0, names=("T", "rate"))
    with pytest.raises(ArgumentError, match="rate: must be a finite number in Hz"):
        sample_count(1.0, float("nan"), names=("T", "rate"))


def test_names():
    from hexadyn._arrays import as_names

    assert as_names("pose", "outputs", ("pose", "twist")) == ("pose",)
    assert as_names(["twist", "pose"], "outputs", ("pose", "twist")) == ("twist", "pose")
    assert as_names(("X", "yaw"), "axes", ("x", "yaw"), fold_case=True) == ("x", "yaw")
    for bad, kind in ((None, TypeError), (3, TypeError), ({"pose": 1}, TypeError), ([1], TypeError),
                      ([], ValueError), (["force"], ValueError), (["pose", "pose"], ValueError)):
        with pytest.raises(kind, match="outputs: ") as info:
            as_names(bad, "outputs", ("pose", "twist"))
        assert isinstance(info.value, HexadynError)


def test_loads_are_a_sequence_of_external_loads():
    from hexadyn import ExternalLoad
    from hexadyn.errors import ModelError
    from hexadyn.model.loads import as_loads

    load = ExternalLoad(force=[0.0, 0.0, -1.0])
    assert as_loads([load]) == (load,) and as_loads(()) == ()
    with pytest.raises(TypeError, match=r"loads: .*wrap a single load in a list"):
        as_loads(load)
    with pytest.raises(ModelError, match=r"loads\[1\]: expected an ExternalLoad, got None"):
        as_loads([load, None])
    with pytest.raises(TypeError, match="loads: expected a tuple or a list, got None"):
        as_loads(None)
