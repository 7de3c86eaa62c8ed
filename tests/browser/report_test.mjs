// report.html in a real browser (issue "The evidence bundle", item 5): a suite run's page opened
// from disk in Debian's chromium, headless, driven by playwright-core. The page must load with no
// console error and no request beyond the file itself and its data: URIs (self-contained), and
// hold what it promises: the outcome bars per class, the expected-by-actual matrix, the latency
// strip per stage, the observation ages, perception per scene with its overlay thumbnail loaded,
// a row per case with its contract, lineage and evidence, and links to every bundle file that
// exist. A full-page screenshot is kept (GC_TEST_OUTPUT, default build/test-output/report).
//
//   node tests/browser/report_test.mjs      (GC_BIN: the directory of the groundcell binary)
import assert from 'node:assert/strict';
import { spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

import { launch } from './chromium.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = path.resolve(here, '../..');
const bin = process.env.GC_BIN || path.join(source, 'build/bin');
const groundcell = path.join(bin, 'groundcell');
const domain = process.env.GC_REPORT_DOMAIN || '86';
const shots = process.env.GC_TEST_OUTPUT || path.join(source, 'build/test-output/report');
const log = (...a) => console.log('[' + new Date().toISOString().slice(11, 23) + ']', ...a);

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'gc-report-'));
fs.rmSync(shots, { recursive: true, force: true });
fs.mkdirSync(shots, { recursive: true });
let failed = false;
let browser;
try {
  const out = path.join(work, 'out');
  const r = spawnSync(groundcell, ['run', path.join(source, 'tests/data/recording_suite.yaml'), '--insecure', '--out', out],
    { env: { ...process.env, GROUNDCELL_DOMAIN: domain }, encoding: 'utf8', timeout: 300000 });
  assert.equal(r.status, 0, 'the suite run failed:\n' + r.stdout + r.stderr);
  const page_file = path.join(out, 'report.html');
  assert.ok(fs.existsSync(page_file), 'report.html beside report.md');

  browser = await launch('report_test');
  const page = await browser.newPage({ viewport: { width: 1280, height: 900 } });
  const errors = [];
  const requests = [];
  page.on('console', (m) => { if (m.type() === 'error' || m.type() === 'warning') errors.push(m.type() + ': ' + m.text()); });
  page.on('pageerror', (e) => errors.push('page error: ' + e.message));
  page.on('request', (q) => requests.push(q.url()));
  const url = pathToFileURL(page_file).href;
  await page.goto(url, { waitUntil: 'load' });
  assert.deepEqual(errors, [], 'no console errors or warnings');
  const foreign = requests.filter((u) => u !== url && !u.startsWith('data:'));
  assert.deepEqual(foreign, [], 'the page loads nothing but itself (self-contained, no network)');

  // what the page promises
  assert.ok(await page.locator('svg#classes rect.outcome').count() >= 4, 'outcome bars per class');
  const matrix = await page.$$eval('#outcome-matrix tbody tr', (rows) => rows.map((r) => r.textContent));
  assert.equal(matrix.length, 2, 'the expected-by-actual matrix has a row per expected outcome (proposal, reject): ' + matrix);
  const cells = await page.$$eval('#outcome-matrix td.diag', (c) => c.map((x) => Number(x.textContent)));
  assert.equal(cells.reduce((a, b) => a + b, 0), 4, 'every case where it was expected: ' + cells);
  assert.equal(await page.locator('#outcome-matrix td.off').count(), 0, 'no case off the diagonal');
  assert.ok(await page.locator('svg#latency circle.sample').count() >= 20, 'latency samples per stage');
  const stages = await page.$$eval('#latency-table tbody tr td:first-child', (c) => c.map((x) => x.textContent));
  for (const s of ['schema', 'grounding', 'geometry', 'end_to_end']) assert.ok(stages.includes(s), 'latency of ' + s + ': ' + stages);
  assert.ok(await page.locator('svg#ages rect.bin').count() >= 1, 'observation ages');
  const thumbs = await page.$$eval('#perception img.overlay', (imgs) => imgs.map((i) => i.complete && i.naturalWidth));
  assert.equal(thumbs.length, 1, 'one scene, one overlay thumbnail');
  assert.ok(thumbs.every((w) => w >= 100), 'every thumbnail decoded: ' + thumbs);
  assert.equal(await page.locator('#cases tbody tr[id^="case-"]').count(), 4, 'a row per case');
  await page.locator('#case-rec-execute + tr details summary').click();
  const detail = await page.locator('#case-rec-execute + tr details').textContent();
  for (const w of ['Typed contract', 'Lineage', 'gc/projected', 'gc/evaluation', 'Evidence']) assert.ok(detail.includes(w), w + ' in the case detail');
  const links = await page.$$eval('#files a', (as) => as.map((a) => a.getAttribute('href')));
  assert.ok(links.filter((l) => !l.endsWith('.md') && !l.endsWith('.mcap') && l !== 'report.json').length >= 13, 'the index and twelve artifacts linked');
  for (const l of links) assert.ok(fs.existsSync(path.join(out, l)), 'the link ' + l + ' resolves to a file');

  await page.screenshot({ path: path.join(shots, 'report.png'), fullPage: true });
  log('report.html: ' + fs.statSync(page_file).size + ' bytes, no console error, no request; ' + links.length + ' links, all resolve');
} catch (e) {
  failed = true;
  console.error('report_test: FAILED: ' + (e.stack || e));
} finally {
  if (browser) await browser.close();
  if (!failed) fs.rmSync(work, { recursive: true, force: true });
  else console.error('report_test: kept ' + work);
}
console.log(failed ? 'report_test: FAIL' : 'report_test: PASS (screenshot in ' + shots + ')');
process.exit(failed ? 1 : 0);
