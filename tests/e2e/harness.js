// The browser harness shared by the end-to-end tests (workbench.test.js) and the browser
// benchmark (bench/pareto_browser.js): web/serve.py on build/web, Debian's Chromium driven by
// playwright-core, and the workbench's UI driver (items found by name in window.ewStatus()).
'use strict';
const assert = require('node:assert');
const { spawn } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const { chromium } = require('playwright-core');

const root = path.resolve(__dirname, '..', '..');
const webDir = path.join(root, 'build', 'web');

// Serves build/web on a free port of 127.0.0.1 and launches Chromium.
// Returns { baseUrl, browser, close }.
async function startWorkbench() {
  assert.ok(fs.existsSync(path.join(webDir, 'index.html')), 'build/web/index.html missing: run make web');
  const server = spawn('python3', [path.join(root, 'web', 'serve.py'), '--dir', webDir, '--port', '0', '--quiet']);
  const baseUrl = await new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error('server did not start')), 10000);
    server.stdout.on('data', (d) => {
      const m = String(d).match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) { clearTimeout(timer); resolve(m[0]); }
    });
  });
  const browser = await chromium.launch({
    executablePath: '/usr/bin/chromium',
    args: ['--no-sandbox', '--disable-quic', '--no-first-run', '--disable-background-networking',
           '--disable-component-update', '--disable-sync', '--use-angle=swiftshader',
           '--enable-unsafe-swiftshader'],
  });
  return {
    baseUrl, browser,
    close: async () => { await browser.close(); server.kill(); },
  };
}

async function status(page) { return page.evaluate(() => window.ewStatus()); }

async function waitFrames(page, n = 3) {
  for (let i = 0; i < n; i++) await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => r())));
}

async function clickItem(page, name, { hoverOnly = false } = {}) {
  let st;
  for (let i = 0; i < 30; i++) {
    st = await status(page);
    if (st.items[name]) break;
    await waitFrames(page, 1);
  }
  const r = st.items[name];
  assert.ok(r, `UI item "${name}" not found; items: ${Object.keys(st.items).join(', ')}`);
  const x = (r[0] + r[2]) / 2 / st.dpr, y = (r[1] + r[3]) / 2 / st.dpr;
  await page.mouse.move(x, y);
  await waitFrames(page, 3);
  if (!hoverOnly) {
    await page.mouse.down();
    await waitFrames(page, 2);
    await page.mouse.up();
  }
  await waitFrames(page, 3);
}

// A new page on the workbench, loaded and ready; console errors and page errors are collected
// into the returned array.
async function openWorkbench(context, baseUrl) {
  const page = await context.newPage();
  const problems = [];
  page.on('console', (m) => { if (m.type() === 'error') problems.push(m.text()); });
  page.on('pageerror', (e) => problems.push(String(e)));
  await page.goto(baseUrl);
  await page.waitForFunction(() => window.ewReadyDone === true, null, { timeout: 60000 });
  return { page, problems };
}

// File > Open example > FILE through the menus; checks the log says it opened.
async function openExample(page, file) {
  await clickItem(page, 'File');
  await clickItem(page, 'File>Open example', { hoverOnly: true });
  await clickItem(page, `File>Open example>${file}`);
  const st = await status(page);
  assert.ok(st.log.some((l) => l.startsWith(`opened ${file}`)), st.log.join('\n'));
}

module.exports = { root, webDir, startWorkbench, status, waitFrames, clickItem, openWorkbench, openExample };
