// The browser check of a report.html (docs/report.md), run by report_view_test.cpp:
//
//   node report_browser_check.cjs REPORT.html NODE_MODULES_DIR CHROMIUM [SCREENSHOT_DIR]
//
// Opens the file from disk (file://, the network switched off) in headless Chromium through
// puppeteer-core and checks: no console error and no page error; the 3D canvas drew pixels other
// than its background; moving the time slider changes the joint positions the page drew; every
// chart has its series with data. Prints one line per check, then "report-browser-check: ok" and
// exits 0, or prints the failures and exits 1. With SCREENSHOT_DIR it also writes playback.png
// (the 3D view) and chart.png (the first error-over-time chart) there.
'use strict';
const path = require('path');

const [html, modules, chromium, shots] = process.argv.slice(2);
if (!html || !modules || !chromium) {
  console.error('usage: node report_browser_check.cjs REPORT.html NODE_MODULES_DIR CHROMIUM [SCREENSHOT_DIR]');
  process.exit(2);
}
const puppeteer = require(path.join(modules, 'puppeteer-core'));

const failures = [];
const check = (ok, what) => { console.log((ok ? 'ok   ' : 'FAIL ') + what); if (!ok) failures.push(what); };

(async () => {
  const browser = await puppeteer.launch({
    executablePath: chromium,
    headless: true,
    // WebGL without a GPU: Chromium's software rasteriser (SwiftShader).
    args: ['--no-sandbox', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--window-size=1300,900'],
    defaultViewport: { width: 1300, height: 900 },
  });
  const timer = setTimeout(() => { console.error('report-browser-check: timed out'); browser.process()?.kill('SIGKILL'); process.exit(1); }, 90000);
  try {
    const page = await browser.newPage();
    const errors = [];
    page.on('console', (m) => { if (m.type() === 'error') errors.push('console: ' + m.text()); });
    page.on('pageerror', (e) => errors.push('page error: ' + e.message));
    // Offline: any request other than the file itself and data: URLs fails the check.
    const requests = [];
    await page.setRequestInterception(true);
    page.on('request', (r) => {
      const u = r.url();
      if (u.startsWith('file:') || u.startsWith('data:')) r.continue();
      else { requests.push(u); r.abort(); }
    });
    await page.goto('file://' + path.resolve(html), { waitUntil: 'load' });
    await page.waitForFunction(() => window.mvskelReport && window.mvskelReport.ready, { timeout: 30000 });

    const share = await page.evaluate(() => window.mvskelReport.drawnPixelShare());
    check(share > 0.01, `3D canvas drew non-background pixels (${(100 * share).toFixed(1)} % of the canvas)`);

    const frames = await page.evaluate(() => window.mvskelReport.frameCount);
    check(frames >= 2, `playback has frames (${frames})`);
    const joints = (set) => page.evaluate((s) => JSON.stringify(window.mvskelReport.drawn[s] || []), set);
    // Move the slider as a user does: set its value and fire its input event.
    const slide_to = (frame) => page.evaluate((f) => {
      const s = document.getElementById('slider');
      s.value = String(f);
      s.dispatchEvent(new Event('input'));
    }, frame);
    const before = { truth: await joints('truth'), UKF: await joints('UKF') };
    // Two frames inside the run, where a track is output (none is before its validation, and none
    // need be once its joints have gone unseen at the end), then the last frame.
    await slide_to(Math.floor(frames / 3));
    const third = { truth: await joints('truth'), UKF: await joints('UKF') };
    await slide_to(Math.floor((2 * frames) / 3));
    const two_thirds = { truth: await joints('truth'), UKF: await joints('UKF') };
    await slide_to(Math.max(1, frames - 1));
    const after = { truth: await joints('truth'), UKF: await joints('UKF') };
    check(before.truth !== '[]' && after.truth !== before.truth, 'the slider moves the ground-truth skeletons');
    check(third.UKF !== '[]' && two_thirds.UKF !== '[]' && two_thirds.UKF !== third.UKF,
          'the slider moves the UKF skeletons');
    const share_end = await page.evaluate(() => window.mvskelReport.drawnPixelShare());
    check(share_end > 0.01, `3D canvas still drawn at the last frame (${(100 * share_end).toFixed(1)} %)`);

    const charts = await page.evaluate(() => Object.entries(window.mvskelReport.charts).map(([name, u]) => ({
      name, series: u.series.length - 1,
      points: u.data.slice(1).reduce((n, col) => n + col.filter((v) => v !== null && v !== undefined).length, 0),
    })));
    for (const kind of ['error_time UKF', 'error_distance', 'joint_bars', 'tracks UKF'])
      check(charts.some((c) => c.name === kind), `chart "${kind}" present`);
    for (const c of charts) check(c.series > 0 && c.points > 0, `chart "${c.name}": ${c.series} series, ${c.points} values`);

    check(requests.length === 0, 'no network request' + (requests.length ? ': ' + requests.join(', ') : ''));
    check(errors.length === 0, 'no console error' + (errors.length ? ': ' + errors.join(' | ') : ''));

    if (shots) {
      await page.evaluate(() => window.mvskelReport.setFrame(Math.floor(window.mvskelReport.frameCount / 2)));
      await (await page.$('#view3d')).screenshot({ path: path.join(shots, 'playback.png') });
      const first = await page.$('#error_time .chart');
      if (first) await first.screenshot({ path: path.join(shots, 'chart.png') });
    }
  } catch (e) {
    failures.push(String(e && e.stack || e));
    console.log('FAIL ' + e);
  } finally {
    clearTimeout(timer);
    await browser.close();
  }
  if (failures.length) { console.log(`report-browser-check: ${failures.length} failed`); process.exit(1); }
  console.log('report-browser-check: ok');
})();
