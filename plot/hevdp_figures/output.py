"""All-or-nothing output: files are written into a temporary folder beside the
target and moved in place only when everything has been written.

The same rule as the program's one C++ writer (host/atomic_write.hpp), kept in
Python because matplotlib writes the figures here: a staging folder beside the
target, renamed into place as a whole when the target does not exist, else its
files renamed in one by one (each whole, old or new); a failure removes it."""

import os
import shutil
import tempfile

from . import InputError


class StagedOutput:
    def __init__(self, out_dir):
        self.out = os.path.abspath(out_dir)
        if os.path.exists(self.out) and not os.path.isdir(self.out):
            raise InputError(f"{out_dir}: --out exists and is not a folder")
        parent = os.path.dirname(self.out)
        os.makedirs(parent, exist_ok=True)
        self.tmp = tempfile.mkdtemp(prefix=f".{os.path.basename(self.out)}.tmp-", dir=parent)
        umask = os.umask(0)
        os.umask(umask)
        os.chmod(self.tmp, 0o777 & ~umask)  # mkdtemp makes it private; the result folder should not be
        self.committed = []

    def path(self, name):
        return os.path.join(self.tmp, name)

    def names(self):
        return sorted(os.listdir(self.tmp))

    def commit(self):
        """Moves the staged files in place; returns their final paths (sorted)."""
        names = self.names()
        if not os.path.exists(self.out):
            try:
                os.rename(self.tmp, self.out)
                self.committed = [os.path.join(self.out, n) for n in names]
                return self.committed
            except OSError:
                os.makedirs(self.out, exist_ok=True)  # created meanwhile: fall back to moving files
        for n in names:
            os.replace(os.path.join(self.tmp, n), os.path.join(self.out, n))
        os.rmdir(self.tmp)
        self.committed = [os.path.join(self.out, n) for n in names]
        return self.committed

    def abort(self):
        shutil.rmtree(self.tmp, ignore_errors=True)

    def __enter__(self):
        return self

    def __exit__(self, exc_type, exc, tb):
        if exc_type is not None:
            self.abort()
        elif os.path.isdir(self.tmp) and not self.committed:
            self.abort()
        return False
