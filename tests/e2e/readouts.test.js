// Read-outs as MATLAB users read them (issue 14, item 4), in the browser: the Bode window of the
// two-mass plant (a rigid-body mode) reports the resonance peak and says that the gain is
// unbounded towards 0 rad/s; hovering the phase at the lowest frequency reads
// "m = 0.77: x = 1 rad/s, y = -180 deg" (curve: x, y with units) (the double integrator starts at -180 deg, as MATLAB
// draws it); the crossover table of the Table 5-1 loop, copied as text, lists every crossover's
// phase margin wrapped to (-180, 180] as allmargin does (Octave reference values, see
// tests/engine/lti_allmargin_test.cc).
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const path = require('node:path');
const harness = require('./harness.js');
const { startWorkbench, status, waitFrames, clickItem, openExample } = harness;

const artifacts = path.join(__dirname, 'artifacts');
let workbench;

before(async () => {
  workbench = await startWorkbench();
  fs.mkdirSync(artifacts, { recursive: true });
});
after(async () => { if (workbench) await workbench.close(); });

async function waitFor(page, pred, what, timeout = 60000) {
  const t0 = Date.now();
  for (;;) {
    const st = await status(page);
    if (pred(st)) return st;
    assert.ok(Date.now() - t0 < timeout, `timed out waiting for ${what}; log:\n${st.log.join('\n')}`);
    await waitFrames(page, 2);
  }
}

test('Bode read-outs of a plant with a rigid-body mode', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'two_mass.json');
  let st = await waitFor(page, (s) => /gain unbounded/.test((s.readouts || {}).bode || ''), 'the Bode read-out');
  assert.match(st.readouts.bode, /^resonance peak -\d+(\.\d+)? dB at 42\.\d+ rad\/s; gain unbounded towards 0 rad\/s$/);
  // The Study results window, where open, lies over the left of the Bode plot: closed through the
  // View menu.
  if (st.windows.includes('Study results')) {
    await clickItem(page, 'View');
    await clickItem(page, 'View>Study results');
    st = await waitFor(page, (s) => !s.windows.includes('Study results'), 'the results window to close', 10000);
  }
  // The phase panel: a log-frequency plot whose range reaches below -300 deg.
  const phase = st.plots.find((p) => p.x_log && !p.y_log && p.y[0] < -300 && p.y[1] > -200);
  assert.ok(phase, JSON.stringify(st.plots));
  const [x0, y0, x1, y1] = phase.area;
  const py = y0 + (phase.y[1] - -180) / (phase.y[1] - phase.y[0]) * (y1 - y0);
  await page.mouse.move(x0 / st.dpr, py / st.dpr);  // the first sample lies on the left edge
  st = await waitFor(page, (s) => s.hover !== '', 'a hover read-out', 10000);
  // The window draws the project's overlay (study bode_masses): curves named by their mass.
  const m = st.hover.match(/^m = [\d.]+: x = 1 rad\/s, y = (-?[\d.]+) deg$/);
  assert.ok(m, st.hover);
  assert.ok(Math.abs(Number(m[1]) + 180) < 0.01, st.hover);
  await page.screenshot({ path: path.join(artifacts, 'readouts_bode.png') });
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('crossover table: phase margins as allmargin, copied as text', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'two_mass_loop.json');
  await clickItem(page, 'Studies>loop_analysis>Run');
  await waitFor(page, (s) => s.log.some((l) => l.startsWith('study loop_analysis finished')), 'loop_analysis');
  await clickItem(page, 'Study results>crossovers');
  await clickItem(page, 'Study results>crossovers>Copy as text');
  const st = await waitFor(page, (s) => ((s.readouts || {}).clipboard || '').startsWith('crossover\t'), 'the copied table', 10000);
  const lines = st.readouts.clipboard.trim().split('\n').map((l) => l.split('\t'));
  assert.deepStrictEqual(lines[0], ['crossover', 'frequency [rad/s]', 'PM [deg] (allmargin, in (-180, 180])',
                                    'GM [dB]', 'delay margin [s]']);
  // GNU Octave from the transfer function (tests/engine/lti_allmargin_test.cc).
  const ref = [['gain', 8.1318480018, 42.7752994145, 0.0918081367415],
               ['gain', 41.2388867933, -40.9733562623, 0.135019777879],
               ['gain', 43.8187048364, -156.415039858, 0.0810892945213]];
  ref.forEach(([kind, w, pm, dm], i) => {
    const row = lines[1 + i];
    assert.strictEqual(row[0], kind);
    assert.ok(Math.abs(Number(row[1]) / w - 1) < 1e-8, row.join(' '));
    assert.ok(Math.abs(Number(row[2]) - pm) < 1e-6, row.join(' '));
    assert.strictEqual(row[3], '-');
    assert.ok(Math.abs(Number(row[4]) - dm) < 1e-8, row.join(' '));
  });
  const gm = lines[4];
  assert.strictEqual(gm[0], 'phase');
  assert.ok(Math.abs(Number(gm[1]) / 30.7032822445 - 1) < 1e-8 && Math.abs(Number(gm[3]) - 10.7697462906) < 1e-7, gm.join(' '));
  await page.screenshot({ path: path.join(artifacts, 'readouts_crossovers.png') });
  assert.deepStrictEqual(problems, []);
  await context.close();
});
