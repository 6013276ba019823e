// The browser harness shared by the end-to-end tests (workbench.test.js) and the browser
// benchmark (bench/pareto_browser.js): web/serve.py on build/web, Debian's Chromium driven by
// playwright-core, and the workbench's UI driver (items found by name in window.ewStatus()).
'use strict';
const assert = require('node:assert');
const { spawn } = require('node:child_process');
const fs = require('node:fs');
const path = require('node:path');
const zlib = require('node:zlib');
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

// Minimal PNG decoder (8-bit RGB/RGBA, non-interlaced) for screenshot analysis.
function decodePng(buf) {
  let pos = 8, width = 0, height = 0, channels = 4;
  const idat = [];
  while (pos < buf.length) {
    const len = buf.readUInt32BE(pos);
    const type = buf.toString('ascii', pos + 4, pos + 8);
    const data = buf.subarray(pos + 8, pos + 8 + len);
    if (type === 'IHDR') {
      width = data.readUInt32BE(0);
      height = data.readUInt32BE(4);
      channels = data[9] === 6 ? 4 : 3;
    } else if (type === 'IDAT') idat.push(data);
    pos += 12 + len;
  }
  const raw = zlib.inflateSync(Buffer.concat(idat));
  const stride = width * channels, out = Buffer.alloc(height * stride);
  for (let y = 0; y < height; y++) {
    const f = raw[y * (stride + 1)], line = raw.subarray(y * (stride + 1) + 1, (y + 1) * (stride + 1));
    for (let x = 0; x < stride; x++) {
      const a = x >= channels ? out[y * stride + x - channels] : 0;
      const b = y > 0 ? out[(y - 1) * stride + x] : 0;
      const c = x >= channels && y > 0 ? out[(y - 1) * stride + x - channels] : 0;
      let v = line[x];
      if (f === 1) v += a; else if (f === 2) v += b; else if (f === 3) v += (a + b) >> 1;
      else if (f === 4) { const p = a + b - c, pa = Math.abs(p - a), pb = Math.abs(p - b), pc = Math.abs(p - c);
        v += pa <= pb && pa <= pc ? a : pb <= pc ? b : c; }
      out[y * stride + x] = v & 255;
    }
  }
  return { width, height, channels, pixels: out };
}

module.exports = { root, webDir, startWorkbench, status, waitFrames, clickItem, openWorkbench, openExample, decodePng };
