"""``_manifest.json``: what a dataset folder holds, part by part (the
leading underscore keeps Arrow and Spark from reading it as data).

It records the spec (normal form and hash), the engine version, and for
each finished part its file, first case, case count, size, SHA-256 and
counts. It names no times or hosts, so two runs of one spec, with any
number of workers, write the same manifest. It is written whole (a
temporary file renamed over it) and only after the parts it lists, so a
run stopped at any point leaves a manifest of parts that are really there.
"""

from __future__ import annotations

import json
from typing import Any, Dict, Optional

from .spec import Spec
from .storage import Folder

SCHEMA = "splitter-glass.dataset/1"
FILE = "_manifest.json"


class DatasetError(ValueError):
    """A dataset folder that cannot be resumed with this spec."""


class Manifest:
    """The parts of one spec's dataset that are finished."""

    def __init__(self, spec: Spec, engine: str, parts: Optional[Dict[int, Dict[str, Any]]] = None):
        self.spec = spec
        self.engine = engine
        self.parts: Dict[int, Dict[str, Any]] = dict(parts or {})

    @staticmethod
    def load(folder: Folder, spec: Spec, engine: str) -> "Manifest":
        """The manifest in ``folder`` (empty if none); ``DatasetError`` if
        it belongs to another spec or engine version."""
        path = f"{folder}/{FILE}"
        text = folder.read(FILE)
        if text is None:
            return Manifest(spec, engine)
        try:
            doc = json.loads(text)
        except ValueError as error:
            raise DatasetError(f"'{path}' is not a readable manifest: {error}") from None
        if not isinstance(doc, dict) or doc.get("schema") != SCHEMA:
            raise DatasetError(f"'{path}' is not a {SCHEMA} manifest")
        if doc.get("spec_sha256") != spec.sha256():
            raise DatasetError(
                f"'{folder}' holds a dataset of another spec (spec hash {doc.get('spec_sha256')}, "
                f"this one {spec.sha256()}): give a new --out, or the spec it was made with"
            )
        if doc.get("engine") != engine:
            raise DatasetError(
                f"'{folder}' was made by engine {doc.get('engine')}, this is {engine}: "
                "fractures may differ, so give a new --out"
            )
        parts = {int(p["index"]): p for p in doc.get("part_files", [])}
        return Manifest(spec, engine, parts)

    def kept(self, folder: Folder, verify: bool) -> Dict[int, Dict[str, Any]]:
        """The recorded parts whose file is there with its recorded size
        (and, with ``verify``, its recorded SHA-256)."""
        kept = {}
        for index, entry in self.parts.items():
            if folder.size(entry["file"]) != entry["bytes"]:
                continue
            if verify and folder.sha256(entry["file"]) != entry["sha256"]:
                continue
            kept[index] = entry
        return kept

    def to_json(self) -> Dict[str, Any]:
        entries = [self.parts[i] for i in sorted(self.parts)]
        totals = {
            key: sum(e[key] for e in entries) for key in ("cases", "bytes", "fragments", "loose", "broke")
        }
        return {
            "schema": SCHEMA,
            "engine": self.engine,
            "spec": self.spec.to_json(),
            "spec_sha256": self.spec.sha256(),
            "cases": self.spec.cases,
            "part_size": self.spec.part_size,
            "parts": self.spec.parts,
            "complete": len(entries) == self.spec.parts,
            "totals": totals,
            "part_files": entries,
        }

    def save(self, folder: Folder) -> None:
        text = json.dumps(self.to_json(), indent=1, sort_keys=True) + "\n"
        folder.write(FILE, text.encode())
