// The Pareto front of the block with a hole (thesis A figure 6-6, issue 6) in the browser against
// native: the example's `pareto` study reduced to the front (shape ordering only, no true-model
// points, α sweep, contours or fixed controller; the PDSS model from the 101 × 201 mesh) runs in
// the browser workbench (Debian's Chromium, the page's own worker threads; a fresh page per run,
// since a page keeps the results of what it ran) and natively (eigenwork-headless), each `--reps`
// times. Both sides report the front's wall time in the study log ("front (shape ordering): ...
// evaluations in T s", the PDSS fit is not included);
// the program prints the medians, evaluations per second and the browser/native ratio (issue 6
// asks for within 3×), and whether the browser showed live progress while the front ran.
//
//   node bench/pareto_browser.js [--reps N]      (make bench runs it when build/web exists)
'use strict';
const { execFileSync } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const harness = require('../tests/e2e/harness.js');

const root = harness.root;
const reps = (() => {
  const i = process.argv.indexOf('--reps');
  const n = i > 0 ? Number(process.argv[i + 1]) : 3;
  if (!Number.isInteger(n) || n < 1 || n > 20) {
    console.error('pareto_browser: --reps expects an integer in [1, 20]');
    process.exit(2);
  }
  return n;
})();

const STUDY = 'pareto_speed';
const FRONT = /front \(shape ordering\): .*?, (\d+) evaluations in ([0-9.eE+-]+) s/;

function benchProject() {
  const project = JSON.parse(fs.readFileSync(path.join(root, 'assets', 'examples', 'block_with_hole.json'), 'utf8'));
  const pareto = project.studies.find((s) => s.name === 'pareto');
  if (!pareto) throw new Error('block_with_hole.json has no study named pareto');
  const settings = { ...pareto.settings, mesh: [101, 201], orderings: ['shape'] };
  for (const k of ['true_model', 'alpha', 'contour_alpha', 'fixed_controller']) delete settings[k];
  project.name = 'Pareto front benchmark';
  project.studies = [{ name: STUDY, type: 'pareto', description: 'the front of figure 6-6 alone (bench/pareto_browser.js)', settings }];
  return project;
}

function median(v) {
  const s = [...v].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : 0.5 * (s[s.length / 2 - 1] + s[s.length / 2]);
}

function parseFront(lines, where) {
  for (const l of lines) {
    const m = l.match(FRONT);
    if (m) return { evaluations: Number(m[1]), seconds: Number(m[2]) };
  }
  throw new Error(`${where}: no front timing in the study log:\n${lines.join('\n')}`);
}

function runNative(file, outDir) {
  const exe = path.join(root, 'build', 'native', 'bin', 'eigenwork-headless');
  execFileSync(exe, ['run', file, '--study', STUDY, '--out', outDir, '--size', '640x400'], { stdio: 'pipe' });
  const r = JSON.parse(fs.readFileSync(path.join(outDir, 'results.json'), 'utf8'));
  if (r.status !== 'ok') throw new Error(`native: study ${r.status}: ${r.message}`);
  return parseFront(r.log, 'native');
}

// One run on a fresh page: a study that ran before in the same page returns its stored result.
async function runBrowserOnce(wb, project) {
  const context = await wb.browser.newContext({ viewport: { width: 1280, height: 800 } });
  try {
    const { page, problems } = await harness.openWorkbench(context, wb.baseUrl);
    await page.setInputFiles('#upload', { name: 'pareto_speed.json', mimeType: 'application/json',
                                          buffer: Buffer.from(JSON.stringify(project)) });
    await page.waitForFunction((n) => window.ewStatus().project === n, project.name, { timeout: 30000 });
    // ewStatus() returns the last 20 log lines and the number logged so far (log_total).
    const start = (await harness.status(page)).log_total;
    const since = (st) => st.log.slice(Math.max(0, start - (st.log_total - st.log.length)));
    await harness.clickItem(page, `Studies>${STUDY}>Run`);
    // Poll the job list: the study must show progress through the front while it runs.
    let progressSeen = 0;
    for (;;) {
      const st = await harness.status(page);
      const job = st.jobs.find((j) => j.name === STUDY);
      if (job && job.progress > 0 && job.progress < 1 && /front/.test(job.stage || '')) progressSeen++;
      const lines = since(st);
      if (!job && lines.some((l) => l.startsWith(`study ${STUDY}`))) {
        if (problems.length) throw new Error(`browser console errors: ${problems.join('\n')}`);
        return { ...parseFront(lines, 'browser'), progressSeen };
      }
      await page.waitForTimeout(250);
    }
  } finally {
    await context.close();
  }
}

async function runBrowser(project) {
  const wb = await harness.startWorkbench();
  try {
    const runs = [];
    for (let k = 0; k < reps; k++) runs.push(await runBrowserOnce(wb, project));
    return { runs, progressSeen: Math.min(...runs.map((r) => r.progressSeen)) };
  } finally {
    await wb.close();
  }
}

async function main() {
  const project = benchProject();
  const dir = path.join(root, 'build', 'bench');
  fs.mkdirSync(dir, { recursive: true });
  const file = path.join(dir, 'pareto_speed.json');
  fs.writeFileSync(file, JSON.stringify(project, null, 1));
  const native = [];
  for (let k = 0; k < reps; k++) native.push(runNative(file, path.join(dir, 'pareto_speed_native')));
  const browser = await runBrowser(project);
  const tn = median(native.map((r) => r.seconds)), tb = median(browser.runs.map((r) => r.seconds));
  const en = native[0].evaluations, eb = browser.runs[0].evaluations;
  console.log(`${'81-point Pareto front (PDSS, 2 threads)'.padEnd(44)} ${'median'.padStart(9)} ${'evals/s'.padStart(9)}   runs`);
  console.log(`${'  native (eigenwork-headless)'.padEnd(44)} ${tn.toFixed(2).padStart(7)} s ${(en / tn).toFixed(0).padStart(9)}   ${native.map((r) => r.seconds.toFixed(2)).join(' ')}`);
  console.log(`${'  browser (Chromium, WASM)'.padEnd(44)} ${tb.toFixed(2).padStart(7)} s ${(eb / tb).toFixed(0).padStart(9)}   ${browser.runs.map((r) => r.seconds.toFixed(2)).join(' ')}`);
  console.log(`  browser / native: ${(tb / tn).toFixed(2)}x (issue 6: within 3x); live progress seen in ${browser.progressSeen} polls of every run`);
}

main().catch((e) => { console.error(`pareto_browser: ${e.message}`); process.exit(1); });
