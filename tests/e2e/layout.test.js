// Browser end-to-end test of issue 14, items 2 and 3: the workbench's tiled layout (the
// structure editor and the mode shapes of five_dof.json open side by side, fully visible, at
// 1280x800 and 1920x1080; View on an open window raises and focuses it instead of closing it)
// and the structure editor's messages (a mass error is drawn under its row across the table; on
// block_with_hole.json the hover hint over a node a study refuses names the study and the
// reason, and the click gets the same message). Screenshots go to tests/e2e/artifacts/.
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

after(async () => {
  if (workbench) await workbench.close();
});

const openWorkbench = (context) => harness.openWorkbench(context, workbench.baseUrl);

// The open windows' screen rectangles [x0, y0, x1, y1] (framebuffer pixels) by title.
function windowRects(st) {
  const out = {};
  for (const [k, r] of Object.entries(st.items)) if (k.startsWith('Window>')) out[k.slice(7)] = r;
  return out;
}

const overlap = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];

async function openView(page, title) {
  await clickItem(page, 'View');
  await clickItem(page, `View>${title}`);
}

// Clicks at a framebuffer point (the items are in framebuffer pixels, the mouse in CSS pixels).
async function clickAt(page, st, x, y, { hoverOnly = false } = {}) {
  await page.mouse.move(x / st.dpr, y / st.dpr);
  await waitFrames(page, 4);
  if (hoverOnly) return;
  await page.mouse.down();
  await waitFrames(page, 2);
  await page.mouse.up();
  await waitFrames(page, 3);
}

for (const [width, height] of [[1280, 800], [1920, 1080]]) {
  test(`the structure editor and the mode shapes open side by side, fully visible, at ${width}x${height}`, async () => {
    const context = await workbench.browser.newContext({ viewport: { width, height } });
    const { page, problems } = await openWorkbench(context);
    await openExample(page, 'five_dof.json');
    await openView(page, 'Structure editor');
    await openView(page, 'Mode shapes');
    await page.mouse.move(2, height - 2);
    await waitFrames(page, 6);
    const st = await status(page);
    assert.deepStrictEqual(st.framebuffer, [width, height]);
    for (const w of ['Project', 'Bode plot', 'Mode shapes', 'Structure editor', 'Log'])
      assert.ok(st.windows.includes(w), `${w} not open: ${st.windows.join(', ')}`);
    const rects = windowRects(st);
    for (const w of ['Structure editor', 'Mode shapes', 'Bode plot']) {
      const r = rects[w];
      assert.ok(r, `no rectangle for ${w}: ${Object.keys(rects).join(', ')}`);
      assert.ok(r[0] >= 0 && r[1] >= 0 && r[2] <= width && r[3] <= height, `${w} leaves the screen: ${r}`);
      assert.ok(r[2] - r[0] > 300 && r[3] - r[1] > 200, `${w} too small: ${r}`);
    }
    // No window covers another: the editor and its effect (mode shapes, Bode plot) side by side.
    const names = Object.keys(rects);
    for (const a of names)
      for (const b of names)
        if (a < b) assert.ok(!overlap(rects[a], rects[b]), `${a} ${rects[a]} overlaps ${b} ${rects[b]}`);
    await page.screenshot({ path: path.join(artifacts, `layout_${width}x${height}.png`) });
    assert.deepStrictEqual(problems, []);
    await context.close();
  });
}

