import _signal  # type: ignore[import-not-found]  # the C module (no stub), as in _quiet_start
import sys

from .cli import main

try:
    code = main()
    _signal.signal(_signal.SIGINT, _signal.SIG_IGN)  # exiting: a Ctrl-C now has nothing left to stop
except KeyboardInterrupt:  # one between main()'s own handling and the line above
    print("objsearch: interrupted", file=sys.stderr)
    code = 130
raise SystemExit(code)
