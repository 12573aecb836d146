"""Progress of long calls: a callback, tqdm, or nothing."""

from __future__ import annotations

import sys
from typing import Callable, Optional, Tuple, Union

#: What `progress=` takes: None (tqdm when it is installed and stderr is a terminal),
#: False (nothing), True (tqdm, or a line on stderr without it), or a callable
#: `progress(done, total)`.
ProgressArg = Union[None, bool, Callable[[int, int], object]]


def make(progress: ProgressArg, what: str) -> Tuple[Optional[Callable[[int, int], None]], Callable[[], None]]:
    """A `(done, total)` callback for the native call, or None, and a function that
    closes what it opened."""
    if progress is False:
        return None, lambda: None
    if callable(progress) and not isinstance(progress, bool):
        return progress, lambda: None
    if progress is None and not (hasattr(sys.stderr, "isatty") and sys.stderr.isatty()):
        return None, lambda: None
    try:
        from tqdm.auto import tqdm  # type: ignore
    except ImportError:
        if progress is None:
            return None, lambda: None

        def line(done: int, total: int) -> None:
            end = "\n" if done >= total else ""
            print(f"\r{what}: {done}/{total}", end=end, file=sys.stderr, flush=True)

        return line, lambda: None
    bar = tqdm(desc=what, total=0, leave=False)

    def tick(done: int, total: int) -> None:
        if bar.total != total:
            bar.total = total
        bar.update(done - bar.n)

    return tick, bar.close
