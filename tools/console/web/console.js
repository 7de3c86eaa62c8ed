// The groundcell approval console page: a live queue (server-sent events, one per change), a page
// per request with everything the approval gate put in it, two-step approval, deny with a reason
// from the closed list, and the audit trail. Every value is set as text, never as markup.
'use strict';

const $ = (id) => document.getElementById(id);
let me = null;           // {approver, console, deny_reasons}
let clockOffsetMs = 0;   // server clock minus this browser's
let current = null;      // the request shown on a request page
let reviewToken = null;  // step one of an approval, done
let refusedHere = null;  // why the server refused this tab's last action (a stale tab)

async function api(method, path, body) {
  const init = { method, credentials: 'same-origin', headers: {} };
  if (body !== undefined) {
    init.headers['Content-Type'] = 'application/json';
    init.body = JSON.stringify(body);
  }
  const r = await fetch(path, init);
  let j = null;
  try { j = await r.json(); } catch (e) { j = null; }
  return { status: r.status, ok: r.ok, body: j };
}

const serverNow = () => Date.now() + clockOffsetMs;
function secondsLeft(expiresMs) { return Math.max(0, Math.ceil((expiresMs - serverNow()) / 1000)); }
function short(hash) { return hash ? hash.slice(0, 12) : ''; }
function when(ms) { return ms ? new Date(ms).toISOString().replace('T', ' ').slice(0, 23) : ''; }
function cell(tr, text, cls) {
  const td = document.createElement('td');
  td.textContent = text === undefined || text === null ? '' : String(text);
  if (cls) td.className = cls;
  tr.appendChild(td);
  return td;
}
function clear(el) { while (el.firstChild) el.removeChild(el.firstChild); }

function show(section) {
  for (const s of ['signin', 'queue', 'request', 'audit']) $(s).hidden = s !== section;
  document.body.dataset.page = section;
}

// ---- sign-in ------------------------------------------------------------------------------
async function signIn(ev) {
  ev.preventDefault();
  const r = await api('POST', '/api/signin', { name: $('signin-name').value.trim(), token: $('signin-token').value.trim() });
  if (!r.ok) { $('signin-error').textContent = (r.body && r.body.detail) || 'sign-in failed'; return; }
  location.reload();
}

async function signOut() {
  await api('POST', '/api/signout', {});
  location.href = '/';
}

// ---- the live queue -----------------------------------------------------------------------
let queue = [];
function startEvents() {
  const es = new EventSource('/api/events');
  es.addEventListener('open', () => { $('live').textContent = 'live'; $('live').classList.add('on'); });
  es.addEventListener('error', () => { $('live').textContent = 'offline'; $('live').classList.remove('on'); });
  es.addEventListener('queue', (ev) => {
    const data = JSON.parse(ev.data);
    clockOffsetMs = data.now_ms - Date.now();
    queue = data.queue;
    document.body.dataset.version = String(data.version);
    const page = document.body.dataset.page;
    if (page === 'queue') renderQueue();
    if (page === 'request') followRequest();
    if (page === 'audit') loadAudit();
  });
}

function outcomeText(q) {
  if (q.status === 'ended') {
    const e = q.ended;
    const by = e.approver ? ' by ' + e.approver + (e.console ? ' at ' + e.console : '') : '';
    switch (e.outcome) {
      case 'sent': return 'approved' + by + ': sent to the controller';
      case 'denied': return 'denied' + by + (e.detail ? ' (' + e.detail + ')' : '');
      case 'timeout': return 'timed out: nobody decided in time (reject approval_timeout)';
      case 'late': return 'timed out: the decision' + by + ' came after the timeout';
      case 'stale': return 'refused: the scene changed or the evidence aged while deciding (stale_observation)';
      case 'not_authorized': return 'refused: not authorised' + by;
      default: return e.outcome + by;
    }
  }
  if (q.status === 'decided') return q.decided_here.decision + ' sent from this console by ' + q.decided_here.by + '; waiting for the approval gate';
  if (q.status === 'expired') return 'expired: the approval timeout has passed';
  if (q.status === 'superseded') return 'superseded by a newer request of the same dialogue';
  return 'waiting for a decision';
}

function renderQueue() {
  const open = queue.filter((q) => q.status === 'open' || q.status === 'decided');
  const ended = queue.filter((q) => !(q.status === 'open' || q.status === 'decided')).slice(0, 30);
  $('queue-empty').hidden = open.length > 0;
  const body = $('queue-table').tBodies[0];
  clear(body);
  for (const q of open) {
    const tr = document.createElement('tr');
    tr.dataset.id = q.id;
    tr.className = 'req-row';
    const a = document.createElement('a');
    a.href = '/request/' + q.id;
    a.textContent = q.instruction;
    cell(tr, '').appendChild(a);
    cell(tr, q.speaker);
    cell(tr, q.status, 'status');
    cell(tr, secondsLeft(q.expires_ms) + ' s', 'left').dataset.expires = String(q.expires_ms);
    cell(tr, short(q.sha256), 'mono');
    body.appendChild(tr);
  }
  const eb = $('ended-table').tBodies[0];
  clear(eb);
  for (const q of ended) {
    const tr = document.createElement('tr');
    tr.dataset.id = q.id;
    const a = document.createElement('a');
    a.href = '/request/' + q.id;
    a.textContent = q.instruction;
    cell(tr, '').appendChild(a);
    cell(tr, q.status === 'ended' ? q.ended.outcome : q.status, 'status');
    cell(tr, q.ended ? q.ended.approver : '');
    cell(tr, short(q.sha256), 'mono');
    eb.appendChild(tr);
  }
}

