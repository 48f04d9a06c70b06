// The native determinism goldens (crates/splitter/tests/goldens.rs), read
// from the engine's own test so that the JS tests can never drift from it:
// the same strikes give the same fingerprint in wasm. Used by
// web/tests-node/wasm-api.test.mjs and packages/splitter-glass/tests/.
import { readFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';

/**
 * Every golden as `{ name, pane: [width, height, thickness, glass], hits:
 * [{ at: [x, y], velocity, seed }], knockOutAfter, fingerprint, cracks,
 * fragments }`. Throws when an entry of the table does not parse (its
 * format changed), so that no golden is skipped silently.
 */
export function nativeGoldens() {
  const path = fileURLToPath(new URL('../crates/splitter/tests/goldens.rs', import.meta.url));
  const source = readFileSync(path, 'utf8');
  const num = String.raw`-?[\d.]+(?:e-?\d+)?`;
  const panes = {};
  // `Pane { width: .., height: .., thickness: .. }` or `Pane::new(w, h, t)`,
  // the latter maybe `.with_glass(Glass::Kind)`.
  const paneConst = new RegExp(
    String.raw`const (\w+): Pane = Pane(?: \{\s*width: (${num}),\s*height: (${num}),\s*thickness: (${num}),?\s*\}|::new\((${num}), (${num}), (${num})\)(?:\.with_glass\(Glass::(\w+)\))?)`,
    'g',
  );
  for (const m of source.matchAll(paneConst)) {
    const size = (m[2] === undefined ? [m[5], m[6], m[7]] : [m[2], m[3], m[4]]).map(Number);
    panes[m[1]] = [...size, (m[8] ?? 'Annealed').toLowerCase()];
  }
  const points = {};
  for (const m of source.matchAll(new RegExp(String.raw`const (\w+): Point = Point::new\((${num}), (${num})\)`, 'g'))) {
    points[m[1]] = [Number(m[2]), Number(m[3])];
  }
  const hit = new RegExp(String.raw`\((?:Point::new\((${num}), (${num})\)|(\w+)), (${num}), (\d+)\)`, 'g');
  const entry = /Golden \{\s*name: "(\w+)",\s*pane: (\w+),\s*hits: &\[([^\]]*)\],\s*knock_out_after: (?:None|Some\((\d+)\)),\s*fingerprint: 0x([0-9a-f_]+),\s*cracks: (\d+),\s*fragments: (\d+),?\s*(?:times: 0x[0-9a-f_]+,?\s*)?\}/g;
  const goldens = [];
  for (const m of source.matchAll(entry)) {
    const golden = {
      name: m[1],
      pane: panes[m[2]],
      hits: [...m[3].matchAll(hit)].map((h) => ({
        at: h[3] ? points[h[3]] : [Number(h[1]), Number(h[2])],
        velocity: Number(h[4]),
        seed: Number(h[5]),
      })),
      knockOutAfter: m[4] === undefined ? null : Number(m[4]),
      fingerprint: m[5].replaceAll('_', ''),
      cracks: Number(m[6]),
      fragments: Number(m[7]),
    };
    if (!golden.pane || golden.hits.length === 0 || golden.hits.some((h) => !h.at)) {
      throw new Error(`golden ${golden.name}: its pane or strikes did not parse`);
    }
    goldens.push(golden);
  }
  // Every entry of the table, not just those the pattern happened to match.
  const entries = source.match(/^\s*Golden \{$/gm)?.length ?? 0;
  if (goldens.length === 0 || goldens.length !== entries) {
    throw new Error(`parsed ${goldens.length} of the ${entries} goldens in goldens.rs (has its format changed?)`);
  }
  return goldens;
}
