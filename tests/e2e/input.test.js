// Browser end-to-end test of the mouse wheel (issue 14, item 1): one notch of the browser's
// wheel, in pixels (Chromium: deltaY = 100) or in lines (Firefox: deltaMode 1, deltaY = 3), is
// one notch of the native build, in the native direction: over a plot it zooms the x range by
// 1/0.85 = 1.18 (ui/plot/plot.cc), notch down zooms out; over a window it scrolls by ImGui's step
// (5 font sizes, about 4 lines of text). The plot's range and the windows' scroll positions come
// from window.ewStatus() (ui/ui_probes.h), not from pixels.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const harness = require('./harness.js');
const { startWorkbench, status, waitFrames } = harness;

let workbench;
before(async () => { workbench = await startWorkbench(); });
after(async () => { if (workbench) await workbench.close(); });

// The per-notch zoom of ui/plot/plot.cc is 1/0.85 = 1.176; the issue asks for [1.1, 1.5].
const kNotchFactor = [1.1, 1.5];

async function waitFor(page, what, pick, frames = 120) {
  for (let i = 0; i < frames; i++) {
    const v = pick(await status(page));
    if (v) return v;
    await waitFrames(page, 1);
  }
  assert.fail(`timed out waiting for ${what}`);
}

// A WheelEvent as Firefox sends it (deltaMode 1 = lines), at a point of the canvas in CSS pixels.
async function lineWheel(page, x, y, lines) {
  await page.evaluate(({ x, y, lines }) => {
    document.getElementById('canvas').dispatchEvent(new WheelEvent('wheel', {
      deltaY: lines, deltaMode: 1, clientX: x, clientY: y, bubbles: true, cancelable: true }));
  }, { x, y, lines });
}

test('the wheel zooms a plot by one step per notch, in the native direction', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  const bode = () => waitFor(page, 'the Bode plot', (st) => st.plots.find((p) => p.x_log));
  const decades = (p) => Math.log10(p.x[1]) - Math.log10(p.x[0]);
  const p0 = await bode();
  const dpr = (await status(page)).dpr;
  const cx = (p0.area[0] + p0.area[2]) / 2 / dpr, cy = (p0.area[1] + p0.area[3]) / 2 / dpr;
  await page.mouse.move(cx, cy);
  await waitFrames(page, 4);

  // Each step: the wheel input, then the span of decades shown before and after.
  const steps = [
    ['one pixel notch down (deltaY +100)', () => page.mouse.wheel(0, 100), 'out'],
    ['one pixel notch up (deltaY -100)', () => page.mouse.wheel(0, -100), 'in'],
    ['one line notch down (deltaY +3, deltaMode 1)', () => lineWheel(page, cx, cy, 3), 'out'],
    ['one line notch up (deltaY -3, deltaMode 1)', () => lineWheel(page, cx, cy, -3), 'in'],
  ];
  let before = decades(await bode());
  const start = before;
  for (const [what, wheel, direction] of steps) {
    await wheel();
    await waitFrames(page, 4);
    const p = await bode();
    const now = decades(p);
    // Native: notch down (GLFW −1) zooms out, notch up zooms in.
    const factor = direction === 'out' ? now / before : before / now;
    assert.ok(factor >= kNotchFactor[0] && factor <= kNotchFactor[1],
      `${what}: span ${before.toFixed(6)} -> ${now.toFixed(6)} decades (x ${p.x[0]}..${p.x[1]} rad/s), ` +
      `zoom ${direction} by ${factor}`);
    before = now;
  }
  // Out and in again by the same factor about the same point: back where it started.
  assert.ok(Math.abs(before - start) / start < 1e-9, `${start} -> ${before}`);

  // A touchpad's small pixel delta zooms a little, in the direction of its sign (down: out).
  await page.mouse.wheel(0, 10);
  await waitFrames(page, 4);
  const small = decades(await bode()) / before;
  assert.ok(small > 1.0 && small < 1.05, `deltaY +10 px zoomed the span by ${small}`);
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('the wheel scrolls a window by one step (about 4 lines) per notch, in the native direction', async () => {
  // Tall enough that the Log's scroll step is 5 font sizes, not 0.67 of its height.
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  // 30 log lines: rejected uploads through the page's own entry point (the project is kept).
  await page.evaluate(() => {
    for (let i = 0; i < 30; i++)
      Module.ccall('ew_open_text', 'number', ['string', 'string'], [`bad${i}.json`, '{']);
  });
  await waitFrames(page, 6);
  const logWindow = (st) => {
    const name = Object.keys(st.scroll.windows).find((n) => n.startsWith('Log/'));
    return name && { name, ...st.scroll.windows[name], line_height: st.scroll.line_height, dpr: st.dpr };
  };
  const w0 = await waitFor(page, 'a scrollable Log', logWindow);
  // The log follows its end.
  assert.ok(Math.abs(w0.scroll_y - w0.scroll_max_y) <= 1, JSON.stringify(w0));
  assert.ok(w0.scroll_max_y > 3 * w0.wheel_step, JSON.stringify(w0));
  const lines = w0.wheel_step / w0.line_height;
  assert.ok(lines >= 2.5 && lines <= 4.5, `ImGui's step is ${lines} lines`);
  const cx = (w0.rect[0] + w0.rect[2]) / 2 / w0.dpr, cy = (w0.rect[1] + w0.rect[3]) / 2 / w0.dpr;
  await page.mouse.move(cx, cy);
  await waitFrames(page, 4);

  const steps = [
    ['one pixel notch up (deltaY -100)', () => page.mouse.wheel(0, -100), -1],
    ['one line notch up (deltaY -3, deltaMode 1)', () => lineWheel(page, cx, cy, -3), -1],
    ['one pixel notch down (deltaY +100)', () => page.mouse.wheel(0, 100), +1],
    ['one line notch down (deltaY +3, deltaMode 1)', () => lineWheel(page, cx, cy, 3), +1],
  ];
  let y = w0.scroll_y;
  for (const [what, wheel, sign] of steps) {
    await wheel();
    await waitFrames(page, 4);
    const w = logWindow(await status(page));
    const moved = w.scroll_y - y;
    // Native: notch up (GLFW +1) shows earlier lines (scroll_y decreases) by one step.
    assert.ok(Math.abs(moved - sign * w0.wheel_step) <= 1,
      `${what}: scrolled ${moved} px (${(moved / w0.line_height).toFixed(2)} lines), ` +
      `expected ${sign * w0.wheel_step} px (${(sign * lines).toFixed(2)} lines)`);
    y = w.scroll_y;
  }
  assert.ok(Math.abs(y - w0.scroll_y) <= 1, `${w0.scroll_y} -> ${y}`);
  assert.deepStrictEqual(problems, []);
  await context.close();
});
