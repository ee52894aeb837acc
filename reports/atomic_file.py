"""The one way the report writes a file: a temporary file in the destination's directory, flushed
and fsynced, renamed over the destination, then the directory fsynced. A reader never sees a
half-written page or image, and after a crash the file is either the old or the new one."""

import contextlib
import os
import tempfile


@contextlib.contextmanager
def atomic_write(path, mode="w"):
    """Yields a file object (text, UTF-8, for mode "w"; binary for "wb") whose content replaces
    `path` when the block ends without an exception; on an exception the temporary file is
    removed and `path` is untouched."""
    directory = os.path.dirname(os.path.abspath(path))
    name = os.path.basename(path)
    stem, suffix = os.path.splitext(name)
    fd, temp = tempfile.mkstemp(prefix=f".{stem}.", suffix=suffix, dir=directory)
    try:
        encoding = None if "b" in mode else "utf-8"
        with os.fdopen(fd, mode, encoding=encoding) as f:
            yield f
            f.flush()
            os.fsync(f.fileno())
        os.chmod(temp, 0o644)  # mkstemp makes 0600; the page and its images are for reading
        os.replace(temp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(temp)
        raise
    dir_fd = os.open(directory, os.O_RDONLY)
    try:
        os.fsync(dir_fd)  # the rename itself reaches the disk
    finally:
        os.close(dir_fd)
