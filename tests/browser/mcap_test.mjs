// The MCAP recordings read by standard tooling, not by groundcell's own reader (issue "The
// evidence bundle", item 1). A suite run's ledger (tests/data/recording_suite.yaml) and a
// `groundcell record --all` of the same run are each read with npm @mcap/core: once as a stream
// with every CRC checked, once through the summary (chunk indexes, statistics) as a seeking
// reader does. Every message is decoded with @foxglove/omgidl-serialization from the IDL text the
// file stores as its schema, and each field compared with the project's own JSON view of the same
// record (`groundcell echo FILE`). A cut and a changed copy of the ledger must be refused by both
// @mcap/core and `groundcell echo`.
//
//   node tests/browser/mcap_test.mjs      (GC_BIN: the directory of the groundcell binary)
import assert from 'node:assert/strict';
import { spawn, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

import { McapIndexedReader, McapStreamReader } from '@mcap/core';
import { loadDecompressHandlers } from '@mcap/support';
import { parseIDL } from '@foxglove/omgidl-parser';
import { MessageReader } from '@foxglove/omgidl-serialization';
import Ajv2020 from 'ajv/dist/2020.js';
import crypto from 'node:crypto';

const here = path.dirname(fileURLToPath(import.meta.url));
const source = path.resolve(here, '../..');
const bin = process.env.GC_BIN || path.join(source, 'build/bin');
const groundcell = path.join(bin, 'groundcell');
const domain = process.env.GC_MCAP_DOMAIN || '84';
const work = fs.mkdtempSync(path.join(os.tmpdir(), 'gc-mcap-'));
const env = { ...process.env, GROUNDCELL_DOMAIN: domain };
const log = (...a) => console.log('[' + new Date().toISOString().slice(11, 23) + ']', ...a);

function gc(args, check = true) {
  const r = spawnSync(groundcell, args, { env, encoding: 'utf8', timeout: 300000, maxBuffer: 256 << 20 });
  if (check && r.status !== 0) throw new Error('groundcell ' + args.join(' ') + ' exited ' + r.status + ':\n' + r.stdout + r.stderr);
  return r;
}

// The project's JSON view prints 64-bit integers as numbers; read them as exact decimal strings.
function parseExact(line) {
  return JSON.parse(line.replace(/([:\[,]\s*)(-?\d{16,})(?=\s*[,\]}])/g, '$1"$2"'));
}

/** The JSON view's name of an enumerator: the enum's UPPER_SNAKE prefix dropped, lower case. */
function enumName(enumDef, value) {
  const e = enumDef.definitions.find((d) => d.value === value);
  assert.ok(e, enumDef.name + ' has no enumerator ' + value);
  const prefix = enumDef.name.split('::').pop().replace(/(?<!^)(?=[A-Z])/g, '_').toUpperCase() + '_';
  return e.name.startsWith(prefix) ? e.name.slice(prefix.length).toLowerCase() : e.name.toLowerCase();
}

let fieldsCompared = 0;

/** Compares a decoded value of IDL type `field` with the JSON view's value, field by field. */
function same(defs, field, decoded, view, where) {
  if (field.isArray) {
    const items = Array.from(decoded);
    assert.ok(Array.isArray(view), where + ': an array in the file, not in the JSON view');
    assert.equal(items.length, view.length, where + ': length');
    items.forEach((v, i) => same(defs, { ...field, isArray: false }, v, view[i], where + '[' + i + ']'));
    return;
  }
  if (field.isComplex) {
    const def = defs.get(field.type);
    assert.ok(def, where + ': no definition of ' + field.type);
    for (const f of def.definitions) {
      if (f.isConstant) continue;
      assert.ok(f.name in view, where + '.' + f.name + ': in the file, not in the JSON view');
      same(defs, f, decoded[f.name], view[f.name], where + '.' + f.name);
    }
    const extra = Object.keys(view).filter((k) => !def.definitions.some((f) => f.name === k));
    assert.deepEqual(extra, [], where + ': JSON view fields the IDL does not have');
    return;
  }
  fieldsCompared++;
  if (field.enumType) {
    assert.equal(enumName(defs.get(field.enumType), decoded), view, where);
  } else if (typeof decoded === 'bigint') {
    assert.equal(decoded.toString(), String(view), where);
  } else if (field.type === 'float32') {
    assert.equal(decoded, Math.fround(view), where);
  } else {
    assert.equal(decoded, view, where);
  }
}

