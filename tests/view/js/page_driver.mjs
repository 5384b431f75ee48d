// Opens a page in Debian's Chromium (headless, WebGL through SwiftShader) and answers commands,
// one JSON object per line on stdin, one JSON reply per line on stdout:
//   {"eval": "<expression>"}                 -> {"ok": true, "value": <its JSON value>}
//   {"wait": "<expression>", "timeout": ms}  -> {"ok": true} once it is truthy, else ok false
//   {"screenshot": "<file.png>", "selector": "#scene"}  -> {"ok": true, "bytes": n}
//   {"goto": "<url>"}                        -> {"ok": true, "status": http status}
// Console errors of the page go to stderr. Usage: node page_driver.mjs URL [WIDTHxHEIGHT]
import { chromium } from 'playwright-core';
import { createInterface } from 'node:readline';
import { statSync } from 'node:fs';

const [url, size = '1280x720'] = process.argv.slice(2);
const [width, height] = size.split('x').map(Number);
const browser = await chromium.launch({
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
const page = await browser.newPage({ viewport: { width, height } });
page.on('console', (m) => { if (m.type() === 'error') process.stderr.write(`page console: ${m.text()}\n`); });
page.on('requestfailed', (r) => process.stderr.write(`request failed: ${r.url()} ${r.failure() ? r.failure().errorText : ''}\n`));
page.on('pageerror', (e) => process.stderr.write(`page error: ${e.message}\n`));
if (url) await page.goto(url);

const reply = (o) => process.stdout.write(JSON.stringify(o) + '\n');
const lines = createInterface({ input: process.stdin });
for await (const line of lines) {
  if (!line.trim()) continue;
  let cmd;
  try {
    cmd = JSON.parse(line);
    if ('eval' in cmd) {
      reply({ ok: true, value: await page.evaluate(cmd.eval) });
    } else if ('wait' in cmd) {
      await page.waitForFunction(cmd.wait, null, { timeout: cmd.timeout ?? 10000, polling: 50 });
      reply({ ok: true });
    } else if ('screenshot' in cmd) {
      await page.locator(cmd.selector ?? 'body').screenshot({ path: cmd.screenshot });
      reply({ ok: true, bytes: statSync(cmd.screenshot).size });
    } else if ('goto' in cmd) {
      const r = await page.goto(cmd.goto);
      reply({ ok: true, status: r ? r.status() : null });
    } else {
      reply({ ok: false, error: `unknown command ${line}` });
    }
  } catch (e) {
    reply({ ok: false, error: String(e.message || e) });
  }
}
await browser.close();