// ---- one request --------------------------------------------------------------------------
function num(v, digits, unit) { return typeof v === 'number' ? v.toFixed(digits) + (unit ? ' ' + unit : '') : String(v); }

function renderRequest(r) {
  $('req-instruction').textContent = '\u201c' + r.instruction + '\u201d';
  $('req-meta').textContent = 'said by ' + r.speaker + ' \u00b7 dialogue ' + r.dialogue + ' \u00b7 request ' + r.id +
      ' \u00b7 opened ' + when(r.opened_ms);
  $('req-summary').textContent = r.summary;
  $('req-hash').textContent = r.sha256;
  $('confirm-hint').textContent = '';
  $('req-contract-hash').textContent = r.contract_sha256;
  $('req-contract').textContent = JSON.stringify({ intent: r.intent, goals: r.goals, prohibitions: r.prohibitions }, null, 2);
  if (r.has_picture) $('req-picture').src = '/api/requests/' + r.id + '/picture';
  $('req-picture-note').textContent = r.picture_note;
  const kv = $('req-path').tBodies[0];
  clear(kv);
  const rows = [
    ['minimum clearance', num(r.min_clearance_m * 1000, 1, 'mm')],
    ['axis alignment error', num(r.axis_alignment_error_deg, 2, 'deg')],
    ['path', num(r.path_length_rad, 3, 'rad') + ' over ' + r.path_waypoints + ' waypoints'],
    ['pre-contact pose', poseText(r.precontact_pose)],
    ['contact skill', r.contact_skill || '(none)'],
    ['approved force limit', num(r.max_force_n, 1, 'N')],
    ['oldest evidence', num(r.oldest_evidence_age_ns / 1e6, 0, 'ms') + ' old when the request opened'],
    ['approval timeout', num(r.timeout_s, 0, 's')],
  ];
  for (const [k, v] of rows) {
    const tr = document.createElement('tr');
    cell(tr, k, 'key');
    cell(tr, v);
    kv.appendChild(tr);
  }
  const bb = $('req-bindings').tBodies[0];
  clear(bb);
  for (const b of r.bindings) {
    const tr = document.createElement('tr');
    cell(tr, b.ref);
    cell(tr, (b.instance_label || b.fixture_label || ('#' + b.instance_id)) + (b.part ? ' . ' + b.part : '') +
        (b.asset ? ' (' + b.asset + ', score ' + num(b.score, 2) + ')' : ''));
    const ev = b.evidence || {};
    cell(tr, ev.kind + ' ' + ev.source + (ev.field ? ' ' + ev.field : ''));
    // the record's own wall time of observation, else the request's oldest evidence (the same snapshot)
    const observedMs = Number(ev.observed_wall_ns || 0) / 1e6 || r.opened_ms - Number(r.oldest_evidence_age_ns) / 1e6;
    const age = cell(tr, '', 'age');
    age.dataset.observed = String(observedMs);
    bb.appendChild(tr);
  }
  tickAges();
}

// how old each binding's evidence is now (a request's evidence ages while the person decides)
function tickAges() {
  for (const td of document.querySelectorAll('#req-bindings td.age')) {
    const at = Number(td.dataset.observed);
    td.textContent = at > 0 ? when(at).slice(11) + ' (' + ((serverNow() - at) / 1000).toFixed(1) + ' s ago)' : 'unknown';
  }
}

function renderSkills(r) {
  const sk = $('req-skills');
  clear(sk);
  for (const s of r.skills) {
    const li = document.createElement('li');
    const args = s.args.map((a) => a.name + '=' + argText(a)).join(', ');
    li.textContent = s.skill + ' ' + s.version + '(' + args + ')' + (s.makes_contact ? ' [contact]' : '') +
        ' within ' + num(s.deadline_s, 1, 's');
    sk.appendChild(li);
  }
}

function poseText(p) {
  if (!p || !p.valid) return '(none)';
  const mm = p.position.map((v) => (v * 1000).toFixed(1)).join(', ');
  const q = p.orientation.map((v) => v.toFixed(3)).join(', ');
  return '(' + mm + ') mm in ' + (p.frame.name || p.frame.kind) + ', orientation (x, y, z, w) (' + q + ')';
}

function argText(a) {
  if (a.fixture_label) return a.fixture_label + (a.part ? '.' + a.part : '');
  if (a.entity) return '#' + a.entity + (a.part ? '.' + a.part : '');
  if (a.amount && a.amount.has_value) return a.amount.value + ' ' + a.amount.unit;
  if (a.pose && a.kind && a.kind.includes('pose')) return JSON.stringify(a.pose);
  return a.kind + (a.enum_index ? ':' + a.enum_index : '');
}

