"""The ``hexadyn`` command-line tool: a thin layer over the library.

:func:`main` is the console-script entry.  Every error hexadyn raises on purpose
(:class:`~hexadyn.errors.HexadynError`, including :class:`~hexadyn.io.config.ConfigError`) and
every operating-system error becomes one line on stderr, ``hexadyn: error: ...``, and exit
status 2; ``--debug`` shows the traceback instead.  Ctrl-C prints one line and exits 130; a
closed output pipe (``hexadyn check ... | head -1``) ends quietly with status 141 (128 +
SIGPIPE), as Unix tools do.  Commands live in :mod:`hexadyn.cli.commands`.
"""

from __future__ import annotations

import os
import signal
import sys
import threading
from contextlib import contextmanager

__all__ = ["main", "EXIT_USAGE", "EXIT_INTERRUPTED", "EXIT_TERMINATED", "EXIT_PIPE"]

#: Exit status of every bad input (as click uses for usage errors).
EXIT_USAGE = 2
#: Exit status after Ctrl-C (128 + SIGINT); after SIGTERM (``kill``, ``timeout``) it is 128 + 15.
EXIT_INTERRUPTED = 130
EXIT_TERMINATED = 128 + 15
#: Exit status when stdout is a pipe whose reader has gone (128 + SIGPIPE).
EXIT_PIPE = 128 + 13
INTERRUPTED = "hexadyn: interrupted; no output was left behind"


class _Interrupted(BaseException):
    """Ctrl-C or SIGTERM, raised by our signal handler.  Not a KeyboardInterrupt, so that
    typer does not turn it into a silent exit status; a BaseException, so that every
    ``finally`` and every clean-up of temporary outputs still runs.  ``status`` is the exit
    status (128 + the signal)."""

    def __init__(self, status: int = EXIT_INTERRUPTED):
        super().__init__(status)
        self.status = status


@contextmanager
def _interrupts():
    """While the command runs, Ctrl-C and SIGTERM raise :class:`_Interrupted` (main thread only)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    from . import outputs

    outputs._PUBLISHED[0] = False

    def handler(signum, frame):
        if outputs.published():  # the output is in place: finish (only its last line is left)
            return
        raise _Interrupted(EXIT_INTERRUPTED if signum == signal.SIGINT else EXIT_TERMINATED)

    previous = {sig: signal.signal(sig, handler) for sig in (signal.SIGINT, signal.SIGTERM)}
    try:
        yield
    finally:
        for sig, old in previous.items():
            signal.signal(sig, old)


@contextmanager
def _warnings_as_lines():
    """hexadyn's own warnings (:class:`~hexadyn.SamplingWarning`) as one ``hexadyn: warning:``
    line each on stderr, once per message, whatever the caller's warning filters; other
    warnings as Python shows them."""
    import warnings

    from ..errors import SamplingWarning

    with warnings.catch_warnings():
        warnings.simplefilter("once", SamplingWarning)
        shown = warnings.showwarning

        def show(message, category, filename, lineno, file=None, line=None):
            if issubclass(category, SamplingWarning):
                print(f"hexadyn: warning: {_one_line(message)}", file=sys.stderr)
            else:
                shown(message, category, filename, lineno, file, line)

        warnings.showwarning = show
        yield


def _pipe_closed() -> bool:
    """True if click/typer met a closed stdout pipe (they then wrap the streams so)."""
    return type(sys.stdout).__name__ == "PacifyFlushWrapper"


def _exit_quietly_on_closed_pipe():
    """Leave with the conventional status; point stdout at /dev/null so the final flush is silent."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.__stdout__.fileno())
    except (OSError, AttributeError, ValueError):
        pass
    sys.exit(EXIT_PIPE)


def _one_line(text: str) -> str:
    return " ".join(str(text).split())


def _describe_os_error(exc: OSError) -> str:
    if exc.filename is not None:
        return f"{exc.filename}: {exc.strerror or exc}"
    return str(exc)


def _click_exceptions():
    """Click's exception classes.

    Recent typer vendors its own copy of click (``typer._click``) and does not install click;
    older typer depends on click itself. Take whichever copies are importable.
    """
    import importlib

    import typer

    errors, aborts = [], []
    for name in ("typer._click", "click"):
        try:
            module = importlib.import_module(name)
        except ImportError:
            continue
        errors.append(module.exceptions.ClickException)
        if hasattr(module.exceptions, "Abort"):
            aborts.append(module.exceptions.Abort)
    if isinstance(getattr(typer, "Abort", None), type):
        aborts.append(typer.Abort)
    return tuple(errors), tuple(aborts)


