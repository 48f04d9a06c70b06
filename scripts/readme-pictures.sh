#!/usr/bin/env bash
# Copies the browser tests' screenshots (web/tests/looks.test.mjs writes
# them to target/screenshots/) into docs/looks/, where the README shows
# them. Run after `cd web && npm test` (or `node --test tests/looks.test.mjs`).
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=target/screenshots
DST=docs/looks
names=(web-20 cracks-close intact-angle slow-motion shards-floor laminated-punch tempered)
mkdir -p "$DST"
for n in "${names[@]}"; do
    if [ ! -f "$SRC/$n.jpg" ]; then
        echo "missing $SRC/$n.jpg: run the browser tests first (cd web && npm test)" >&2
        exit 1
    fi
    cp "$SRC/$n.jpg" "$DST/$n.jpg"
done
cp "$SRC/scenes.json" "$DST/scenes.json"
echo "copied ${#names[@]} pictures into $DST/"
