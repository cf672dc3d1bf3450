"""Per-sample tables written chunk by chunk, as CSV or Parquet, atomically.

A long run hands its table over one chunk of rows at a time (a pandas DataFrame whose column
names carry their units, as :meth:`~hexadyn.InverseDynamicsResult.to_dataframe` gives), so
memory stays that of one chunk however many samples there are.  The file appears only when
the whole table is written: :func:`table_file` writes to a temporary file beside ``path``
and renames it onto ``path`` at the end, and removes it if anything fails on the way.

Parquet (the ``parquet`` extra, pyarrow) gathers chunks into row groups of at least
:data:`ROW_GROUP_ROWS` rows, written through :class:`pyarrow.parquet.ParquetWriter` (which
keeps each row group's metadata, about 50 kB for the 63 columns of a run, in memory until the
file is closed: row groups of 25,000 rows would cost 200 MB over 1e8 samples; of 100,000
rows, 50 MB, plus 50 MB of gathered rows); its columns and their order are those of the CSV file,
``float64`` for numbers and ``bool`` for flags, so both read back to the same DataFrame
(:func:`pandas.read_parquet`, :func:`pandas.read_csv`) up to CSV's 17 significant digits.
"""

from __future__ import annotations

from contextlib import contextmanager
from os import PathLike
from pathlib import Path

from .._files import atomic_path
from ..errors import ArgumentError, optional_import

__all__ = ["TABLE_FORMATS", "table_file", "require_format"]

#: The table formats, by file extension.
TABLE_FORMATS = ("csv", "parquet")
#: Rows a Parquet row group gathers before it is written (see the module notes).
ROW_GROUP_ROWS = 100_000


def require_format(fmt: str, feature: str = "Parquet output") -> None:
    """Check that format ``fmt`` can be written here: for ``"parquet"``, that pyarrow is installed.

    Raises
    ------
    ArgumentError
        ``fmt`` is not one of :data:`TABLE_FORMATS`.
    MissingExtraError
        ``fmt`` is ``"parquet"`` and pyarrow is missing: one line, ``pip install "hexadyn[parquet]"``.
    """
    if fmt not in TABLE_FORMATS:
        raise ArgumentError(f"fmt: expected one of {', '.join(TABLE_FORMATS)}, got {fmt!r}")
    if fmt == "parquet":
        optional_import("pyarrow.parquet", feature)


@contextmanager
def table_file(path: str | PathLike, fmt: str):
    """Open a table file for writing chunk by chunk; yield its ``write(frame)`` function.

    Parameters
    ----------
    path : path
        The file to write (its extension is not checked).
    fmt : {"csv", "parquet"}
        CSV: a header row, then every chunk's rows, floats with 17 significant digits (they
        read back bit for bit).  Parquet: chunks gathered into row groups of at least
        :data:`ROW_GROUP_ROWS` rows (the last one: what is left).

    Yields
    ------
    callable
        ``write(frame)``: append the rows of a pandas DataFrame; every chunk must have the
        first chunk's columns, in the same order (an :class:`~hexadyn.errors.ArgumentError`
        naming the file otherwise).  An empty table (no chunk) is a file with no rows.
    """
    require_format(fmt)
    target = Path(path)
    with atomic_path(target) as tmp:
        sink = _CsvSink(tmp, target) if fmt == "csv" else _ParquetSink(tmp, target)
        try:
            yield sink.write
        finally:
            sink.close()


class _Sink:
    """What both formats share: the column check."""

    def __init__(self, target: Path):
        self.target = target
        self.columns: list[str] | None = None

    def _check(self, frame) -> bool:
        """True for the first chunk; raise if a later chunk's columns differ."""
        columns = [str(c) for c in frame.columns]
        if self.columns is None:
            self.columns = columns
            return True
        if columns != self.columns:
            extra = sorted(set(columns) - set(self.columns))
            lost = sorted(set(self.columns) - set(columns))
            raise ArgumentError(f"{self.target}: a chunk's columns differ from the first chunk's "
                                f"(new: {extra or 'none'}, missing: {lost or 'none, other order'})")
        return False


class _CsvSink(_Sink):
    def __init__(self, tmp: Path, target: Path):
        super().__init__(target)
        self.fh = open(tmp, "w", newline="", encoding="utf-8")

    def write(self, frame) -> None:
        first = self._check(frame)
        frame.to_csv(self.fh, index=False, header=first, float_format="%.17g")

    def close(self) -> None:
        self.fh.close()


class _ParquetSink(_Sink):
    def __init__(self, tmp: Path, target: Path):
        super().__init__(target)
        self.pa = optional_import("pyarrow", "Parquet output")
        self.pq = optional_import("pyarrow.parquet", "Parquet output")
        self.tmp = tmp
        self.writer = None
        self.gathered: list = []
        self.rows = 0

    def write(self, frame) -> None:
        first = self._check(frame)
        if first:
            table = self.pa.Table.from_pandas(frame, preserve_index=False)
            # no dictionary encoding: measured floats do not repeat, and trying costs 7x the write time
            self.writer = self.pq.ParquetWriter(self.tmp, table.schema, use_dictionary=False)
        else:
            table = self.pa.Table.from_pandas(frame, schema=self.writer.schema, preserve_index=False)
        self.gathered.append(table)
        self.rows += table.num_rows
        if self.rows >= ROW_GROUP_ROWS:
            self._flush()

    def _flush(self) -> None:
        """Write the gathered chunks as one row group."""
        if self.gathered:
            table = self.pa.concat_tables(self.gathered)
            self.writer.write_table(table, row_group_size=max(table.num_rows, 1))
            self.gathered, self.rows = [], 0

    def close(self) -> None:
        if self.writer is not None:
            self._flush()
            self.writer.close()
        else:  # no chunk: a valid file with no columns and no rows
            self.pq.write_table(self.pa.table({}), self.tmp)
