"""The one place the package takes signals: Ctrl-C and SIGTERM for a training, Ctrl-C and SIGUSR1 for a sweep."""

from __future__ import annotations

import signal
import threading
from collections.abc import Callable, Iterator, Sequence
from contextlib import contextmanager
from typing import Any, Protocol


class SignalHandler(Protocol):
    """What takes a signal: ``handle(signum, frame)``, which must only set state (it runs between bytecodes)."""

    def handle(self, signum: int, frame: Any) -> None: ...


@contextmanager
def stopping_on_signals(handlers: Sequence[SignalHandler],
                        signals: Sequence[int] = (signal.SIGINT, signal.SIGTERM)) -> Iterator[Callable[[], None]]:
    """Within the block, each of ``signals`` goes to every handler's ``handle(signum, frame)`` (a training's
    :class:`~sb3_vic.training.StopOnSignal` ends its run at the next env step; a group holds the signal until its
    lockstep step ends; a sweep stops or drains); the handlers before are restored after. Yields a function that
    installs them again (after a library, Ray's start for one, set its own). Only the main thread may set handlers:
    elsewhere nothing is set."""
    def handle(signum: int, frame: Any) -> None:
        for handler in handlers:
            handler.handle(signum, frame)

    previous = ({signum: signal.getsignal(signum) for signum in signals}
                if threading.current_thread() is threading.main_thread() else {})

    def install() -> None:
        for signum in previous:
            signal.signal(signum, handle)

    install()
    try:
        yield install
    finally:
        for signum, handler in previous.items():
            signal.signal(signum, signal.SIG_DFL if handler is None else handler)