function readableOf(bytes) {
  return {
    size: async () => BigInt(bytes.length),
    read: async (offset, length) => bytes.subarray(Number(offset), Number(offset + length)),
  };
}

const decompress = await loadDecompressHandlers();

/** Every record of the stream, with CRCs checked; throws on anything malformed or unfinished. */
function streamRecords(bytes) {
  const reader = new McapStreamReader({ decompressHandlers: decompress, validateCrcs: true });
  reader.append(bytes);
  const out = [];
  for (let r; (r = reader.nextRecord()) != undefined;) out.push(r);
  if (!reader.done()) throw new Error('the stream reader did not reach the end of the file: unfinished');
  return out;
}

/** Reads one recording both ways and checks every message against `groundcell echo`. */
async function check(file, what) {
  const bytes = fs.readFileSync(file);
  const records = streamRecords(bytes);
  const kinds = new Set(records.map((r) => r.type));
  for (const k of ['Header', 'Schema', 'Channel', 'Message', 'DataEnd', 'Footer']) assert.ok(kinds.has(k), what + ': no ' + k);
  const schemas = new Map(records.filter((r) => r.type === 'Schema').map((s) => [s.id, s]));
  const channels = new Map(records.filter((r) => r.type === 'Channel').map((c) => [c.id, c]));
  const messages = records.filter((r) => r.type === 'Message');

  const view = gc(['echo', file]).stdout.split('\n').filter(Boolean).map(parseExact);
  assert.equal(messages.length, view.length, what + ': the stream and groundcell echo hold as many messages');
  const readers = new Map();
  messages.forEach((m, i) => {
    const ch = channels.get(m.channelId);
    const schema = schemas.get(ch.schemaId);
    assert.equal(ch.messageEncoding, 'cdr');
    assert.equal(schema.encoding, 'omgidl');
    assert.equal(ch.topic, view[i].topic, what + ': message ' + i + ' topic');
    assert.equal(ch.metadata.get('record_type'), view[i].type);
    assert.equal(m.logTime.toString(), String(view[i].received_wall_ns));
    assert.equal(m.publishTime.toString(), String(view[i].published_wall_ns));
    if (!readers.has(schema.id)) {
      const defs = parseIDL(new TextDecoder().decode(schema.data));
      readers.set(schema.id, { reader: new MessageReader(schema.name, defs), defs: new Map(defs.map((d) => [d.name, d])) });
    }
    const { reader, defs } = readers.get(schema.id);
    const decoded = reader.readMessage(m.data);
    same(defs, { type: schema.name, isComplex: true }, decoded, view[i].record, ch.topic + '#' + m.sequence);
  });

  // a seeking reader: the summary, its statistics and chunk indexes, messages by topic
  const indexed = await McapIndexedReader.Initialize({ readable: readableOf(bytes), decompressHandlers: decompress });
  assert.ok(indexed.chunkIndexes.length >= 1, what + ': chunk indexes');
  assert.equal(Number(indexed.statistics.messageCount), messages.length);
  assert.equal(indexed.statistics.channelCount, channels.size);
  let seen = 0;
  for await (const m of indexed.readMessages()) seen += m.data.length > 0 ? 1 : 0;
  assert.equal(seen, messages.length, what + ': the indexed reader finds every message');
  const topic = 'gc/intent';
  let intents = 0;
  for await (const m of indexed.readMessages({ topics: [topic] })) intents += indexed.channelsById.get(m.channelId).topic === topic ? 1 : 0;
  assert.equal(intents, view.filter((v) => v.topic === topic).length, what + ': messages of one topic, by index');
  log(what + ': ' + messages.length + ' messages on ' + new Set(view.map((v) => v.topic)).size + ' topics, ' +
      indexed.chunkIndexes.length + ' chunks, ' + bytes.length + ' bytes: every one decoded and compared');
  return view;
}

