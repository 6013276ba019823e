// Screenshots for issue 14's closing note (not a test): the Bode plot after one notch of the
// wheel down over its magnitude panel, and the Bode view's channel combos at device scale 2.
//   node capture_issue14.js WEB_DIR OUT_PREFIX X Y
// serves WEB_DIR (web/serve.py), opens the default project at 1280x800, moves the mouse to (X, Y)
// (CSS pixels; the after-build's ewStatus().plots gives the panel's centre), sends deltaY = +100
// and writes OUT_PREFIX_wheel_down.png (the Bode window) and OUT_PREFIX_combo_scale2.png.
'use strict';
const { spawn } = require('node:child_process');
const path = require('node:path');
const { chromium } = require('playwright-core');

async function main() {
  const [dir, out, x, y] = process.argv.slice(2);
  const root = path.resolve(__dirname, '..', '..');
  const server = spawn('python3', [path.join(root, 'web', 'serve.py'), '--dir', dir, '--port', '0', '--quiet']);
  const base = await new Promise((resolve) => server.stdout.on('data', (d) => {
    const m = String(d).match(/http:\/\/127\.0\.0\.1:(\d+)\//);
    if (m) resolve(m[0]);
  }));
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: ['--no-sandbox',
    '--disable-quic', '--no-first-run', '--use-angle=swiftshader', '--enable-unsafe-swiftshader'] });
  const frames = (page, n) => page.evaluate((n) => new Promise((r) => {
    const step = (k) => (k ? requestAnimationFrame(() => step(k - 1)) : r());
    step(n);
  }), n);
  try {
    for (const scale of [1, 2]) {
      const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: scale });
      const page = await context.newPage();
      await page.goto(base);
      await page.waitForFunction(() => window.ewReadyDone === true, null, { timeout: 60000 });
      await frames(page, 30);
      await page.waitForTimeout(1500);
      if (scale === 1) {
        await page.mouse.move(Number(x), Number(y));
        await frames(page, 5);
        await page.mouse.wheel(0, 100);
        await frames(page, 10);
        await page.screenshot({ path: `${out}_wheel_down.png`, clip: { x: 384, y: 18, width: 896, height: 610 } });
      } else {
        await page.mouse.move(900, 700);
        await frames(page, 10);
        await page.screenshot({ path: `${out}_combo_scale2.png`, clip: { x: 384, y: 18, width: 520, height: 60 } });
      }
      await context.close();
    }
  } finally {
    await browser.close();
    server.kill();
  }
}

main().catch((e) => { console.error(e); process.exit(1); });
