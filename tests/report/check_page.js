// Opens a report page in headless Chromium (the system's, driven by playwright-core; no browser
// is downloaded) and reports every page error, console error or warning, failed request and
// image that did not load; writes a full-page screenshot. Exit 0 only for a clean page.
//
//   node check_page.js PAGE.html SCREENSHOT.png USER_DATA_DIR [CHROMIUM]
// Prints one JSON line: {"errors": [...], "images": N, "broken_images": [...]}
'use strict';
const path = require('path');
const { chromium } = require('playwright-core');

async function main() {
  const [page_file, screenshot, user_data_dir, executable] = process.argv.slice(2);
  if (!page_file || !screenshot || !user_data_dir) {
    console.error('usage: node check_page.js PAGE.html SCREENSHOT.png USER_DATA_DIR [CHROMIUM]');
    process.exit(2);
  }
  const context = await chromium.launchPersistentContext(user_data_dir, {
    executablePath: executable || '/usr/bin/chromium',
    headless: true,
    // The machine may have no network: nothing may reach out (no QUIC, no component updates,
    // no sync, no background fetches); root needs --no-sandbox.
    args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
           '--disable-background-networking', '--disable-component-update', '--disable-sync'],
    viewport: { width: 1100, height: 900 },
  });
  const errors = [];
  const page = context.pages()[0] || await context.newPage();
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') {
      errors.push('console ' + m.type() + ': ' + m.text());
    }
  });
  page.on('requestfailed', (r) => errors.push('request failed: ' + r.url() + ' ' +
                                              (r.failure() ? r.failure().errorText : '')));
  page.on('response', (r) => {
    if (r.status() >= 400) errors.push('HTTP ' + r.status() + ': ' + r.url());
  });
  const url = 'file://' + path.resolve(page_file);
  const response = await page.goto(url, { waitUntil: 'load', timeout: 60000 });
  if (!response) errors.push('no response for ' + url);
  const images = await page.evaluate(() => Array.from(document.images).map(
      (i) => ({ src: i.getAttribute('src'), ok: i.complete && i.naturalWidth > 0 })));
  const broken = images.filter((i) => !i.ok).map((i) => i.src);
  for (const b of broken) errors.push('image did not load: ' + b);
  await page.screenshot({ path: screenshot, fullPage: true });
  await context.close();
  console.log(JSON.stringify({ errors, images: images.length, broken_images: broken }));
  process.exit(errors.length === 0 ? 0 : 1);
}

main().catch((e) => {
  console.log(JSON.stringify({ errors: ['checker failed: ' + e.message] }));
  process.exit(3);
});
