"""``python -m splitter_glass.dataset --spec SPEC --out DIR [--address ADDR] [--workers N] [--shared]``

Makes the dataset of SPEC (TOML or JSON) in DIR (a path, or a URI such as
``s3://bucket/prefix``), or the parts DIR lacks.
Progress goes to stderr, one JSON line of figures to stdout. Exit code 2
and one line on stderr for a bad spec, a folder of another spec, or a case
the engine rejects.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import List, Optional

from . import load
from .manifest import DatasetError
from .spec import SpecError


def main(argv: Optional[List[str]] = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m splitter_glass.dataset",
        description="Make a fracture dataset (Parquet parts and a manifest) on a Ray cluster.",
    )
    parser.add_argument("--spec", required=True, type=Path, help="the spec, .toml or .json")
    parser.add_argument(
        "--out", required=True, help="the dataset folder, a path or a URI such as s3://bucket/prefix (made if missing)"
    )
    parser.add_argument(
        "--address",
        help="a Ray cluster to join (host:port, ray://host:port, or 'auto'); "
        "without it (and without RAY_ADDRESS) a local cluster starts",
    )
    parser.add_argument(
        "--workers",
        type=int,
        help="tasks at once, one CPU each (default: the cluster's CPUs; "
        "a local cluster gets this many CPUs)",
    )
    parser.add_argument(
        "--shared",
        action="store_true",
        help="every worker reaches --out (a shared file system or an object store): "
        "workers write their parts themselves instead of sending them to this process",
    )
    parser.add_argument("--verify", action="store_true", help="re-hash kept parts before trusting them")
    parser.add_argument("--quiet", action="store_true", help="no progress on stderr")
    args = parser.parse_args(argv)
    if args.workers is not None and args.workers < 1:
        parser.error(f"--workers must be at least 1, got {args.workers}")
    try:
        from .run import generate

        spec = load(args.spec)
        summary = generate(
            spec,
            args.out,
            address=args.address,
            workers=args.workers,
            shared=args.shared,
            verify=args.verify,
            progress=not args.quiet,
        )
    except (SpecError, DatasetError, ValueError, ImportError, OSError) as error:
        print(f"error: {error}", file=sys.stderr)
        return 2
    print(json.dumps(summary.to_json(), sort_keys=True))
    return 0


if __name__ == "__main__":
    sys.exit(main())
