"""Real-time glass fracture: the Splitter engine with numpy arrays.

``Pane`` is a glass pane and every strike it took; ``Pane.strike`` breaks it
(the engine runs with the GIL released), ``Pane.fragments`` and
``Pane.shards`` hand the pieces out as numpy arrays, ``Pane.to_json`` and
``Pane.to_glb`` write the CLI's JSON and glTF bytes. ``batch`` runs many
cases on every core; ``python -m splitter_glass.dataset`` makes fracture
datasets on a Ray cluster.

Units: metres, m/s, kg; the pane frame has x right and y up from the pane's
lower-left corner and z through the thickness.
"""

from ._native import ENGINE_VERSION, Fragments, Pane, Shards, StrikeReport
from .batch import Case, batch, run_case

__version__ = ENGINE_VERSION

__all__ = [
    "Case",
    "Fragments",
    "Pane",
    "Shards",
    "StrikeReport",
    "batch",
    "run_case",
    "__version__",
]
