// The explorer page's WebAssembly module under node, its parts timed apart: the section 8 run
// (runJson: the run and its summary), the run's animation page data (lastRunAnimationJson),
// JSON.parse of those data and JSON.stringify back (a round trip the page does not make), and the 201-speed eigenvalue sweep of the page's Figure 3
// (eigenvaluesJson). Not a Google Benchmark: the work is node's WebAssembly.
//
//   WHIPPLE_EXPLORER_MODULE=build-wasm/wasm/whipple_explorer.js node benchmarks/explore_module_time.js
//
// Prints the median and the fastest of 20 calls of each, performance.now() around each.
'use strict';
const path = require('node:path');
const { performance } = require('node:perf_hooks');

function timed(what, call) {
  const times = [];
  for (let i = 0; i < 20; ++i) {
    const t0 = performance.now();
    call();
    times.push(performance.now() - t0);
  }
  times.sort((a, b) => a - b);
  console.log(`${what}: median ${times[10].toFixed(2)} ms (min ${times[0].toFixed(2)})`);
}

require(path.resolve(process.env.WHIPPLE_EXPLORER_MODULE))().then((m) => {
  const bicycle = m.builtinBicycleJson('benchmark');
  const start = JSON.stringify({ speed: 4.6, lean_rate: 0.5, duration: 5 });
  timed('the run and its summary (runJson)', () => m.runJson(bicycle, 'benchmark', start));
  timed('its page data (lastRunAnimationJson)', () => m.lastRunAnimationJson());
  const data = m.lastRunAnimationJson();
  timed(`JSON.parse of the page data (${data.length} characters)`, () => JSON.parse(data));
  const parsed = JSON.parse(data);
  timed('JSON.stringify of them back', () => JSON.stringify(parsed));
  const speeds = JSON.stringify(Array.from({ length: 201 }, (_, i) => 10 * i / 200));
  timed('Figure 3, 201 speeds (eigenvaluesJson)', () => m.eigenvaluesJson(bicycle, 'benchmark', speeds));
});
