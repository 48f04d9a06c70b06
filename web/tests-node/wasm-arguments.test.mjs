// Every exported function's arguments are checked (issue 15): a value of
// the wrong type is a TypeError naming the argument, a number out of range
// an Error; nothing traps, and after each bad call a valid strike gives the
// same fracture as before. Build first:
//   scripts/build-wasm.sh && node --test web/tests-node/
import { test } from 'node:test';
import assert from 'node:assert/strict';
import api from './wasm-module.mjs';

const { Pane, World } = api;

/** A valid strike on a fresh small pane: its fingerprint. */
function validStrike() {
  const pane = new Pane(0.3, 0.25, 0.006);
  const report = pane.strike(0.15, 0.1, 20, 7);
  assert.ok(report.broke);
  const fingerprint = pane.fingerprint();
  pane.free();
  return fingerprint;
}

const reference = validStrike();

/** Values that are not numbers (nor strings), each with a label. */
const notNumbers = [
  ['undefined', undefined],
  ['null', null],
  ["'1.4'", '1.4'],
  ['true', true],
  ['{}', {}],
  ['[]', []],
  ['[0.5]', [0.5]],
  ['Symbol()', Symbol('s')],
  ['5n', 5n],
  ['new Number(0.5)', new Number(0.5)],
  ['() => 0.5', () => 0.5],
  ['Object.create(null)', Object.create(null)],
  [
    'a Proxy that throws',
    new Proxy({}, { get() { throw new Error('trap'); } }),
  ],
];

/** Values that are not strings, each with a label. */
const notStrings = [
  ['42', 42],
  ['NaN', NaN],
  ['true', true],
  ['{}', {}],
  ['Symbol()', Symbol('glass')],
  ['5n', 5n],
  ["new String('tempered')", new String('tempered')],
  ["['tempered']", ['tempered']],
];

