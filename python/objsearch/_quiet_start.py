"""Ctrl-C while the package is still loading (its C++ core takes tens of
milliseconds): the command line exits with one line and 130, as it does
later; anyone else gets KeyboardInterrupt once the import is done. Imported
first by __init__ (a signal before that is the interpreter's own start);
finish() is called at the end of __init__, or by the command line's main()
once its own modules are in."""
import _signal  # type: ignore[import-not-found]  # the C module (no stub): `signal` and `threading` take milliseconds to import
import os
import sys
import time

#: when objsearch's first line ran: the command line's --time-limit counts from here
STARTED = time.monotonic()
_pending = False


# Annotations as strings, and no `typing` import: it takes milliseconds, and
# a Ctrl-C during it (before the handler below) was a traceback.
def _note(signum: int, frame: "FrameType | None") -> None:
    global _pending
    if _pending:  # a second Ctrl-C: whatever holds the first, give it up
        _signal.signal(_signal.SIGINT, _signal.default_int_handler)
        raise KeyboardInterrupt
    _pending = True


_previous = None
if _signal.getsignal(_signal.SIGINT) is _signal.default_int_handler:
    try:
        _previous = _signal.signal(_signal.SIGINT, _note)
    except ValueError:  # not the main thread: leave Ctrl-C alone
        pass


if False:  # for mypy only (typing.TYPE_CHECKING without importing typing)
    from types import FrameType


def command_line() -> bool:
    """`python -m objsearch` or the `objsearch` script (not another -m module importing us)."""
    orig = getattr(sys, "orig_argv", None)  # 3.10+: the interpreter's own arguments
    if orig is not None and "-m" in orig:
        i = orig.index("-m")
        return i + 1 < len(orig) and orig[i + 1] in ("objsearch", "objsearch.cli")
    if sys.argv[:1] == ["-m"]:  # 3.9: argv[0] is "-m" while the module loads, whichever it is
        return True
    return os.path.basename(sys.argv[0] if sys.argv else "") == "objsearch"


def finish() -> None:
    """Restores Ctrl-C and delivers one that came while loading. Once: a
    second call (main() run twice, a re-import after an interrupted one)
    changes nothing and raises nothing."""
    global _pending, _previous
    pending, previous = _pending, _previous
    _pending, _previous = False, None
    if previous is not None and _signal.getsignal(_signal.SIGINT) is _note:
        _signal.signal(_signal.SIGINT, previous)
    if pending:
        if command_line():
            sys.stderr.write("objsearch: interrupted\n")
            sys.stderr.flush()
            os._exit(130)  # nothing is written yet; no traceback from inside an import
        raise KeyboardInterrupt
