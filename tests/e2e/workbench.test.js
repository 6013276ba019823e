// Browser end-to-end test: serves build/web on 127.0.0.1, drives Debian's Chromium with
// playwright-core, opens an example through the File menu, opens Help > About, checks that the
// canvas shows non-uniform pixels, that bad input is reported while the project is kept, that the
// open project survives a reload (IndexedDB autosave), and that the console stayed free of errors.
// A second test runs a long study on a worker thread: the page keeps drawing frames, progress is
// reported, and Cancel stops the study.
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const path = require('node:path');
const harness = require('./harness.js');
const { root, startWorkbench, status, waitFrames, clickItem, openExample, decodePng } = harness;

const artifacts = path.join(__dirname, 'artifacts');

let workbench;  // { baseUrl, browser, close }

function distinctColours(img) {
  const seen = new Set();
  for (let i = 0; i < img.pixels.length; i += img.channels * 7)
    seen.add((img.pixels[i] << 16) | (img.pixels[i + 1] << 8) | img.pixels[i + 2]);
  return seen.size;
}

before(async () => {
  workbench = await startWorkbench();
  fs.mkdirSync(artifacts, { recursive: true });
});

after(async () => {
  if (workbench) await workbench.close();
});

const openWorkbench = (context) => harness.openWorkbench(context, workbench.baseUrl);