/** Every malformed call: [what, call, the error class, message pattern]. */
function malformedCalls() {
  const calls = [];
  const pane = new Pane(1.4, 1.4, 0.006);
  pane.strike(0.7, 0.7, 30, 1);
  const world = new World(pane);
  const freed = new Pane(0.3, 0.3, 0.006);
  freed.free();

  for (const [label, v] of notNumbers) {
    calls.push([`new Pane(${label}, 1, 0.006)`, () => new Pane(v, 1, 0.006), TypeError, /width must be a number/]);
  }
  for (const [label, v] of notNumbers.slice(0, 5)) {
    calls.push([`new Pane(1, ${label}, 0.006)`, () => new Pane(1, v, 0.006), TypeError, /height must be a number/]);
    calls.push([`new Pane(1, 1, ${label})`, () => new Pane(1, 1, v), TypeError, /thickness must be a number/]);
  }
  for (const [label, v] of notStrings) {
    calls.push([`new Pane(1, 1, 0.006, ${label})`, () => new Pane(1, 1, 0.006, v), TypeError, /glass must be a string/]);
  }
  calls.push(['new Pane()', () => new Pane(), TypeError, /width must be a number, got undefined/]);
  calls.push(['new Pane(1, 1, 0.0001)', () => new Pane(1, 1, 0.0001), Error, /thickness .*out of range/]);
  calls.push(['new Pane(1, 1, 2.2e-308)', () => new Pane(1, 1, 2.2e-308), Error, /thickness .*out of range/]);
  calls.push(['new Pane(Infinity, 1, 0.006)', () => new Pane(Infinity, 1, 0.006), Error, /width must be a finite number/]);
  calls.push(["new Pane(1, 1, 0.006, '')", () => new Pane(1, 1, 0.006, ''), Error, /unknown glass/]);

  for (const [label, v] of notNumbers.slice(0, 9)) {
    calls.push([`strike(${label}, 0.7, 20, 1)`, () => pane.strike(v, 0.7, 20, 1), TypeError, /^x must be a number/]);
  }
  calls.push(['strike(0.7, null, 20, 1)', () => pane.strike(0.7, null, 20, 1), TypeError, /^y must be a number/]);
  calls.push(["strike(0.7, 0.7, '20', 1)", () => pane.strike(0.7, 0.7, '20', 1), TypeError, /velocity must be a number/]);
  calls.push(['strike(0.7, 0.7, 20, 1n)', () => pane.strike(0.7, 0.7, 20, 1n), TypeError, /seed must be a number, got a bigint/]);
  calls.push(["strike(0.7, 0.7, 20, '1')", () => pane.strike(0.7, 0.7, 20, '1'), TypeError, /seed must be a number/]);
  calls.push(['strike()', () => pane.strike(), TypeError, /^x must be a number, got undefined/]);
  calls.push(['strike(0.7, 0.7, -5, 1)', () => pane.strike(0.7, 0.7, -5, 1), Error, /velocity/]);
  calls.push(['strike(-1e-300, 0.7, 20, 1)', () => pane.strike(-1e-300, 0.7, 20, 1), Error, /off the pane/]);

  for (const [label, v] of notNumbers.slice(0, 6)) {
    calls.push([`shardMesh(${label})`, () => pane.shardMesh(v), TypeError, /index must be a number/]);
    calls.push([`fallenMesh(${label})`, () => pane.fallenMesh(v), TypeError, /index must be a number/]);
  }
  calls.push(['shardMesh(2 ** 32)', () => pane.shardMesh(2 ** 32), Error, /out of range/]);

  for (const [label, v] of notNumbers.slice(0, 6)) {
    calls.push([`knockOut(pane, ${label}, 0, 0)`, () => world.knockOut(pane, v, 0, 0), TypeError, /push x must be a number/]);
    calls.push([`dropFallen(pane, 0, 0, ${label})`, () => world.dropFallen(pane, 0, 0, v), TypeError, /push z must be a number/]);
  }
  calls.push(['knockOut(pane, 0, NaN, 0)', () => world.knockOut(pane, 0, NaN, 0), Error, /push y must be a finite number/]);

  // Pane arguments: anything but a Pane is a TypeError naming it (a freed
  // pane is wasm-bindgen's null-pointer Error, below).
  const notPanes = [
    ['42', 42],
    ["'pane'", 'pane'],
    ['{}', {}],
    ['null', null],
    ['undefined', undefined],
    ['a World', world],
    ['a PaneHandle', pane.__splitterHandle],
    ['a Proxy that throws', new Proxy({}, { get() { throw new Error('trap'); } })],
  ];
  for (const [label, v] of notPanes) {
    calls.push([`new World(${label})`, () => new World(v), TypeError, /^pane must be a Pane, got /]);
    calls.push([`world.sync(${label})`, () => world.sync(v), TypeError, /^pane must be a Pane, got /]);
  }
  for (const [label, v] of notPanes.slice(0, 6)) {
    calls.push([`knockOut(${label}, 0, 0, 0)`, () => world.knockOut(v, 0, 0, 0), TypeError, /^pane must be a Pane, got /]);
    calls.push([`dropFallen(${label}, 0, 0, 0)`, () => world.dropFallen(v, 0, 0, 0), TypeError, /^pane must be a Pane, got /]);
  }
  calls.push(['new World()', () => new World(), TypeError, /^pane must be a Pane, got undefined$/]);

  // World's options object and struck (issue 9).
  for (const [label, v] of [['42', 42], ["'onStrike'", 'onStrike'], ['true', true], ['[]', []], ['() => 0', () => 0]]) {
    calls.push([`new World(pane, ${label})`, () => new World(pane, v), TypeError, /^options must be an object \{ release, projectileMass, /]);
  }
  const badOptions = [
    [{ releas: 'onStrike' }, TypeError, /^options: unknown option 'releas' \(known: release, /],
    [{ [Symbol('s')]: 1 }, TypeError, /unknown option 'a symbol'/],
    [new Proxy({}, { ownKeys() { throw new Error('trap'); } }), TypeError, /^options must be a plain object/],
    [{ release: 42 }, TypeError, /^release must be a string, got the number 42/],
    [{ release: null }, TypeError, /^release must be a string, got null/],
    [{ release: 'on-strike' }, RangeError, /^release must be 'onStrike' or 'onKnockOut', got 'on-strike'/],
    [{ projectileMass: '0.1' }, TypeError, /^projectileMass must be a number, got the string '0.1'/],
    [{ projectileMass: null }, TypeError, /^projectileMass must be a number, got null/],
    [{ projectileMass: -1 }, RangeError, /^projectileMass = -1 is out of range: 0 to 1000 kg/],
    [{ projectileMass: NaN }, RangeError, /^projectileMass must be a finite number/],
    [{ projectileMass: Infinity }, RangeError, /^projectileMass must be a finite number/],
    [{ pushRadius: 0 }, RangeError, /^pushRadius = 0 is out of range/],
    [{ pushFraction: 2 }, RangeError, /^pushFraction = 2 is out of range: 0 to 1/],
    [{ convexParts: 1 }, TypeError, /^convexParts must be a boolean, got the number 1/],
    [{ shardContacts: 'yes' }, TypeError, /^shardContacts must be a boolean/],
    [{ floorGuard: new Boolean(true) }, TypeError, /^floorGuard must be a boolean, got a Boolean object/],
    [{ solverIterations: 2.5 }, RangeError, /^solverIterations must be a non-negative integer, got 2.5/],
    [{ solverIterations: 0 }, RangeError, /^solverIterations = 0 is out of range: 1 to 64/],
    [{ stabilizationIterations: -1 }, RangeError, /^stabilizationIterations must be a non-negative integer/],
    [{ pgsIterations: 0 }, RangeError, /^pgsIterations = 0 is out of range: 1 to 64/],
    [{ ccdSubsteps: 1e20 }, RangeError, /^ccdSubsteps = \d+ is out of range: 0 to 16/],
    [{ softCcd: -0.1 }, RangeError, /^softCcd = -0.1\d* is out of range/],
    [{ contactSkin: 1 }, RangeError, /^contactSkin = 1 is out of range: 0 to 0.01 m/],
    [{ contactClustering: 0 }, TypeError, /^contactClustering must be a boolean, got the number 0/],
    [{ lengthUnit: 0 }, RangeError, /^lengthUnit = 0 is out of range/],
    [{ sleepSpeed: 1e300 }, RangeError, /^sleepSpeed = \S+ is out of range: 0 to 10 m\/s/],
    [{ timeUntilSleep: -1 }, RangeError, /^timeUntilSleep = -1 is out of range/],
    [{ angularDamping: 5n }, TypeError, /^angularDamping must be a number, got a bigint/],
  ];
  for (const [options, kind, pattern] of badOptions) {
    let label;
    try {
      label = Object.keys(options).map((k) => `${k}: ${String(options[k])}`).join(', ');
    } catch {
      label = '';
    }
    label ||= 'a strange object';
    calls.push([`new World(pane, { ${label} })`, () => new World(pane, options), kind, pattern]);
  }
  for (const [label, v] of notPanes.slice(0, 6)) {
    calls.push([`struck(${label})`, () => world.struck(v), TypeError, /^pane must be a Pane, got /]);
  }
  calls.push(['struck(a pane never struck)', () => world.struck(new Pane(1.4, 1.4, 0.006)), RangeError, /has not been struck/]);
  calls.push(['struck(a pane of another size)', () => world.struck(new Pane(1, 1.4, 0.006)), RangeError, /world was made for a 1.4 × 1.4 × 0.006 m pane/]);
  calls.push(['struck(a freed pane)', () => world.struck(freed), Error, /null pointer/]);
  calls.push(["world.release = 1", () => { world.release = 1; }, TypeError, /^release must be a string, got the number 1/]);
  calls.push(["world.release = 'never'", () => { world.release = 'never'; }, RangeError, /^release must be 'onStrike' or 'onKnockOut'/]);
  calls.push(['dropFallen(a freed pane, 0, 0, 0)', () => world.dropFallen(freed, 0, 0, 0), Error, /null pointer/]);
  calls.push(['new World(a freed pane)', () => new World(freed), Error, /null pointer/]);
  calls.push(['a freed pane.strike(...)', () => freed.strike(0.1, 0.1, 20, 1), Error, /null pointer/]);
  return calls;
}

test('at least 50 malformed calls each throw cleanly, and a valid strike after each gives the same fracture', () => {
  const calls = malformedCalls();
  assert.ok(calls.length >= 50, `${calls.length} calls`);
  console.log(`${calls.length} malformed calls`);
  for (const [what, call, kind, pattern] of calls) {
    assert.throws(call, (e) => {
      assert.ok(e instanceof kind, `${what}: ${e} is not a ${kind.name}`);
      if (kind === Error || kind === RangeError) assert.ok(!(e instanceof TypeError), `${what}: a TypeError for a bad value`);
      assert.match(e.message, pattern, what);
      return true;
    }, what);
    assert.equal(validStrike(), reference, `after ${what}`);
  }
});

test('a TypeError says what it got', () => {
  const said = (fn) => {
    try {
      fn();
    } catch (e) {
      return e.message;
    }
    assert.fail('no throw');
  };
  assert.equal(said(() => new Pane('1', 1, 0.006)), "width must be a number, got the string '1'");
  assert.equal(said(() => new Pane(1, 1, 0.006, 42)), 'glass must be a string, got the number 42');
  assert.equal(
    said(() => new Pane(1, 1, 0.006, new String('tempered'))),
    'glass must be a string, got a String object (pass the primitive value)',
  );
  assert.equal(said(() => new Pane(true, 1, 0.006)), 'width must be a number, got the boolean true');
  assert.equal(said(() => new Pane(Symbol('s'), 1, 0.006)), 'width must be a number, got a symbol');
});

test('a Pane argument says what it got, and a pane passed to World stays live', () => {
  const pane = new Pane(1.4, 1.4, 0.006);
  const world = new World(pane);
  const said = (fn) => {
    try {
      fn();
    } catch (e) {
      assert.ok(e instanceof TypeError, `${e} is not a TypeError`);
      return e.message;
    }
    assert.fail('no throw');
  };
  assert.equal(said(() => world.sync(world)), 'pane must be a Pane, got an object of class World');
  assert.equal(said(() => new World(42)), 'pane must be a Pane, got the number 42');
  assert.equal(said(() => world.knockOut({}, 0, 0, 0)), 'pane must be a Pane, got an object');
  pane.strike(0.7, 0.7, 30, 1);
  const before = pane.fingerprint();
  for (let i = 0; i < 3; i += 1) world.sync(pane);
  assert.equal(world.dropFallen(pane, 0, 0, -1), 0);
  const loose = pane.looseCount();
  assert.ok(loose > 0);
  assert.equal(world.knockOut(pane, 0, 0, -1), loose);
  assert.equal(world.bodyCount(), loose);
  // The pane is still the caller's: it answers, and strikes again.
  assert.equal(pane.fallenCount(), loose);
  assert.equal(pane.looseCount(), 0);
  assert.equal(pane.fingerprint(), before);
  assert.ok(pane.strike(0.2, 0.2, 30, 2).broke);
  assert.notEqual(pane.fingerprint(), before);
  world.sync(pane);
  pane.free();
  world.free();
});

test('the glass may be undefined or null (annealed), or a string in any case', () => {
  assert.equal(new Pane(1, 1, 0.006, undefined).glass, 'annealed');
  assert.equal(new Pane(1, 1, 0.006, null).glass, 'annealed');
  assert.equal(new Pane(1, 1, 0.006, 'TEMPERED').glass, 'tempered');
  assert.equal(new Pane(0.01, 0.01, 0.0005).thickness, 0.0005);
});