function setDecidable(yes, why) {
  for (const id of ['review', 'confirm', 'deny', 'deny-reason', 'confirm-input']) $(id).disabled = !yes;
  if (!yes) $('confirm-box').hidden = true;
  $('req-banner').textContent = why;
  $('req-banner').className = 'banner ' + (yes ? 'open' : 'closed');
}

function followRequest() {
  if (!current) return;
  const q = queue.find((x) => x.id === current.id);
  if (q) Object.assign(current, { status: q.status, ended: q.ended, decided_here: q.decided_here });
  updateStatus();
}

function updateStatus() {
  let status = current.status;
  if (status === 'open' && secondsLeft(current.expires_ms) === 0) status = 'expired';
  if (refusedHere && status === 'open') status = 'refused';
  document.body.dataset.status = status;
  $('req-countdown').textContent = status === 'open' ? secondsLeft(current.expires_ms) + ' s' : '\u2014';
  if (status === 'refused') setDecidable(false, 'refused by the console: ' + refusedHere);
  else setDecidable(status === 'open', outcomeText(Object.assign({}, current, { status })));
}

async function openRequest(id) {
  show('request');
  const r = await api('GET', '/api/requests/' + id);
  if (!r.ok) { $('req-error').textContent = (r.body && r.body.detail) || 'no such request'; setDecidable(false, ''); return; }
  clockOffsetMs = r.body.now_ms - Date.now();
  current = r.body;
  renderRequest(current);
  renderSkills(current);
  updateStatus();
  setInterval(() => { updateStatus(); tickAges(); }, 250);  // the countdown (a display timer, not a request)
}

function refused(r) {
  const b = r.body || {};
  $('req-error').textContent = 'refused (' + (b.refused || r.status) + '): ' + (b.detail || '');
  document.body.dataset.refused = b.refused || String(r.status);
  if (['ended', 'expired', 'superseded', 'decided', 'unknown_request'].includes(b.refused)) {
    refusedHere = b.detail || b.refused;
    updateStatus();
  }
}

async function startReview() {
  $('req-error').textContent = '';
  const r = await api('POST', '/api/requests/' + current.id + '/review', { sha256: current.sha256 });
  if (!r.ok) return refused(r);
  reviewToken = r.body.review;
  $('confirm-box').hidden = false;
  $('confirm-input').value = '';
  $('confirm-input').focus();
}

async function confirmApproval() {
  $('req-error').textContent = '';
  const r = await api('POST', '/api/requests/' + current.id + '/approve',
                      { sha256: current.sha256, review: reviewToken, confirm: $('confirm-input').value });
  if (!r.ok) return refused(r);
  $('confirm-box').hidden = true;
  document.body.dataset.decision = r.body.decision_id;
}

async function deny() {
  $('req-error').textContent = '';
  const reason = $('deny-reason').value;
  if (!reason) { $('req-error').textContent = 'choose a reason for the deny'; return; }
  const r = await api('POST', '/api/requests/' + current.id + '/deny', { sha256: current.sha256, reason });
  if (!r.ok) return refused(r);
  document.body.dataset.decision = r.body.decision_id;
}

// ---- the audit ----------------------------------------------------------------------------
async function loadAudit() {
  const r = await api('GET', '/api/audit');
  if (!r.ok) return;
  const body = $('audit-table').tBodies[0];
  clear(body);
  for (const a of r.body.audit) {
    const tr = document.createElement('tr');
    tr.dataset.request = a.request_id;
    tr.dataset.outcome = a.outcome;
    cell(tr, when(a.decided_ms));
    cell(tr, a.instruction);
    cell(tr, a.approver);
    cell(tr, a.console);
    cell(tr, a.decision);
    cell(tr, a.outcome, 'status');
    cell(tr, short(a.decision_sha256 || a.request_sha256), 'mono');
    cell(tr, a.detail);
    body.appendChild(tr);
  }
}

// ---- start --------------------------------------------------------------------------------
async function main() {
  $('signin-form').addEventListener('submit', signIn);
  $('signout').addEventListener('click', signOut);
  $('review').addEventListener('click', startReview);
  $('confirm').addEventListener('click', confirmApproval);
  $('cancel-review').addEventListener('click', () => { $('confirm-box').hidden = true; reviewToken = null; });
  $('deny').addEventListener('click', deny);
  const r = await api('GET', '/api/me');
  if (!r.ok) { show('signin'); return; }
  me = r.body;
  $('who').textContent = me.approver + ' at ' + me.console;
  $('signout').hidden = false;
  for (const reason of me.deny_reasons) {
    const o = document.createElement('option');
    o.value = reason;
    o.textContent = reason;
    $('deny-reason').appendChild(o);
  }
  const m = location.pathname.match(/^\/request\/(\d+)$/);
  if (m) await openRequest(m[1]);
  else if (location.pathname === '/audit') { show('audit'); await loadAudit(); }
  else {
    show('queue');
    setInterval(() => { for (const td of document.querySelectorAll('td.left')) td.textContent = secondsLeft(Number(td.dataset.expires)) + ' s'; }, 500);
  }
  startEvents();
}

main();
