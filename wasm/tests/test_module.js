// The WebAssembly module of the explorer page (wasm/explorer_module.cpp) under node: the fast
// label's checks of the linear model against the paper's printed values (data/reference), and
// the section 8 run against the native `whipple simulate --integrator erk`.
// Environment: WHIPPLE_EXPLORER_MODULE (the module's .js), WHIPPLE_DATA_DIR (data/),
// WHIPPLE_EXECUTABLE (the native program).
'use strict';
const test = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const path = require('node:path');
const { execFileSync } = require('node:child_process');

const moduleReady = require(process.env.WHIPPLE_EXPLORER_MODULE)();
const reference = (name) =>
  JSON.parse(fs.readFileSync(path.join(process.env.WHIPPLE_DATA_DIR, 'reference', name), 'utf8'));

// The required threshold for every printed value, as tests/reference_data.hpp's
// kPrintedTolerance: 13 significant digits, absolute 1e-13 below 1 in magnitude (the paper
// prints about 15 digits and says its results may differ from the fifteenth digit on).
const kPrintedTolerance = 1e-13;
function expectPrinted(actual, printed, what) {
  const scale = Math.max(1, Math.abs(printed));
  assert.ok(Math.abs(actual - printed) <= kPrintedTolerance * scale, `${what}: ${actual} against the printed ${printed}`);
}

async function benchmark() {
  const m = await moduleReady;
  return { m, bicycle: m.builtinBicycleJson('benchmark') };
}

test('critical speeds of the benchmark bicycle against Table 2(a)', async () => {
  const { m, bicycle } = await benchmark();
  const speeds = JSON.parse(m.criticalSpeedsJson(bicycle, 'benchmark'));
  const table = reference('benchmark_table2a.json');
  for (const key of ['v_d', 'v_w', 'v_c']) expectPrinted(speeds[key], table[key], key);
});

test('eigenvalues of the benchmark bicycle against Table 2(b) and 2(c)', async () => {
  const { m, bicycle } = await benchmark();
  const weave = reference('benchmark_table2b.json').rows;
  const capsize = reference('benchmark_table2c.json').rows;
  // Rows where the paper prints a weave pair and single real capsize and castering roots.
  let checked = 0;
  for (let row = 0; row < weave.length; ++row) {
    const [v, re, im] = weave[row];
    const [v2, lambdaCapsize, lambdaCastering] = capsize[row];
    if (re === null || typeof lambdaCapsize !== 'number' || typeof lambdaCastering !== 'number') continue;
    assert.strictEqual(v2, v);
    const four = JSON.parse(m.eigenvaluesJson(bicycle, 'benchmark', JSON.stringify([v]))).eigenvalues[0];
    // Slots at v >= 0 (linear/eigen_analysis.hpp): 0, 1 the weave pair (Im > 0 first), 2 capsize, 3 castering.
    expectPrinted(four[0].re, re, `Re weave at v = ${v}`);
    expectPrinted(four[0].im, im, `Im weave at v = ${v}`);
    expectPrinted(four[2].re, lambdaCapsize, `capsize at v = ${v}`);
    expectPrinted(four[3].re, lambdaCastering, `castering at v = ${v}`);
    assert.deepStrictEqual(four.map((e) => e.mode), ['weave', 'weave', 'capsize', 'castering']);
    ++checked;
  }
  assert.ok(checked >= 5, `${checked} rows checked`);
});

// Every number of two JSON values within tolerance * max(1, |native|), their other values equal.
function expectClose(actual, native, tolerance, where) {
  if (typeof native === 'number') {
    assert.ok(Math.abs(actual - native) <= tolerance * Math.max(1, Math.abs(native)),
              `${where}: ${actual} against the native ${native}`);
  } else if (native !== null && typeof native === 'object') {
    assert.deepStrictEqual(Object.keys(actual), Object.keys(native), where);
    for (const key of Object.keys(native)) expectClose(actual[key], native[key], tolerance, `${where}.${key}`);
  } else {
    assert.strictEqual(actual, native, where);
  }
}

test('the section 8 run against the native simulate --integrator erk', async () => {
  const { m, bicycle } = await benchmark();
  const section8 = reference('benchmark_section8.json');
  const start = { speed: section8.initial.v, lean: section8.initial.phi, steer: section8.initial.delta,
                  lean_rate: section8.initial.phi_dot, steer_rate: section8.initial.delta_dot,
                  duration: section8.duration };
  const page = JSON.parse(m.runJson(bicycle, 'benchmark', JSON.stringify(start)));
  const native = JSON.parse(execFileSync(process.env.WHIPPLE_EXECUTABLE, [
    'simulate', '--integrator', 'erk', '--json', '--speed', `${start.speed}`, '--lean', `${start.lean}`,
    '--steer', `${start.steer}`, '--lean-rate', `${start.lean_rate}`, '--steer-rate', `${start.steer_rate}`,
    '--duration', `${start.duration}`], { encoding: 'utf8' }));
  for (const key of ['status', 'message', 'integrator', 'note']) assert.strictEqual(page[key], native[key], key);
  // The same code with another libm (emscripten's musl against glibc): sin, cos and sqrt may
  // differ in the last bit, which the run carries along; where such a difference flips one of
  // DOP853's accept/reject decisions the two runs part by up to the local error its tolerances
  // allow (rtol 1e-10, atol 1e-12). 1e-9 is ten times that.
  expectClose(page.final, native.final, 1e-9, 'final');
  expectClose(page.energy, native.energy, 1e-9, 'energy');
  assert.ok(Math.abs(page.steps - native.steps) <= 2, `steps ${page.steps} against the native ${native.steps}`);
  // The kept run's page data: the same run, its last sample at the run's end (the data's
  // times are written to 7 significant digits, docs/animation.md).
  const animation = JSON.parse(m.lastRunAnimationJson());
  assert.strictEqual(animation.status.status, page.status);
  const times = animation.samples.t;
  assert.ok(Math.abs(times[times.length - 1] - page.t_end) <= 5e-7 * page.t_end, `last sample ${times[times.length - 1]}`);
});

test('a bicycle the rules refuse is refused with the native message', async () => {
  const { m, bicycle } = await benchmark();
  const document = JSON.parse(bicycle);
  document.parameters.w = { value: -1, uncertainty: 0 };
  const file = path.join(fs.mkdtempSync(path.join(require('node:os').tmpdir(), 'whipple-')), 'refused.json');
  fs.writeFileSync(file, JSON.stringify(document));
  let nativeMessage = '';
  try {
    execFileSync(process.env.WHIPPLE_EXECUTABLE, ['speeds', '--bicycle', file], { encoding: 'utf8', stdio: 'pipe' });
  } catch (error) {
    assert.strictEqual(error.status, 2);
    nativeMessage = error.stderr.trim();
  }
  assert.strictEqual(`whipple: ${m.bicycleRefusal(JSON.stringify(document), file)}`, nativeMessage);
  const answer = JSON.parse(m.criticalSpeedsJson(JSON.stringify(document), file));
  assert.strictEqual(answer.status, 'refused');
});
