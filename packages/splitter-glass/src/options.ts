// Option objects, checked by shape here; their values are checked by the
// engine (crates/splitter-wasm/src/args.rs: a TypeError naming a value of
// the wrong type; the engine: a RangeError for a value out of range).

/** `value` as an object of options named `what`, with no keys but
 * `allowed`; `undefined` is `{}` when `optional`. Throws a TypeError. */
export function optionsObject(
  what: string,
  value: unknown,
  allowed: readonly string[],
  optional: boolean,
): Record<string, unknown> {
  if (value === undefined && optional) return {};
  if (typeof value !== 'object' || value === null || Array.isArray(value)) {
    throw new TypeError(
      `${what} must be an object { ${allowed.join(', ')} }, got ${describe(value)}`,
    );
  }
  for (const key of Object.keys(value)) {
    if (!allowed.includes(key)) {
      throw new TypeError(`${what}: unknown option '${key}' (known: ${allowed.join(', ')})`);
    }
  }
  return value as Record<string, unknown>;
}

/** `value`, or `fallback` when it is `undefined`. */
export function orDefault(value: unknown, fallback: unknown): unknown {
  return value === undefined ? fallback : value;
}

/** A short description of a value for an error message. */
function describe(value: unknown): string {
  if (value === null) return 'null';
  if (Array.isArray(value)) return 'an array';
  if (typeof value === 'string') return `the string '${value.slice(0, 40)}'`;
  if (typeof value === 'number' || typeof value === 'boolean') {
    return `the ${typeof value} ${String(value)}`;
  }
  return typeof value === 'undefined' ? 'undefined' : `a ${typeof value}`;
}
