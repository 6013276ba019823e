// Browser end-to-end test of what a user of the browser build sees (issue 14, items 6 and 7):
// no ImGui demo window in the menus of a Release build; the views' internal study names ("__bode_
// view") never in the log or a window; combos wide enough for their text at device scale 2; a
// study that names Ipopt, absent from this build, is marked before it runs and switched to NLopt
// SLSQP in one click, which then solves it and keeps the change in the project.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const harness = require('./harness.js');
const { startWorkbench, status, waitFrames, clickItem, openExample, decodePng } = harness;

let workbench;
before(async () => { workbench = await startWorkbench(); });
after(async () => { if (workbench) await workbench.close(); });

async function waitFor(page, what, pick, frames = 600) {
  for (let i = 0; i < frames; i++) {
    const v = pick(await status(page));
    if (v) return v;
    await waitFrames(page, 1);
  }
  assert.fail(`timed out waiting for ${what}: ${JSON.stringify((await status(page)).log.slice(-5))}`);
}

test('Release build: no ImGui demo in the View menu', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await clickItem(page, 'View');
  const st = await status(page);
  assert.ok(st.items['View>Log'], Object.keys(st.items).join(', '));
  assert.strictEqual(st.debug_build, false, 'the e2e tests run on the Release page (make web-app)');
  assert.strictEqual(Boolean(st.items['View>ImGui demo']), st.debug_build, Object.keys(st.items).join(', '));
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('internal study names are never shown: the Bode view job is "bode view"', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  // The large finite-element model computes its Bode view on request, off the UI thread, with
  // the Solver progress panel showing it and its Cancel button.
  await openExample(page, 'block_with_hole.json');
  await clickItem(page, 'Bode plot>Compute');
  const job = await waitFor(page, 'the Bode view job', (st) => st.jobs.find((j) => j.name === '__bode_view'), 200);
  assert.strictEqual(job.label, 'bode view');
  await clickItem(page, 'Solver progress>__bode_view>Cancel');
  const st = await waitFor(page, 'the cancel', (s) => s.log.some((l) => l === 'cancel requested for bode view') &&
                                                      s.jobs.length === 0 && s, 1200);
  for (const l of st.log) assert.ok(!l.includes('__'), `log line shows an internal name: ${l}`);
  for (const w of st.windows) assert.ok(!w.includes('__'), `window title: ${w}`);
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('combos fit their text at device scale 2 ("displacement", not "displac")', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 2 });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  const st = await waitFor(page, 'the Bode output combo', (s) => s.items['Bode plot>output'] && s);
  assert.strictEqual(st.dpr, 2);
  for (const key of ['Bode plot>input', 'Bode plot>output']) {
    const r = st.items[key];  // the combo and its label, device pixels
    const shot = decodePng(await page.screenshot({ clip: { x: r[0] / 2, y: r[1] / 2, width: (r[2] - r[0]) / 2,
                                                          height: (r[3] - r[1]) / 2 } }));
    // The preview text is clipped at the arrow button: the first bluish pixel of the middle row
    // (ImGuiCol_Button of the light style).
    const px = (x, y) => shot.pixels.subarray((y * shot.width + x) * shot.channels, (y * shot.width + x) * shot.channels + 3);
    let arrowLeft = -1;
    for (let x = 0; x < shot.width && arrowLeft < 0; x++) {
      const [red, , blue] = px(x, shot.height >> 1);
      if (blue > red + 40) arrowLeft = x;
    }
    assert.ok(arrowLeft > 0, `${key}: no arrow button in ${shot.width}x${shot.height}`);
    let lastInk = -1;
    for (let y = 0; y < shot.height; y++)
      for (let x = 0; x < arrowLeft; x++) {
        const i = (y * shot.width + x) * shot.channels;
        if (shot.pixels[i] + shot.pixels[i + 1] + shot.pixels[i + 2] < 300) lastInk = Math.max(lastInk, x);
      }
    assert.ok(lastInk > 10, `${key}: no text found in ${shot.width}x${shot.height}`);
    // A cut text runs up to the clip edge; a fitted one ends a frame padding (8 px at scale 2) before it.
    assert.ok(lastInk <= arrowLeft - 5, `${key}: text reaches x = ${lastInk} of ${arrowLeft} (cut)`);
  }
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('a study that needs Ipopt is marked before it runs and switched to SLSQP in one click', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'optimization_reference.json');
  let st = await waitFor(page, 'the Studies table', (s) => s.items['Studies>hs071_slsqp>Run'] && s);
  assert.ok(st.items['Studies>hs071_ipopt>needs Ipopt'], Object.keys(st.items).join(', '));
  assert.ok(st.items['Studies>hs071_ipopt>Use NLopt SLSQP'], Object.keys(st.items).join(', '));
  assert.ok(!st.items['Studies>hs071_ipopt>Run'], 'no Run button for a study this build cannot run');
  assert.ok(!st.log.some((l) => l.includes('not available')), st.log.join('\n'));

  const saved = await page.evaluate(() => window.ewSaved);
  await clickItem(page, 'Studies>hs071_ipopt>Use NLopt SLSQP');
  st = await waitFor(page, 'hs071_ipopt to finish', (s) => s.log.some((l) => /^study hs071_ipopt (finished|error)/.test(l)) && s);
  assert.ok(st.log.includes('applied new settings to study hs071_ipopt'), st.log.join('\n'));
  assert.ok(st.log.some((l) => l.startsWith('study hs071_ipopt finished')), st.log.join('\n'));
  const report = st.log.find((l) => l.startsWith('hs071_ipopt: NLopt SLSQP: solved'));
  assert.ok(report, st.log.join('\n'));
  const cost = Number(report.match(/cost ([-0-9.e+]+)/)[1]);
  // Hock & Schittkowski no. 71: f* = 17.014017289; the report prints 9 significant digits.
  assert.ok(Math.abs(cost - 17.014017289152) < 1e-6, report);
  assert.strictEqual(st.errors, 0, st.log.join('\n'));
  st = await waitFor(page, 'the Run button back', (s) => s.items['Studies>hs071_ipopt>Run'] && s);
  assert.ok(!st.items['Studies>hs071_ipopt>needs Ipopt']);

  // The change is the project's: autosaved, and in the saved file.
  await page.waitForFunction((n) => window.ewSaved > n, saved, { timeout: 10000 });
  await clickItem(page, 'File');
  const [json] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }), clickItem(page, 'File>Save')]);
  const project = JSON.parse(fs.readFileSync(await json.path(), 'utf8'));
  const study = project.studies.find((s) => s.name === 'hs071_ipopt');
  assert.strictEqual(study.settings.solver, 'NLopt SLSQP');
  assert.deepStrictEqual(problems, []);
  await context.close();
});
