"""Where robot descriptions installed from PyPI live.

example-robot-data (and other cmeel packages) install ROS-style packages
under ``<site-packages>/cmeel.prefix/share/<package>``: an install prefix in
the AMENT_PREFIX_PATH sense. Its ``share`` folder resolves
``package://example-robot-data/...`` URIs, so the package adds it to the
search paths of every build (after the caller's own).
"""
from __future__ import annotations

import os
import sys
from typing import List, Sequence, Union


def robot_data_paths() -> List[str]:
    """The ``cmeel.prefix/share`` folders on sys.path (none when no cmeel package is installed)."""
    out: List[str] = []
    for entry in sys.path:
        share = os.path.join(entry or ".", "cmeel.prefix", "share")
        if os.path.isdir(share) and os.path.abspath(share) not in out:
            out.append(os.path.abspath(share))
    return out


def with_robot_data(paths: Sequence[Union[str, "os.PathLike[str]"]]) -> List[str]:
    """The caller's search paths, then robot_data_paths()."""
    if isinstance(paths, (str, bytes, os.PathLike)):
        # A string is a sequence of one-letter folders: refuse it.
        raise TypeError(f"search_paths: expected a list of folders, got the single path {os.fspath(paths)!r} "
                        "(wrap it in a list)")
    out = [os.fspath(p) for p in paths]
    return out + [p for p in robot_data_paths() if p not in out]
