// Frames of a replay for `taugait render`: opens the view's page in Debian's headless Chromium
// (playwright-core), pauses it, and for each frame seeks to its time and saves the 3D scene.
//   node render_frames.mjs URL OUT_DIR FPS WIDTHxHEIGHT
// Prints "frames N" at the end; any failure exits non-zero with the reason on stderr.
import { chromium } from 'playwright-core';
import { join } from 'node:path';

const [url, out, fpsText, size = '640x360'] = process.argv.slice(2);
if (!url || !out || !fpsText) {
  console.error('usage: node render_frames.mjs URL OUT_DIR FPS WIDTHxHEIGHT');
  process.exit(2);
}
const fps = Number(fpsText);
const [width, height] = size.split('x').map(Number);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const page = await browser.newPage({ viewport: { width, height } });
  page.on('pageerror', (e) => process.stderr.write(`page error: ${e.message}\n`));
  await page.goto(url);
  await page.waitForFunction('window.taugait && (window.taugait.ready || window.taugait.error)', null, { timeout: 60000 });
  const error = await page.evaluate('window.taugait.error');
  if (error) throw new Error(error);
  // The scene alone fills the page: no plots, no status, no controls.
  await page.evaluate(`taugait.pause();
    document.getElementById('plots').hidden = true;
    document.querySelector('main').style.gridTemplateColumns = '1fr';
    document.getElementById('status').hidden = true;
    document.getElementById('replay-controls').hidden = true;`);
  const duration = await page.evaluate('taugait.duration');
  const frames = Math.max(1, Math.floor(duration * fps) + 1);
  const scene = page.locator('#scene');
  for (let k = 0; k < frames; k++) {
    const before = await page.evaluate('taugait.frames()');
    await page.evaluate(`taugait.seek(${k / fps})`);
    await page.waitForFunction(`taugait.frames() > ${before}`, null, { timeout: 30000, polling: 'raf' });
    await scene.screenshot({ path: join(out, `frame_${String(k).padStart(5, '0')}.png`) });
  }
  console.log(`frames ${frames}`);
} finally {
  await browser.close();
}
