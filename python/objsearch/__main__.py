import _signal
import sys

from .cli import main

try:
    code = main()
    _signal.signal(_signal.SIGINT, _signal.SIG_IGN)  # exiting: a Ctrl-C now has nothing left to stop
except KeyboardInterrupt:  # one between main()'s own handling and the line above
    print("objsearch: interrupted", file=sys.stderr)
    code = 130
raise SystemExit(code)
