"""Where a dataset lives: a local folder, or any location pyarrow's file
systems reach (``s3://bucket/prefix``, ``gs://…``, ``hdfs://…``,
``file://…``).

Files are written whole or not at all: locally into a temporary file that
is then renamed over the name; on an object store as one object, which
appears only once its upload completes.
"""

from __future__ import annotations

import hashlib
import os
from pathlib import Path
from typing import Any, Optional


class Folder:
    """A dataset folder by location (a path or a URI)."""

    def __init__(self, location: str):
        self.fs: Any = None  # a pyarrow FileSystem for URIs
        if "://" in location and not location.startswith("file://"):
            from pyarrow import fs

            self.fs, self.root = fs.FileSystem.from_uri(location)
            self.path: Optional[Path] = None
            self.location = location
        else:
            local = location[len("file://"):] if location.startswith("file://") else location
            self.path = Path(local).resolve()
            self.root = str(self.path)
            # Absolute, so that workers on a shared file system find it too.
            self.location = str(self.path)

    def __str__(self) -> str:
        return self.location

    def make(self) -> None:
        if self.path is not None:
            self.path.mkdir(parents=True, exist_ok=True)
        else:
            self.fs.create_dir(self.root, recursive=True)

    def _remote(self, name: str) -> str:
        return f"{self.root.rstrip('/')}/{name}"

    def size(self, name: str) -> Optional[int]:
        """The file's size in bytes; None when it is not there."""
        if self.path is not None:
            target = self.path / name
            return target.stat().st_size if target.is_file() else None
        from pyarrow import fs

        info = self.fs.get_file_info(self._remote(name))
        return info.size if info.type == fs.FileType.File else None

    def read(self, name: str) -> Optional[bytes]:
        """The file's bytes; None when it is not there."""
        if self.size(name) is None:
            return None
        if self.path is not None:
            return (self.path / name).read_bytes()
        with self.fs.open_input_stream(self._remote(name)) as f:
            data: bytes = f.read()
        return data

    def sha256(self, name: str) -> str:
        digest = hashlib.sha256()
        if self.path is not None:
            with open(self.path / name, "rb") as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    digest.update(block)
        else:
            with self.fs.open_input_stream(self._remote(name)) as f:
                for block in iter(lambda: f.read(1 << 20), b""):
                    digest.update(block)
        return digest.hexdigest()

    def write(self, name: str, data: bytes) -> None:
        """Writes ``data`` as ``name``, whole or not at all."""
        if self.path is None:
            with self.fs.open_output_stream(self._remote(name)) as f:
                f.write(data)
            return
        target = self.path / name
        tmp = target.with_name(f".{name}.partial")
        try:
            with open(tmp, "wb") as f:
                f.write(data)
                f.flush()
                os.fsync(f.fileno())
            os.replace(tmp, target)
        except BaseException:
            tmp.unlink(missing_ok=True)
            raise