def _file_backend() -> None:
    """Draw with matplotlib's non-interactive Agg backend: the commands only save files.

    Only where the user set no backend (``MPLBACKEND``) and matplotlib is not yet imported;
    the library itself never picks a backend.
    """
    if "MPLBACKEND" not in os.environ and "matplotlib" not in sys.modules:
        os.environ["MPLBACKEND"] = "Agg"


def _whole_short_help(command) -> None:
    """Give every subcommand its whole first paragraph as the line ``--help`` lists.

    Click cuts a command's description in the list to the terminal width ("..."); a
    ``short_help`` set explicitly is wrapped instead of cut.
    """
    for sub in getattr(command, "commands", {}).values():
        if not sub.short_help and sub.help:
            sub.short_help = _one_line(sub.help.strip().split("\n\n")[0])
        _whole_short_help(sub)


def _exit_if_missing_extra(exc: ModuleNotFoundError, what: str) -> None:
    """Exit with one line naming the extra to install, if ``exc`` is an optional package's."""
    from ..errors import EXTRAS, missing_extra_message, package_missing

    name = (exc.name or "").split(".")[0]
    if name in EXTRAS and package_missing(name):  # the package itself, not a module inside it
        extra = "cli" if EXTRAS[name] in ("data", "plot") else None  # [cli] brings both
        print(f"hexadyn: error: {missing_extra_message(name, what, extra)}", file=sys.stderr)
        sys.exit(EXIT_USAGE)


def _exit_internal(exc: Exception) -> None:
    print(f"hexadyn: internal error: {type(exc).__name__}: {_one_line(exc)} "
          "(rerun with --debug for the traceback, and please report it)", file=sys.stderr)
    sys.exit(1)


def main(argv: list[str] | None = None) -> None:
    """Run the command line ``argv`` (default ``sys.argv[1:]``) and exit with its status."""
    _file_backend()
    with _interrupts(), _warnings_as_lines():
        try:
            _main(argv)
        except _Interrupted as exc:
            print(INTERRUPTED, file=sys.stderr)
            sys.exit(exc.status)
        except KeyboardInterrupt:  # Ctrl-C outside our handler (another thread's, say)
            print(INTERRUPTED, file=sys.stderr)
            sys.exit(EXIT_INTERRUPTED)
        except BrokenPipeError:
            _exit_quietly_on_closed_pipe()
        except SystemExit:
            if _pipe_closed():
                _exit_quietly_on_closed_pipe()
            raise


def _main(argv: list[str] | None) -> None:
    from ..errors import HexadynError

    try:
        from . import design_commands, modes_commands, report_commands, simulate_commands  # noqa: F401 (register
        from .commands import app

        import typer
    except ModuleNotFoundError as exc:
        _exit_if_missing_extra(exc, "the command line")
        raise

    click_errors, aborts = _click_exceptions()
    args = list(sys.argv[1:] if argv is None else argv)
    debug = "--debug" in args
    command = typer.main.get_command(app)
    _whole_short_help(command)
    try:
        rc = command.main(args=args, prog_name="hexadyn", standalone_mode=False)
    except click_errors as exc:
        if debug:
            raise
        ctx = getattr(exc, "ctx", None)
        if type(exc).__name__ == "NoArgsIsHelpError" and ctx is not None:
            print(ctx.get_help())
            sys.exit(0)
        hint = f" (see '{ctx.command_path} --help')" if ctx is not None else ""
        print(f"hexadyn: error: {_one_line(exc.format_message())}{hint}", file=sys.stderr)
        sys.exit(exc.exit_code)
    except aborts:
        print("hexadyn: aborted", file=sys.stderr)
        sys.exit(EXIT_INTERRUPTED)
    except HexadynError as exc:
        if debug:
            raise
        print(f"hexadyn: error: {_one_line(exc)}", file=sys.stderr)
        sys.exit(EXIT_USAGE)
    except BrokenPipeError:
        raise
    except OSError as exc:
        if debug:
            raise
        print(f"hexadyn: error: {_one_line(_describe_os_error(exc))}", file=sys.stderr)
        sys.exit(EXIT_USAGE)
    except ModuleNotFoundError as exc:
        if debug:
            raise
        words = [a for a in args if not a.startswith("-")]
        _exit_if_missing_extra(exc, f"hexadyn {words[0]}" if words else "hexadyn")
        _exit_internal(exc)
    except MemoryError as exc:
        if debug:
            raise
        print(f"hexadyn: error: out of memory ({_one_line(exc) or 'MemoryError'}); lower the sample rate or the "
              "duration, or lower HEXADYN_MEMORY_BUDGET so that such requests are refused up front", file=sys.stderr)
        sys.exit(EXIT_USAGE)
    except Exception as exc:  # a bug: still one line, but say how to get the traceback
        if debug:
            raise
        _exit_internal(exc)
    sys.exit(rc if isinstance(rc, int) else 0)
