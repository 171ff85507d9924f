"""Ctrl-C while the package is still loading (its C++ core takes tens of
milliseconds): the command line exits with one line and 130, as it does
later; anyone else gets KeyboardInterrupt once the import is done. Imported
first by __init__ (a signal before that is the interpreter's own start);
finish() is called at the end of __init__, or by the command line's main()
once its own modules are in."""
import _signal  # the C module: `signal` and `threading` take milliseconds to import
import os
import sys

_pending = False


def _note(signum, frame) -> None:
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


def command_line() -> bool:
    # `python -m objsearch` (argv[0] is "-m" while the package loads) or the `objsearch` script.
    return sys.argv[:1] == ["-m"] or os.path.basename(sys.argv[0] if sys.argv else "") == "objsearch"


def finish() -> None:
    """Restores Ctrl-C and delivers one that came while loading."""
    if _previous is not None:
        _signal.signal(_signal.SIGINT, _previous)
    if _pending:
        if command_line():
            sys.stderr.write("objsearch: interrupted\n")
            sys.stderr.flush()
            os._exit(130)  # nothing is written yet; no traceback from inside an import
        raise KeyboardInterrupt
