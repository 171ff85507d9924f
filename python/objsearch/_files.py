"""Files written whole or not at all: a temporary file beside the target,
then a rename, so that a failure or a crash leaves the old file or none."""
from __future__ import annotations

import os
import tempfile
from typing import Union


def atomic_write(path: Union[str, "os.PathLike[str]"], data: bytes) -> None:
    path = os.fspath(path)
    directory = os.path.dirname(os.path.abspath(path))
    fd, tmp = tempfile.mkstemp(dir=directory, prefix=os.path.basename(path) + ".", suffix=".tmp")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(data)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise
