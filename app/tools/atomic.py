"""Writing files so that a crash leaves either the old file or the new one, never a mix.

Checkpoints, datasets and results are read back by later runs (resume, caches, the
committed tables), so a process killed halfway through a write must not leave a
truncated file where a good one was. Every writer here writes a temporary file in the
target's own folder (``os.replace`` is only atomic within one file system), flushes
and fsyncs it, then renames it over the target and fsyncs the folder so the rename
itself survives a power cut.
"""

from __future__ import annotations

import contextlib
import os
import tempfile
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import IO, Any


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


_UMASK = _umask()
"""Read once at import: ``os.umask`` can only be read by setting it, which is not
something to do while other threads create files."""


def _fsync_dir(folder: Path) -> None:
    try:
        fd = os.open(folder, os.O_RDONLY)
    except OSError:  # a platform or file system that cannot open folders
        return
    try:
        os.fsync(fd)
    except OSError:
        pass
    finally:
        os.close(fd)


def _mode_for(path: Path) -> int:
    """The permissions the file would have had if written in place: those of the file
    it replaces, or the umask's default (``mkstemp`` alone would make it owner-only)."""
    try:
        return path.stat().st_mode & 0o777
    except FileNotFoundError:
        return 0o666 & ~_UMASK


@contextlib.contextmanager
def _temporary_beside(path: Path, keep_suffix: bool) -> Iterator[tuple[int, Path]]:
    """A temporary file next to ``path``, renamed over it when the block succeeds and
    removed when it fails."""
    path.parent.mkdir(parents=True, exist_ok=True)
    suffix = ".tmp" + (path.suffix if keep_suffix else "")
    fd, name = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=suffix)
    tmp = Path(name)
    try:
        os.chmod(tmp, _mode_for(path))
        yield fd, tmp
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            tmp.unlink()
        raise
    _fsync_dir(path.parent)


@contextlib.contextmanager
def atomic_write(path: str | os.PathLike, mode: str = "w", **open_kwargs: Any) -> Iterator[IO]:
    """``open(path, mode)`` for writing, but the file appears at ``path`` only once the
    block has finished without an exception, complete and on disk."""
    if not mode.startswith("w"):
        raise ValueError(f"atomic_write writes whole files; mode {mode!r} is not a 'w' mode")
    with _temporary_beside(Path(path), keep_suffix=False) as (fd, _), os.fdopen(fd, mode, **open_kwargs) as f:
        yield f
        f.flush()
        os.fsync(f.fileno())


def write_text_atomic(path: str | os.PathLike, text: str, encoding: str = "utf-8") -> None:
    with atomic_write(path, "w", encoding=encoding) as f:
        f.write(text)


def write_bytes_atomic(path: str | os.PathLike, data: bytes) -> None:
    with atomic_write(path, "wb") as f:
        f.write(data)


def save_atomic(path: str | os.PathLike, writer: Callable[[Any], object], *, by_path: bool = False) -> None:
    """Atomically write what ``writer`` produces: ``torch.save(obj, f)``,
    ``np.savez_compressed(f, ...)``, ``fig.savefig(f, format="png")`` and the like.

    ``writer`` gets an open binary file; with ``by_path=True`` it gets the temporary
    file's path instead (ending in the target's suffix, for writers that choose their
    format by it or only take a path)."""
    target = Path(path)
    if not by_path:
        with atomic_write(target, "wb") as f:
            writer(f)
        return
    with _temporary_beside(target, keep_suffix=True) as (fd, tmp):
        os.close(fd)
        writer(tmp)
        with open(tmp, "rb") as f:
            os.fsync(f.fileno())
