"""Import pybullet without its ``pybullet build time: ...`` banner.

pybullet's C extension prints the banner when it is first imported, to standard error (file
descriptor 2), before any of our code can. The import here points that descriptor at
``/dev/null`` for the duration of the import and flushes C's stdio buffers before pointing it
back, so nothing of the banner reaches the terminal or a log later; an error raised by the
import itself is a Python exception and is not hidden. Where this cannot be done safely (no
``fileno`` on stderr, as under some notebook kernels, or no C library to flush, as on
Windows), pybullet is imported as it is and the banner shows.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys


def import_pybullet_quietly() -> None:
    """``import pybullet``, with its build banner sent to ``/dev/null`` where that is safe."""
    if "pybullet" in sys.modules:
        return
    libc_name = ctypes.util.find_library("c")
    try:
        fd = sys.stderr.fileno()
    except (AttributeError, OSError, ValueError):
        fd = None
    if fd is None or libc_name is None:
        import pybullet  # noqa: F401
        return
    libc = ctypes.CDLL(libc_name)
    sys.stderr.flush()
    saved = os.dup(fd)
    devnull = os.open(os.devnull, os.O_WRONLY)
    try:
        os.dup2(devnull, fd)
        import pybullet  # noqa: F401
        libc.fflush(None)
    finally:
        os.dup2(saved, fd)
        os.close(saved)
        os.close(devnull)
