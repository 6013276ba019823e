// Browser end-to-end test of the workbench's habits of a desktop program (issue 14, item 5):
// Ctrl+Z / Ctrl+Shift+Z after an edit, the save / discard / cancel question when an example is
// opened over unsaved edits, File > Recent after a reload listing the autosaved projects, F1
// opening Help, Esc closing a menu, Ctrl+O opening the file picker, Tab moving between fields,
// Save as asking for the file name (the download's name), and File > Export figure at a chosen
// size (the downloaded PNG has that size, larger than the window).
'use strict';
const { test, before, after } = require('node:test');
const assert = require('node:assert');
const fs = require('node:fs');
const harness = require('./harness.js');
const { startWorkbench, status, waitFrames, clickItem, openExample } = harness;

let workbench;
before(async () => { workbench = await startWorkbench(); });
after(async () => { if (workbench) await workbench.close(); });

// Width and height from a PNG's IHDR chunk.
function pngSize(buf) {
  assert.strictEqual(buf.toString('ascii', 12, 16), 'IHDR');
  return [buf.readUInt32BE(16), buf.readUInt32BE(20)];
}

// Holds the keys down for one frame of the workbench: ImGui 1.86 reads key states once per frame,
// so a press and release between two frames would go unseen (a hand holds a key for longer), and
// a key held over a slow software-rendered frame would repeat.
async function press(page, combo) {
  const keys = combo.split('+');
  const drawn = (await status(page)).frames_drawn;
  for (const k of keys) await page.keyboard.down(k);
  await page.waitForFunction((n) => window.ewStatus().frames_drawn > n, drawn, { polling: 'raf' });
  for (const k of keys.reverse()) await page.keyboard.up(k);
  await waitFrames(page, 3);
}

// A different project typed over the JSON editor's text (one line, no keys that could repeat)
// and applied: an edit of the open project.
async function typeProject(page, name) {
  await clickItem(page, 'Project>JSON editor');
  await press(page, 'Control+A');
  await page.keyboard.type(JSON.stringify({ eigenwork: 1, name, model: { type: 'statespace', A: [[-1]], B: [[1]],
                                                                          C: [[1]], D: [[0]] }, studies: [] }));
  await clickItem(page, 'Project>Apply');
}

// Types into the field named `item` (a click activates it; Ctrl+A selects what it holds).
async function typeInto(page, item, text) {
  await clickItem(page, item);
  await press(page, 'Control+A');
  await page.keyboard.type(text);
  await waitFrames(page, 3);
}

