// The web approval console in a real browser (issue "Approval, simulated execution and
// independent evaluation", item 2): Debian's chromium, headless, driven by playwright-core, against
// two `groundcell console` processes on a running mesh. Covers sign-in, approve (with a wrong
// confirmation first), deny, timeout, a stale tab, a second console open at the same time and the
// audit page; checks every outcome against what `groundcell say` got and the ledger recorded.
// Screenshots are kept as test output (GC_TEST_OUTPUT, default build/test-output/browser).
//
//   node tests/browser/console_test.mjs            (GC_BIN: the directory of the groundcell binary)
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { launch } from './chromium.mjs';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = path.resolve(here, '../..');
const bin = process.env.GC_BIN || path.join(source, 'build/bin');
const groundcell = path.join(bin, 'groundcell');
const domain = process.env.GC_BROWSER_DOMAIN || '78';
const shots = process.env.GC_TEST_OUTPUT || path.join(source, 'build/test-output/browser');
const timeoutS = 8;  // the test cell's approval timeout

const work = fs.mkdtempSync(path.join(os.tmpdir(), 'gc-browser-'));
const runDir = path.join(work, 'run');
const env = { ...process.env, GROUNDCELL_DOMAIN: domain, GROUNDCELL_RUN_DIR: runDir };
fs.rmSync(shots, { recursive: true, force: true });
fs.mkdirSync(shots, { recursive: true });
const log = (...a) => console.log('[' + new Date().toISOString().slice(11, 23) + ']', ...a);

function run(args, check = true) {
  const r = spawnSync(groundcell, args, { env, encoding: 'utf8', timeout: 120000 });
  if (check && r.status !== 0) throw new Error('groundcell ' + args.join(' ') + ' exited ' + r.status + ':\n' + r.stdout + r.stderr);
  return r;
}

// the default cell with a short approval timeout; its scenes name cells/default.yaml, so cells/ is a frame root
const cellText = fs.readFileSync(path.join(source, 'cells/default.yaml'), 'utf8')
  .replace('approval_timeout: 30 s', 'approval_timeout: ' + timeoutS + ' s')
  .replace('frame_roots: [../scenes]', 'frame_roots: [' + path.join(source, 'scenes') + ', ' + path.join(source, 'cells') + ']');
assert.ok(cellText.includes('approval_timeout: ' + timeoutS + ' s'), 'the test cell has the short timeout');
const cell = path.join(work, 'cell.yaml');
fs.writeFileSync(cell, cellText);
const scene = path.join(source, 'scenes/one-blue-bracket');

const children = [];
function startConsole(name) {
  return new Promise((resolve, reject) => {
    const p = spawn(groundcell, ['console', '--port', '0', '--cell', cell, '--name', name], { env });
    children.push(p);
    let out = '';
    let err = '';
    p.stdout.on('data', (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\//);
      if (m) resolve({ url: 'http://127.0.0.1:' + m[1], proc: p, err: () => err });
    });
    p.stderr.on('data', (d) => { err += d; });
    p.on('exit', (code) => reject(new Error('console ' + name + ' exited ' + code + ': ' + err)));
  });
}

/** `groundcell say` waiting for the console's decision, with a live camera; resolves with its JSON. */
function say(text) {
  return new Promise((resolve) => {
    const p = spawn(groundcell, ['say', text, '--scene', scene, '--wait-approval', '--live', '--timeout', '20'], { env });
    children.push(p);
    let out = '';
    let err = '';
    p.stdout.on('data', (d) => { out += d; });
    p.stderr.on('data', (d) => { err += d; });
    p.on('exit', (code) => {
      let j = null;
      try { j = JSON.parse(out); } catch (e) { j = null; }
      resolve({ code, json: j, out, err });
    });
  });
}

// the records of `topic` the running mesh's ledger has written out so far (it writes what it
// holds within a second; the recording is closed only when the mesh goes down)
function ledger(topic) {
  const r = run(['echo', path.join(runDir, 'ledger.mcap'), '--unfinished', '--topic', topic]);
  const lines = r.stdout.split('\n').filter(Boolean);
  return lines.map((l) => JSON.parse(l)).map((j) => j.record);
}

async function signIn(page, url, name, token) {
  await page.goto(url + '/');
  await page.waitForSelector('#signin:not([hidden])');
  await page.fill('#signin-name', name);
  await page.fill('#signin-token', token);
  await page.click('#signin-submit');
  await page.waitForSelector('#queue:not([hidden])');
  await page.waitForSelector('#live.on');
}

/** The queue row of the open request saying `text`, once the live queue shows it (no reload). */
async function openRow(page, text) {
  const row = page.locator('#queue-table tr.req-row', { hasText: text });
  await row.waitFor({ timeout: 20000 });
  return row;
}

async function openRequestFromQueue(page, text) {
  const row = await openRow(page, text);
  await row.locator('a').click();
  await page.waitForSelector('#request:not([hidden])');
  await page.waitForFunction(() => document.body.dataset.status === 'open');
  return (await page.textContent('#req-hash')).trim();
}

