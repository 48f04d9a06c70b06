"""Fracture datasets on a Ray cluster: ``python -m splitter_glass.dataset``
(needs ``pip install 'splitter-glass[dataset]'``: Ray, pyarrow, tqdm; they
are imported only when parts are made, so specs and cases work without).

A spec (``spec.py``) gives the distributions of panes and strikes and one
master seed; each case derives from the master seed and its index alone
(``cases.py``), so the dataset is the same whatever the number of workers.
Parts of ``part_size`` cases are made by Ray tasks (``part.py``) and
written as Parquet files with a manifest of their hashes (``manifest.py``);
a re-run makes only the parts that are missing (``run.py``).
"""

from .cases import case, case_seed
from .manifest import DatasetError
from .run import Summary, generate
from .spec import SHAPES, Spec, SpecError, load, parse

__all__ = ["DatasetError", "SHAPES", "Spec", "SpecError", "Summary", "case", "case_seed", "generate", "load", "parse"]