let failed = false;
let recorder;
try {
  const out = path.join(work, 'out');
  const recFile = path.join(work, 'record.mcap');
  // `groundcell record` of every topic while the suite runs, on the run's domain (both plain DDS:
  // a recorder outside the run's PKI would see nothing of a secure mesh)
  recorder = spawn(groundcell, ['record', '--all', '--insecure', '-o', recFile], { env, stdio: ['ignore', 'pipe', 'pipe'] });
  let recErr = '';
  recorder.stderr.on('data', (d) => { recErr += d; });
  await new Promise((r) => setTimeout(r, 1500));
  const run = gc(['run', path.join(source, 'tests/data/recording_suite.yaml'), '--insecure', '--out', out], false);
  assert.equal(run.status, 0, 'the suite run failed:\n' + run.stdout + run.stderr);
  await new Promise((r) => setTimeout(r, 500));
  recorder.kill('SIGINT');
  const code = await new Promise((r) => recorder.on('exit', r));
  assert.equal(code, 0, 'groundcell record exited ' + code + ': ' + recErr);
  assert.ok(!fs.existsSync(recFile + '.partial'), 'the recorder left its partial file');

  const ledgerFile = path.join(out, 'run', 'ledger.mcap');
  const ledger = await check(ledgerFile, 'ledger');
  const topics = new Set(ledger.map((v) => v.topic));
  for (const t of ['gc/instruction', 'gc/answer', 'gc/intent', 'gc/proposal', 'gc/projected', 'gc/approval_request',
    'gc/approval_decision', 'gc/sent', 'gc/executed', 'gc/evaluation', 'gc/verdict', 'gc/scene']) {
    assert.ok(topics.has(t), 'the ledger holds ' + t);
  }
  const recorded = await check(recFile, 'groundcell record');
  // the recorder saw the same records as the ledger: the same canonical hashes per topic
  for (const t of ['gc/intent', 'gc/proposal', 'gc/executed', 'gc/evaluation']) {
    const a = ledger.filter((v) => v.topic === t).map((v) => v.hash).sort();
    const b = recorded.filter((v) => v.topic === t).map((v) => v.hash).sort();
    assert.deepEqual(b, a, 'groundcell record and the ledger hold the same ' + t + ' records');
  }

  // the evidence bundle beside the report: every artifact of the index there, with its hash; the
  // typed contract's JSON Schema (generated from the IDL) accepts every contract the run recorded
  const index = JSON.parse(fs.readFileSync(path.join(out, 'bundle_index.json'), 'utf8'));
  const names = ['instruction_contract_schema', 'instruction_suite', 'entity_grounding_ledger', 'scene_graph_snapshot',
    'affordance_hypotheses', 'grounded_task_contract', 'skill_selection_trace', 'ambiguity_rejection_report',
    'proposal_execution_lineage', 'synchronized_trace', 'fault_injection', 'grounding_receipt'];
  assert.deepEqual(index.artifacts.map((a) => a.artifact), names, 'the twelve artifacts, in order');
  const artifact = {};
  for (const a of index.artifacts) {
    const text = fs.readFileSync(path.join(out, a.file));
    assert.equal(crypto.createHash('sha256').update(text).digest('hex'), a.sha256, a.file + ': its hash in the index');
    artifact[a.artifact] = a.file.endsWith('.jsonl')
      ? text.toString('utf8').split('\n').filter(Boolean).map(parseExact)
      : (a.artifact === 'instruction_contract_schema' ? JSON.parse(text.toString('utf8')) : parseExact(text.toString('utf8')));
  }
  const ajv = new Ajv2020({ strict: true, allErrors: true });
  const validate = ajv.compile(artifact.instruction_contract_schema);
  const intents = ledger.filter((v) => v.topic === 'gc/intent');
  assert.ok(intents.length >= 3);
  for (const v of intents) {
    // the view's 64-bit integers were read as strings above; the schema's are integers
    const record = JSON.parse(JSON.stringify(v.record), (k, x) => (typeof x === 'string' && /^-?\d{16,}$/.test(x) ? Number(x) : x));
    assert.ok(validate(record), 'the contract schema accepts ' + v.record.prov.dialogue + ': ' + ajv.errorsText(validate.errors));
  }
  const broken = JSON.parse(JSON.stringify(intents[0].record), (k, x) => (typeof x === 'string' && /^-?\d{16,}$/.test(x) ? Number(x) : x));
  broken.intent.goals[0].kind = 'teleported';
  assert.ok(!validate(broken), 'the contract schema refuses an unknown goal kind');
  // the time line holds every case's records in publication order, each one the ledger recorded
  const trace = artifact.synchronized_trace;
  const inLedger = new Set(ledger.map((v) => String(v.record.id)));
  for (let i = 1; i < trace.length; ++i) assert.ok(BigInt(trace[i].event_wall_ns) >= BigInt(trace[i - 1].event_wall_ns));
  for (const t of trace) assert.ok(inLedger.has(String(t.record_id)), t.topic + ' ' + t.record_id + ' is in the ledger');
  assert.equal(artifact.grounding_receipt.format, 'groundcell.grounding_receipt/1');
  assert.equal(artifact.instruction_suite.suite.cases.length, 4);
  const executed = artifact.affordance_hypotheses.filter((a) => a.case === 'rec-execute');
  assert.ok(executed.some((a) => a.candidates.some((c) => c.kind === 'grasp' && c.chosen && c.geometry.evaluated)),
    'the executed case grasped a candidate the geometry gate evaluated');
  assert.equal(artifact.scene_graph_snapshot.length, 4, 'one scene snapshot per case');
  assert.ok(artifact.ambiguity_rejection_report.some((r) => r.outcome === 'clarify' && r.reason === 'unit_missing'));
  log('bundle: ' + index.artifacts.length + ' artifacts, hashes as indexed; ' + intents.length + ' contracts valid against the schema');

  // a cut copy and one with a message changed inside a chunk are refused by @mcap/core and by
  // groundcell; a byte changed anywhere else (a message index, a channel) is caught by groundcell's
  // check of the data section's CRC, which @mcap/core's readers do not make
  const bytes = fs.readFileSync(ledgerFile);
  const firstChunk = (await McapIndexedReader.Initialize({ readable: readableOf(bytes), decompressHandlers: decompress }))
    .chunkIndexes[0];
  const chunkHeader = 1 + 8 + 8 + 8 + 8 + 4 + 4 + 'zstd'.length + 8;
  const cut = bytes.subarray(0, Math.floor(bytes.length * 0.6));
  const inChunk = Buffer.from(bytes);
  inChunk[Number(firstChunk.chunkStartOffset) + chunkHeader + 200] ^= 0x5a;
  const elsewhere = Buffer.from(bytes);
  elsewhere[Number(firstChunk.chunkStartOffset + firstChunk.chunkLength) + 12] ^= 0x5a;  // its first message index
  for (const [name, bad, standard] of [['cut', cut, true], ['chunk-changed', inChunk, true], ['index-changed', elsewhere, false]]) {
    if (standard) {
      assert.throws(() => streamRecords(bad), undefined, name + ' copy read as valid by McapStreamReader');
      await assert.rejects(McapIndexedReader.Initialize({ readable: readableOf(bad), decompressHandlers: decompress })
        .then(async (r) => { for await (const m of r.readMessages()) void m; }), undefined, name + ' copy read as valid by McapIndexedReader');
    }
    const f = path.join(work, name + '.mcap');
    fs.writeFileSync(f, bad);
    const r = gc(['echo', f], false);
    assert.equal(r.status, 2, 'groundcell echo of the ' + name + ' copy exits 2');
    assert.equal(r.stdout, '', 'groundcell echo of the ' + name + ' copy prints no record');
    assert.match(r.stderr, name === 'cut' ? /unfinished/ : /CRC|decompress|does not/, r.stderr);
    log(name + ' copy refused: ' + r.stderr.trim());
  }
  log('fields compared: ' + fieldsCompared);
} catch (e) {
  failed = true;
  console.error('mcap_test: FAILED: ' + (e.stack || e));
} finally {
  if (recorder && recorder.exitCode === null) recorder.kill('SIGKILL');
  if (!failed) fs.rmSync(work, { recursive: true, force: true });
  else console.error('mcap_test: kept ' + work);
}
console.log(failed ? 'mcap_test: FAIL' : 'mcap_test: PASS');
process.exit(failed ? 1 : 0);