test('workbench loads, menus work, bad input is reported, project survives reload', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const { page, problems } = await openWorkbench(context);
  await waitFrames(page, 5);
  let st = await status(page);
  assert.strictEqual(st.project, 'Two-mode flexible structure');
  assert.deepStrictEqual(st.framebuffer, [1280, 800]);

  // An idle page draws at 2 frames per second (web/main.cc), not at every animation frame, and
  // draws every frame again as soon as the user acts.
  await page.waitForTimeout(1500);
  const idle0 = (await status(page)).frames_drawn;
  await page.waitForTimeout(2000);
  const idle1 = (await status(page)).frames_drawn;
  assert.ok(idle1 - idle0 <= 6, `${idle1 - idle0} frames drawn in 2 s of idling`);
  await page.mouse.move(640, 400);
  await page.mouse.move(650, 410);
  await waitFrames(page, 5);
  const active = (await status(page)).frames_drawn;
  assert.ok(active - idle1 >= 4, `${active - idle1} frames drawn in the 5 animation frames after a mouse move`);

  // File > Open example > statespace_bode.json through the menus.
  await openExample(page, 'statespace_bode.json');

  // Help > About opens the About window.
  await clickItem(page, 'Help');
  await clickItem(page, 'Help>About eigenwork');
  st = await status(page);
  assert.ok(st.windows.includes('About eigenwork'), st.windows.join(', '));

  // Export PNG of the Bode view arrives as a download of a real PNG image.
  const [png] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }),
                                   clickItem(page, 'Bode plot>Export PNG')]);
  assert.strictEqual(png.suggestedFilename(), 'bode_view_bode.png');
  const pngPath = path.join(artifacts, 'exported_bode.png');
  await png.saveAs(pngPath);
  const exported = decodePng(fs.readFileSync(pngPath));
  assert.ok(exported.width > 300 && exported.height > 200, `exported ${exported.width}x${exported.height}`);
  assert.ok(distinctColours(exported) > 10);

  // File > Save (download) offers the project as JSON that parses back.
  await clickItem(page, 'File');
  const [json] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }),
                                    clickItem(page, 'File>Save')]);
  const saved = JSON.parse(fs.readFileSync(await json.path(), 'utf8'));
  assert.strictEqual(saved.eigenwork, 1);
  assert.strictEqual(saved.name, 'Two-mode flexible structure');

  // The canvas shows a real picture (menu, panels, the Bode plot), not a uniform colour.
  const shot = await page.screenshot({ path: path.join(artifacts, 'workbench.png') });
  const img = decodePng(shot);
  assert.strictEqual(img.width, 1280);
  assert.ok(distinctColours(img) > 50, `only ${distinctColours(img)} colours on screen`);

  // Bad input through the upload path: reported with its JSON path, the open project is kept.
  const errorsBefore = st.errors;
  await page.setInputFiles('#upload', { name: 'broken.json', mimeType: 'application/json',
    buffer: Buffer.from('{"eigenwork": 1, "name": "broken", "model": {"type": "statespace", "A": [[1, 2]]}}') });
  await page.waitForFunction((n) => window.ewStatus().errors > n, errorsBefore, { timeout: 10000 });
  st = await status(page);
  assert.strictEqual(st.project, 'Two-mode flexible structure');
  assert.ok(st.log.some((l) => l.includes('model.A: expected a square matrix')), st.log.join('\n'));

  // A valid upload replaces the project and is autosaved; it survives a reload.
  const edited = JSON.parse(fs.readFileSync(path.join(root, 'assets', 'examples', 'statespace_bode.json'), 'utf8'));
  edited.name = 'Edited in the browser';
  const savedBefore = await page.evaluate(() => window.ewSaved);
  await page.setInputFiles('#upload', { name: 'edited.json', mimeType: 'application/json',
    buffer: Buffer.from(JSON.stringify(edited)) });
  await page.waitForFunction((n) => window.ewSaved > n, savedBefore, { timeout: 10000 });
  await page.reload();
  await page.waitForFunction(() => window.ewReadyDone === true, null, { timeout: 60000 });
  await waitFrames(page, 3);
  st = await status(page);
  assert.strictEqual(st.project, 'Edited in the browser');

  await page.screenshot({ path: path.join(artifacts, 'workbench_reloaded.png') });
  // The only errors allowed are the ones the test provoked on purpose (in the app's log, not
  // the console).
  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('a long study runs off the main thread, reports progress and can be cancelled', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await openWorkbench(context);
  assert.strictEqual(await page.evaluate(() => self.crossOriginIsolated), true);
  let st = await status(page);
  assert.strictEqual(st.threads, 1, 'the WASM build must have shared-memory threads');

  await openExample(page, 'block_with_hole.json');

  // The 81-sample sweep takes minutes in the browser; it must not block the page.
  await clickItem(page, 'Studies>modal_sweep>Run');
  await page.waitForFunction(() => window.ewStatus().jobs.some((j) => j.name === 'modal_sweep' && j.progress > 0.02),
                             null, { timeout: 120000, polling: 250 });
  // A page blocked by the study would draw no frame until the study ends (minutes). Software
  // rendering on a loaded CI machine draws only a few frames per second, so the criterion is the
  // longest gap between frames over 3 s, not the frame rate.
  const { frames, maxGap } = await page.evaluate(() => new Promise((resolve) => {
    let n = 0, last = performance.now(), gap = 0; const t0 = last;
    const tick = (t) => {
      n++; gap = Math.max(gap, t - last); last = t;
      if (t - t0 < 3000) requestAnimationFrame(tick); else resolve({ frames: n, maxGap: gap });
    };
    requestAnimationFrame(tick);
  }));
  assert.ok(frames >= 4 && maxGap < 1500, `${frames} frames in 3 s, longest gap ${maxGap.toFixed(0)} ms while the study runs`);
  st = await status(page);
  const job = st.jobs.find((j) => j.name === 'modal_sweep');
  assert.ok(job && job.progress < 0.9 && /sample \d+ of 81/.test(job.stage), JSON.stringify(st.jobs));
  await page.screenshot({ path: path.join(artifacts, 'workbench_study_running.png') });

  // The solver-progress panel (which every long computation shows) has the Cancel button.
  st = await status(page);
  assert.ok(st.windows.includes('Solver progress'), st.windows.join(', '));
  await clickItem(page, 'Solver progress>modal_sweep>Cancel');
  await page.waitForFunction(() => window.ewStatus().jobs.length === 0, null, { timeout: 60000, polling: 250 });
  st = await status(page);
  assert.ok(st.log.some((l) => l === 'cancel requested for modal_sweep'), st.log.join('\n'));
  assert.ok(st.log.some((l) => /study modal_sweep cancelled: modal sweep cancelled after \d+ of 81 samples/.test(l)),
            st.log.join('\n'));
  assert.deepStrictEqual(problems, []);
  await context.close();
});
