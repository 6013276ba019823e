// Eigenstructure assignment in the browser (issue 15, UI): the 5-dof example of thesis B
// Tables 2.2-2.3 runs its assign_passive study; the Assignment tab reads 50 and 60 Hz with
// cosines 1.00000 and the progress over lambda (11 homotopy steps, the last at lambda = 1); a
// target frequency typed into the Assignment specification panel is applied (one undo step) and
// the rerun's obtained frequency follows it. State is read from window.ewStatus() (read-outs,
// jobs, undo), not from pixels.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const path = require('node:path');
const harness = require('./harness.js');
const { startWorkbench, status, waitFrames, clickItem, openExample } = harness;

const artifacts = path.join(__dirname, 'artifacts');
const kPanel = 'Assignment specification';
let workbench;

before(async () => {
  workbench = await startWorkbench();
  fs.mkdirSync(artifacts, { recursive: true });
});
after(async () => { if (workbench) await workbench.close(); });

// Polls the status until `pred` holds; `seen` (optional) collects every status on the way.
async function waitFor(page, pred, what, timeout = 60000, seen = null) {
  const t0 = Date.now();
  for (;;) {
    const st = await status(page);
    if (seen) seen.push(st);
    if (pred(st)) return st;
    assert.ok(Date.now() - t0 < timeout, `timed out waiting for ${what}; log:\n${st.log.join('\n')}`);
    await waitFrames(page, 1);
  }
}

// Holds the keys down for one frame (ImGui 1.86 reads key states once per frame).
async function press(page, combo) {
  const keys = combo.split('+');
  const drawn = (await status(page)).frames_drawn;
  for (const k of keys) await page.keyboard.down(k);
  await page.waitForFunction((n) => window.ewStatus().frames_drawn > n, drawn, { polling: 'raf' });
  for (const k of keys.reverse()) await page.keyboard.up(k);
  await waitFrames(page, 3);
}

const finished = (st, n) => st.log.filter((l) => l.startsWith('study partial finished')).length >= n;
const readout = (st, key) => (st.readouts || {})[key] || '';

// Runs the study from the Project panel; returns the stages its job reported while it ran.
async function run(page, n) {
  const seen = [];
  await clickItem(page, 'Studies>partial>Run');
  await waitFor(page, (s) => finished(s, n), `run ${n} of the study`, 120000, seen);
  return seen.flatMap((s) => s.jobs.filter((j) => j.name === 'partial').map((j) => j.stage));
}

test('assign_passive: result tab, progress over lambda, a target edited in the panel and rerun', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1600, height: 1000 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'partial_5dof.json');

  const stages = await run(page, 1);
  // Every stage the job showed live is the study's (assembly, then per homotopy step).
  for (const s of stages) assert.match(s, /^(|assembly|homotopy|start \d+ of 1: homotopy lambda = [01]\.\d{3}, cost .*|done)$/);
  await clickItem(page, 'Study results>Assignment');
  let st = await waitFor(page, (s) => readout(s, 'Assignment').startsWith('target 1:'), 'the Assignment tab', 10000);
  // Thesis B Table 2.3: 50.00 and 60.00 Hz assigned with cosines 1.0000 on dofs 1, 3, 5;
  // N_lambda = 11 steps, the history the workbench showed live.
  assert.match(readout(st, 'Assignment'),
               /^target 1: 50\.0000 Hz, cosine 1\.00000; target 2: 60\.0000 Hz, cosine 1\.00000; progress: 11 homotopy steps, last: start 1 of 1: homotopy lambda = 1\.000, cost /);
  await page.screenshot({ path: path.join(artifacts, 'assign_result.png') });

  if (!st.windows.includes(kPanel)) {
    await clickItem(page, 'View');
    await clickItem(page, `View>${kPanel}`);
  }
  st = await waitFor(page, (s) => readout(s, `${kPanel}>targets`) !== '', 'the panel', 10000);
  assert.strictEqual(readout(st, `${kPanel}>targets`), 'mode 1: 50 Hz; mode 2: 60 Hz');
  const undo = st.undo;
  await clickItem(page, `${kPanel}>targets[0].frequency_hz`);
  await press(page, 'Control+A');
  await page.keyboard.type('52');
  await press(page, 'Enter');
  st = await waitFor(page, (s) => s.undo === undo + 1, 'the edit applied as one undo step', 10000);
  assert.strictEqual(readout(st, `${kPanel}>targets`), 'mode 1: 52 Hz; mode 2: 60 Hz');
  assert.strictEqual(st.errors, 0, st.log.join('\n'));

  await run(page, 2);
  await clickItem(page, 'Study results>Assignment');
  st = await waitFor(page, (s) => /^target 1: 5[12]\.\d{4} Hz/.test(readout(s, 'Assignment')), 'the rerun result', 10000);
  const f1 = Number(readout(st, 'Assignment').match(/^target 1: ([\d.]+) Hz/)[1]);
  assert.ok(Math.abs(f1 - 52) < 0.005, readout(st, 'Assignment'));  // the obtained frequency follows
  const f2 = Number(readout(st, 'Assignment').match(/target 2: ([\d.]+) Hz/)[1]);
  assert.ok(Math.abs(f2 - 60) < 0.005, readout(st, 'Assignment'));  // the other target stays assigned
  assert.match(readout(st, `${kPanel}>result`), /^target 1: 5[12]\.\d{4} Hz/);
  await page.screenshot({ path: path.join(artifacts, 'assign_rerun.png') });
  assert.deepStrictEqual(problems, []);
  await context.close();
});
