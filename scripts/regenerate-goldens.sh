#!/usr/bin/env bash
# Re-pins the determinism goldens in crates/splitter/tests/goldens.rs to the
# engine's current output. Run only after a deliberate change of the model or
# the geometry, and say so in the commit message.
set -euo pipefail
cd "$(dirname "$0")/.."
out=$(GOLDEN_PRINT=1 cargo test --release -q -p splitter --test goldens -- --nocapture 2>&1 || true)
python3 - "$out" <<'PY'
import re, sys
printed = dict(re.findall(r"(\w+)\s+fingerprint: (0x[0-9a-f_]+)", sys.argv[1]))
path = "crates/splitter/tests/goldens.rs"
src = open(path).read()
def pin(m):
    name = m.group(1)
    return m.group(0).replace(m.group(2), printed[name])
src, n = re.subn(r'name: "(\w+)",(?:.|\n)*?fingerprint: (0x[0-9a-f_]+)', pin, src)
open(path, "w").write(src)
print(f"re-pinned {n} goldens")
PY
cargo test --release -q -p splitter --test goldens
