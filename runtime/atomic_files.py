"""Writing files without losing anything: temp file in the same folder, then rename."""

from __future__ import annotations

import contextlib
import os
import shutil
import tempfile


def atomic_write_text(path: str | os.PathLike, text: str, *, backup: bool = False) -> str | None:
    """Write ``text`` to ``path`` atomically; with ``backup``, keep the old file as ``path.bak``.

    Returns the backup's path, if one was made.  A crash mid-write leaves the
    old file intact: the new text only replaces it by an atomic rename.
    """
    path = os.fspath(path)
    backup_path = None
    if backup and os.path.exists(path):
        backup_path = path + ".bak"
        shutil.copy2(path, backup_path)
    with atomic_writer(path) as fh:
        fh.write(text)
    return backup_path


@contextlib.contextmanager
def atomic_writer(path: str | os.PathLike, *, binary: bool = False):
    """A file handle (text, or bytes with ``binary``) whose contents replace ``path`` only if the block succeeds.

    For output written as a stream (a corpus of 50,000 interactions, a chart): it goes
    to a temporary file beside ``path`` and is renamed over it at the end.
    """
    path = os.fspath(path)
    folder = os.path.dirname(os.path.abspath(path))
    os.makedirs(folder, exist_ok=True)  # "-o build/rules.yaml" on a fresh checkout
    fd, tmp = tempfile.mkstemp(prefix=".cuecard-", suffix=".tmp", dir=folder)
    try:
        opened = (
            os.fdopen(fd, "wb") if binary else os.fdopen(fd, "w", encoding="utf-8", newline="")
        )  # newline="": as given
        with opened as fh:
            yield fh
            fh.flush()
            os.fsync(fh.fileno())
        _set_mode(tmp, path)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.unlink(tmp)
        raise


def _set_mode(tmp: str, path: str) -> None:
    """The old file's permissions, or the umask's default: mkstemp makes files private."""
    if os.path.exists(path):
        shutil.copymode(path, tmp)
        return
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)