const statusIs = (page, s, timeout = 20000) =>
  page.waitForFunction((want) => document.body.dataset.status === want, s, { timeout });

let browser;
let failed = false;
try {
  log('mesh up on domain ' + domain + ' in ' + work);
  const lead = run(['token', 'shift_lead', '--cell', cell]).stdout.trim();
  const runner = run(['token', 'suite_runner', '--cell', cell]).stdout.trim();
  assert.match(lead, /^[0-9a-f]{32}$/);
  const tokens = fs.statSync(path.join(work, 'approver-tokens'));
  assert.equal(tokens.mode & 0o077, 0, 'the token file is the owner\'s alone');
  assert.ok(!fs.readFileSync(path.join(work, 'approver-tokens'), 'utf8').includes(lead), 'the token is stored hashed');
  run(['up', '--cell', cell, '--timeout', '60']);
  const one = await startConsole('web-one');
  const two = await startConsole('web-two');
  log('consoles at ' + one.url + ' and ' + two.url);

  browser = await launch('console_test');
  const ctxA = await browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const ctxB = await browser.newContext({ viewport: { width: 1280, height: 1000 } });
  const a = await ctxA.newPage();
  const b = await ctxB.newPage();
  for (const [p, n] of [[a, 'A'], [b, 'B']]) {
    p.on('pageerror', (e) => { failed = true; console.error('page ' + n + ' error: ' + e.message); });
  }

  // --- sign-in: a wrong token is refused, the right one signs in ---------------------------
  await a.goto(one.url + '/');
  await a.fill('#signin-name', 'shift_lead');
  await a.fill('#signin-token', runner);
  await a.click('#signin-submit');
  await a.waitForFunction(() => document.getElementById('signin-error').textContent.length > 0);
  assert.match(await a.textContent('#signin-error'), /do not match/);
  await a.screenshot({ path: path.join(shots, '01-signin-refused.png') });
  const apiBefore = await a.request.get(one.url + '/api/me');
  assert.equal(apiBefore.status(), 401, 'no session, no API');
  await signIn(a, one.url, 'shift_lead', lead);
  await signIn(b, two.url, 'suite_runner', runner);
  log('signed in at both consoles');

  // --- approve, with a wrong confirmation first; the second console follows live ------------
  const t1 = 'Insert the blue bracket into socket A.';
  const said1 = say(t1);
  const rowB = await openRow(b, t1);  // the second console shows it at the same time
  const hash1 = await openRequestFromQueue(a, t1);
  assert.match(hash1, /^[0-9a-f]{64}$/);
  await a.waitForFunction(() => document.getElementById('req-picture').complete &&
                                document.getElementById('req-picture').naturalWidth > 0);
  assert.match(await a.textContent('#req-bindings'), /s ago/, 'the page shows how old each binding\'s evidence is');
  await a.screenshot({ path: path.join(shots, '02-request.png'), fullPage: true });
  assert.ok(await a.isDisabled('#confirm') || await a.isHidden('#confirm-box'), 'no confirm before the review');
  await a.click('#review');
  await a.waitForSelector('#confirm-box:not([hidden])');
  await a.fill('#confirm-input', 'zzzz');  // never hex: never the hash's start
  await a.click('#confirm');
  await a.waitForFunction(() => document.body.dataset.refused === 'wrong_confirmation');
  await a.screenshot({ path: path.join(shots, '03-wrong-confirmation.png') });
  assert.equal(await a.evaluate(() => document.body.dataset.status), 'open', 'a wrong confirmation decides nothing');
  await a.fill('#confirm-input', hash1.slice(0, 4));
  await a.click('#confirm');
  await statusIs(a, 'ended');
  assert.match(await a.textContent('#req-banner'), /approved by shift_lead at web-one/);
  await a.screenshot({ path: path.join(shots, '04-approved.png') });
  const r1 = await said1;
  assert.equal(r1.json && r1.json.outcome, 'proposal', 'approved: ' + r1.out + r1.err);
  assert.equal(r1.json.topic, 'gc/evaluation', 'an approval runs to its evaluation');
  assert.equal(r1.json.record.pass, true);
  await b.locator('#ended-table tr', { hasText: t1 }).filter({ hasText: 'sent' }).waitFor();
  assert.equal(await rowB.count(), 0, 'the second console no longer offers it');
  await b.screenshot({ path: path.join(shots, '05-second-console.png') });
  log('approved: ' + r1.json.record.detail);

  // --- deny with a reason from the closed list ---------------------------------------------
  const t2 = 'Insert the blue bracket into socket B.';
  const said2 = say(t2);
  await a.goto(one.url + '/');
  await openRequestFromQueue(a, t2);
  await a.click('#deny');  // no reason chosen: nothing is sent
  await a.waitForFunction(() => /choose a reason/.test(document.getElementById('req-error').textContent));
  await a.selectOption('#deny-reason', 'path too close');
  await a.click('#deny');
  await statusIs(a, 'ended');
  assert.match(await a.textContent('#req-banner'), /denied by shift_lead/);
  await a.screenshot({ path: path.join(shots, '06-denied.png') });
  const r2 = await said2;
  assert.equal(r2.json && r2.json.reason, 'approval_denied', r2.out + r2.err);
  log('denied');

  // --- nobody decides: the countdown runs out and the gate fails closed ---------------------
  const t3 = 'Insert the blue bracket into socket C.';
  const said3 = say(t3);
  await a.goto(one.url + '/');
  await openRequestFromQueue(a, t3);
  const left = Number((await a.textContent('#req-countdown')).replace(/[^0-9]/g, ''));
  assert.ok(left > 0 && left <= timeoutS, 'the countdown shows the time left: ' + left);
  await statusIs(a, 'ended', (timeoutS + 10) * 1000);
  assert.match(await a.textContent('#req-banner'), /timed out/);
  assert.ok(await a.isDisabled('#review') && await a.isDisabled('#deny'), 'nothing to decide after the timeout');
  await a.screenshot({ path: path.join(shots, '07-timeout.png') });
  const r3 = await said3;
  assert.equal(r3.json && r3.json.reason, 'approval_timeout', r3.out + r3.err);
  log('timed out');

  // --- a stale tab: B's tab lost its live updates; A approves; B's approval is refused ------
  const t4 = t1;  // said again: a new dialogue, a new request
  const said4 = say(t4);
  await b.goto(two.url + '/');
  await openRow(b, t4);
  await b.route('**/api/events', (route) => route.abort());  // the tab's live stream is cut from here on
  await openRequestFromQueue(b, t4);
  await a.goto(one.url + '/');
  const hash4 = await openRequestFromQueue(a, t4);
  await a.click('#review');
  await a.fill('#confirm-input', hash4.slice(0, 4));
  await a.click('#confirm');
  await statusIs(a, 'ended');
  const r4 = await said4;
  assert.equal(r4.json && r4.json.outcome, 'proposal', r4.out + r4.err);
  assert.equal(await b.evaluate(() => document.body.dataset.status), 'open', 'the stale tab still thinks it open');
  await b.click('#review');
  await b.waitForFunction(() => document.body.dataset.refused === 'ended');
  assert.match(await b.textContent('#req-error'), /ended this request: sent \(shift_lead\)/);
  assert.ok(await b.isDisabled('#review'));
  await b.screenshot({ path: path.join(shots, '08-stale-tab.png'), fullPage: true });
  log('stale tab refused');

  // --- the audit page lists every decision and the timeout ---------------------------------
  await a.goto(one.url + '/audit');
  await a.waitForSelector('#audit-table tbody tr');
  const outcomes = await a.$$eval('#audit-table tbody tr', (rows) => rows.map((r) => r.dataset.outcome));
  for (const o of ['sent', 'denied', 'timeout']) assert.ok(outcomes.includes(o), 'audit lists ' + o + ': ' + outcomes);
  assert.equal(outcomes.filter((o) => o === 'sent').length, 2);
  await a.screenshot({ path: path.join(shots, '09-audit.png'), fullPage: true });

  // --- the ledger: one decision per decided request, each the signed-in approver's ---------
  await new Promise((r) => setTimeout(r, 1600));
  const decisions = ledger('gc/approval_decision');
  const byDialogue = (r) => r.json.dialogue;
  const of = (res) => decisions.filter((d) => d.prov.dialogue === byDialogue(res));
  assert.equal(of(r1).length, 1, 'the wrong confirmation published no decision');
  assert.equal(of(r1)[0].approver, 'shift_lead');
  assert.equal(of(r1)[0].console, 'web-one');
  assert.equal(of(r1)[0].content_sha256, hash1);
  assert.equal(of(r2).length, 1);
  assert.equal(of(r2)[0].decision, 'deny');
  assert.equal(of(r2)[0].comment, 'path too close');
  assert.equal(of(r3).length, 0, 'nobody decided the timed-out request');
  assert.equal(of(r4).length, 1, 'the stale tab published nothing');
  const sent = ledger('gc/sent').map((s) => s.prov.dialogue);
  assert.deepEqual([byDialogue(r1), byDialogue(r4)].filter((d) => sent.includes(d)).length, 2);
  log('ledger: ' + decisions.length + ' decisions, ' + sent.length + ' sent');
} catch (e) {
  failed = true;
  console.error('console_test: FAILED: ' + (e.stack || e));
} finally {
  if (browser) await browser.close();
  for (const p of children) if (p.exitCode === null) p.kill('SIGTERM');
  run(['down'], false);
  if (!failed) fs.rmSync(work, { recursive: true, force: true });
  else console.error('console_test: kept ' + work);
}
console.log(failed ? 'console_test: FAIL' : 'console_test: PASS (screenshots in ' + shots + ')');
process.exit(failed ? 1 : 0);