test('View on an open window raises and focuses it instead of closing it', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await openWorkbench(context);
  await openExample(page, 'five_dof.json');
  await openView(page, 'Structure editor');
  let st = await status(page);
  const editor = windowRects(st)['Structure editor'];
  // Focus another window (a click on the Bode plot's title bar), then choose the editor again.
  const bode = windowRects(st)['Bode plot'];
  await clickAt(page, st, (bode[0] + bode[2]) / 2, bode[1] + 8);
  st = await status(page);
  assert.ok(st.items['Focused>Bode plot'], Object.keys(st.items).filter((k) => k.startsWith('Focused>')).join(', '));
  await openView(page, 'Structure editor');
  await waitFrames(page, 3);
  st = await status(page);
  assert.ok(st.windows.includes('Structure editor'), `closed: ${st.windows.join(', ')}`);
  assert.ok(st.items['Focused>Structure editor'], Object.keys(st.items).filter((k) => k.startsWith('Focused>')).join(', '));
  assert.deepStrictEqual(windowRects(st)['Structure editor'], editor);  // raised where it was
  // View > Reset layout keeps every window open and tiled.
  await openView(page, 'Reset layout');
  st = await status(page);
  assert.ok(st.windows.includes('Structure editor'));
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('a mass error is drawn under its row, across the table', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await openWorkbench(context);
  await openExample(page, 'five_dof.json');
  await openView(page, 'Structure editor');
  let st = await status(page);
  const field = st.items['Structure editor>model.network.masses[0].mass'];
  const next = st.items['Structure editor>model.network.masses[1].mass'];
  assert.ok(field && next, Object.keys(st.items).filter((k) => k.startsWith('Structure editor>')).join(', '));
  await clickAt(page, st, field[0] + 3, (field[1] + field[3]) / 2);  // the caret before "1.34"
  await page.keyboard.type('-');
  await waitFrames(page, 4);
  st = await status(page);
  const msg = st.items['Structure editor>message'];
  assert.ok(msg, 'no message drawn');
  const fieldNow = st.items['Structure editor>model.network.masses[0].mass'];
  const nextNow = st.items['Structure editor>model.network.masses[1].mass'];
  // Under row 0 and above row 1, from the first column, on one line of more than 200 px.
  assert.ok(msg[1] >= fieldNow[3] && msg[3] <= nextNow[1], `message ${msg}, field ${fieldNow}, next row ${nextNow}`);
  assert.ok(msg[0] < fieldNow[0] - 50, `message starts at ${msg[0]}, the mass field at ${fieldNow[0]}`);
  assert.ok(msg[2] - msg[0] > 200 && msg[3] - msg[1] < 2 * 15 * st.dpr, `message rect ${msg}`);
  await page.mouse.move(2, 790);
  await waitFrames(page, 4);
  await page.screenshot({ path: path.join(artifacts, 'mass_error_after.png') });
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('the block hint over a node a study refuses names the study and the reason', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await openWorkbench(context);
  await openExample(page, 'block_with_hole.json');
  await openView(page, 'Structure editor');
  await waitFrames(page, 4);
  let st = await status(page);
  const block = st.items['Structure editor>model.block'];  // the 0.6 x 0.3 m block's picture
  assert.ok(block, Object.keys(st.items).filter((k) => k.startsWith('Structure editor>')).join(', '));
  const at = (x, y) => [block[0] + (x / 0.6) * (block[2] - block[0]), block[3] - (y / 0.3) * (block[3] - block[1])];

  // Near (0.3, 0.29) m: solid at every Hy the studies sample; the hint says where the sensor goes.
  await clickAt(page, st, ...at(0.3, 0.29), { hoverOnly: true });
  st = await status(page);
  const ok = st.texts['Structure editor>hint'] || '';
  assert.match(ok, /^node \(100, \d+\) at x = 0\.3 m, y = 0\.2\d+ m\nclick: the sensor \(u\) goes here$/);

  // Near (0.3, 0.2) m: solid at Hy = 5 %, inside the hole at pdss_frequency's Hy = 85 %.
  await clickAt(page, st, ...at(0.3, 0.2), { hoverOnly: true });
  st = await status(page);
  const hint = st.texts['Structure editor>hint'] || '';
  const lead = 'the sensor (u) cannot go here: study "pdss_frequency" (pdss) refuses it: ';
  assert.ok(hint.includes(lead), hint);
  const message = hint.slice(hint.indexOf(lead) + lead.length);
  assert.match(message, /^studies\[2\]\.settings\.parameters\.sensor_at: expected a node of the solid, not inside the hole, got \[0\.3, 0\.\d+\]$/);
  await page.screenshot({ path: path.join(artifacts, 'sensor_hint_after.png') });

  // The click is refused with the very message the hint gave.
  await clickAt(page, st, ...at(0.3, 0.2));
  st = await status(page);
  assert.ok(st.log.includes(`error: edit not applied: ${message}`), st.log.join('\n'));
  assert.deepStrictEqual(problems, []);
  await context.close();
});
