"""The pandas-free CSV writer writes pandas' bytes (hexadyn._files.write_columns_csv)."""

from __future__ import annotations

import numpy as np
import pandas as pd

from hexadyn._files import write_columns_csv, write_dataframe


def test_columns_csv_is_pandas_csv_byte_for_byte(tmp_path, rng):
    n = 300
    x = rng.normal(size=n) * 10.0 ** rng.integers(-300, 300, n)
    x[:6] = [np.nan, np.inf, -np.inf, -0.0, 0.0, 5e-324]
    cols = {"time_s": np.arange(n) / 7.0, "force_1_N": x, "singular": rng.random(n) < 0.3,
            "count": np.arange(n), "a b (m)": rng.normal(size=n)}
    write_columns_csv(cols, tmp_path / "ours.csv")
    write_dataframe(pd.DataFrame(cols), tmp_path / "pandas.csv")
    assert (tmp_path / "ours.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()
    back = pd.read_csv(tmp_path / "ours.csv")
    np.testing.assert_array_equal(back["force_1_N"].to_numpy(), x)  # 17 digits: bit for bit, NaN included


def test_inverse_dynamics_csv_without_pandas_is_the_dataframe_csv(tmp_path, tanaka):
    from hexadyn import Motion, Sinusoid, inverse_dynamics

    res = inverse_dynamics(tanaka, Motion.sinusoidal(tanaka, {"yaw": Sinusoid(0.5, 1.0)}, duration=1.0,
                                                     sample_rate=50))
    res.to_csv(tmp_path / "ours.csv")
    write_dataframe(res.to_dataframe(), tmp_path / "pandas.csv")
    assert (tmp_path / "ours.csv").read_bytes() == (tmp_path / "pandas.csv").read_bytes()