test('undo, unsaved edits, recent, help, Esc, Ctrl+O, Save as and Export figure', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 }, acceptDownloads: true });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'statespace_bode.json');
  let st = await status(page);
  assert.strictEqual(st.project, 'Two-mode flexible structure');
  assert.strictEqual(st.dirty, false);

  // An edit in the JSON editor, applied.
  await typeProject(page, 'Typed X');
  st = await status(page);
  assert.strictEqual(st.project, 'Typed X', st.log.join('\n'));
  assert.strictEqual(st.dirty, true);
  assert.strictEqual(st.undo, 1);

  // Ctrl+Z undoes it, Ctrl+Shift+Z redoes it.
  await press(page, 'Control+Z');
  st = await status(page);
  assert.strictEqual(st.project, 'Two-mode flexible structure', st.log.join('\n'));
  assert.strictEqual(st.dirty, false);
  await press(page, 'Control+Shift+Z');
  st = await status(page);
  assert.strictEqual(st.project, 'Typed X');
  assert.strictEqual(st.dirty, true);

  // Opening an example over the unsaved edit asks first. Cancel keeps the edit ...
  await clickItem(page, 'File');
  await clickItem(page, 'File>Open example', { hoverOnly: true });
  await clickItem(page, 'File>Open example>two_mass.json');
  st = await status(page);
  assert.strictEqual(st.unsaved_prompt, true);
  assert.strictEqual(st.project, 'Typed X');
  await clickItem(page, 'Unsaved>Cancel');
  st = await status(page);
  assert.strictEqual(st.unsaved_prompt, false);
  assert.strictEqual(st.project, 'Typed X');
  // ... Save downloads the edited project, then the example opens.
  await clickItem(page, 'File');
  await clickItem(page, 'File>Open example', { hoverOnly: true });
  await clickItem(page, 'File>Open example>two_mass.json');
  const [saved] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }),
                                     clickItem(page, 'Unsaved>Save')]);
  assert.strictEqual(JSON.parse(fs.readFileSync(await saved.path(), 'utf8')).name, 'Typed X');
  st = await status(page);
  const twoMass = st.project;
  assert.ok(twoMass !== 'Typed X' && st.log.some((l) => l.startsWith('opened two_mass.json')),
            st.log.join('\n'));
  assert.strictEqual(st.dirty, false);
  await press(page, 'Control+Z');  // a newly opened project has nothing to undo
  assert.strictEqual((await status(page)).project, twoMass);

  // File > Export figure: the Bode window's figure at 700 x 450 px, scale 2: a 1400 x 900 PNG,
  // larger than the 1280 x 800 window.
  await page.waitForFunction(() => window.ewStatus().items['Bode plot>Export PNG'], null, { timeout: 30000 });
  await clickItem(page, 'File');
  await clickItem(page, 'File>Export figure');
  // Tab moves from field to field (selecting what the next one holds).
  await typeInto(page, 'Export figure>width', '700');
  await press(page, 'Tab');
  await page.keyboard.type('450');
  await waitFrames(page, 3);
  await typeInto(page, 'Export figure>scale', '2');
  const [png] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }),
                                   clickItem(page, 'Export figure>Export')]);
  assert.strictEqual(png.suggestedFilename(), 'bode_view_bode_1400x900.png');
  assert.deepStrictEqual(pngSize(fs.readFileSync(await png.path())), [1400, 900]);

  // Esc closes an open menu.
  await clickItem(page, 'File');
  st = await status(page);
  assert.ok(st.items['File>Save'], 'the File menu is open');
  await press(page, 'Escape');
  st = await status(page);
  assert.ok(!st.items['File>Save'], 'Esc closed the File menu');

  // F1 opens Help.
  await page.mouse.click(640, 790);
  await press(page, 'F1');
  st = await status(page);
  assert.ok(st.windows.includes('Help'), st.windows.join(', '));

  // Ctrl+O opens the browser's file picker (the upload).
  const [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 10000 }),
                                       press(page, 'Control+O')]);
  assert.ok(chooser);

  // Save as asks for the file name; the download has it.
  await clickItem(page, 'File');
  await clickItem(page, 'File>Save as');
  st = await status(page);
  assert.ok(st.items['Save as>name'], Object.keys(st.items).join(', '));
  await press(page, 'Control+A');
  await page.keyboard.type('my design');
  const [named] = await Promise.all([page.waitForEvent('download', { timeout: 15000 }), press(page, 'Enter')]);
  assert.strictEqual(named.suggestedFilename(), 'my design.json');

  // File > Recent after a reload lists the autosaved projects, newest first, with their times.
  await page.waitForFunction(() => window.ewRecentSaved > 0, null, { timeout: 10000 });
  await page.waitForTimeout(500);
  await page.reload();
  await page.waitForFunction(() => window.ewReadyDone === true, null, { timeout: 60000 });
  await waitFrames(page, 3);
  st = await status(page);
  assert.ok(st.recent.length >= 2, JSON.stringify(st.recent));
  assert.strictEqual(st.recent[0].name, twoMass);
  assert.ok(st.recent.some((r) => r.name === 'Typed X'), JSON.stringify(st.recent));
  assert.ok(st.recent.every((r) => r.time > Date.now() - 600000));
  await clickItem(page, 'File');
  await clickItem(page, 'File>Recent', { hoverOnly: true });
  const older = st.recent.findIndex((r) => r.name === 'Typed X');
  await clickItem(page, `File>Recent>${older}`);
  st = await status(page);
  assert.strictEqual(st.project, 'Typed X', st.log.join('\n'));

  assert.deepStrictEqual(problems, []);
  await context.close();
});

test('Discard drops the unsaved edits and opens the example', async () => {
  const context = await workbench.browser.newContext({ viewport: { width: 1280, height: 800 } });
  const { page, problems } = await harness.openWorkbench(context, workbench.baseUrl);
  await openExample(page, 'statespace_bode.json');
  await typeProject(page, 'Typed Y');
  assert.strictEqual((await status(page)).dirty, true);
  await clickItem(page, 'File');
  await clickItem(page, 'File>Open example', { hoverOnly: true });
  await clickItem(page, 'File>Open example>two_mass.json');
  assert.strictEqual((await status(page)).unsaved_prompt, true);
  await clickItem(page, 'Unsaved>Discard');
  const st = await status(page);
  assert.strictEqual(st.unsaved_prompt, false);
  assert.strictEqual(st.dirty, false);
  assert.ok(st.log.some((l) => l.startsWith('opened two_mass.json')), st.log.join('\n'));
  assert.deepStrictEqual(problems, []);
  await context.close();
});
