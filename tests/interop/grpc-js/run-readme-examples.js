#!/usr/bin/env node
// Manual interop check (not in CI; see README.md here): starts ltlcg-mock-llm (MOCK LLM, the demo
// fixtures) and ltlcg-server on loopback ports, then, with a gRPC client that is not ours
// (grpc-js + @bufbuild/protobuf) and learns the API through server reflection alone:
//   1. lists the services, describes PlannerService, checks grpc.health.v1.Health and that every
//      file the server's descriptors import is itself served by reflection;
//   2. runs every grpcurl example of the repository's README.md exactly as printed, in bash,
//      with `grpcurl` bound to grpcurl.js and localhost:50051 replaced by the test server, and
//      asserts on each answer; the example that uses `authorization: Bearer` runs against a
//      second server started with --auth_token_file.
// Exit 0 when everything holds; every failed assertion is printed (and the scratch directory
// with the servers' logs is kept).
//
//   node run-readme-examples.js [--bin BUILD/bin]     (default: $LTLCG_BIN_DIR or ../../../build/bin)
'use strict';

const { spawn, spawnSync } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');
const { fromBinary } = require('@bufbuild/protobuf');
const { anyUnpack } = require('@bufbuild/protobuf/wkt');
const { ReflectionClient, RpcError, describe } = require('./reflection-client');

const repo = path.resolve(__dirname, '../../..');
const argBin = process.argv.indexOf('--bin');
const bin = path.resolve(argBin > 0 ? process.argv[argBin + 1]
  : process.env.LTLCG_BIN_DIR || path.join(repo, 'build/bin'));
const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'ltlcg-grpc-js-'));
const children = [];
const failures = [];
let checks = 0;

function check(ok, what) {
  checks++;
  if (ok) console.log(`  ok    ${what}`);
  else { console.log(`  FAIL  ${what}`); failures.push(what); }
}

// Starts a process and resolves with "HOST:PORT" from its "listening on HOST:PORT" line.
function start(name, exe, args) {
  return new Promise((resolve, reject) => {
    if (!fs.existsSync(exe)) { reject(new Error(`${exe} missing: build ltlcg-server ltlcg-mock-llm first`)); return; }
    const log = fs.openSync(path.join(tmp, `${name}.log`), 'w');
    const child = spawn(exe, args, { stdio: ['ignore', 'pipe', log], cwd: repo });
    children.push(child);
    let out = '';
    const timer = setTimeout(() => reject(new Error(`${name} never said 'listening on' (${tmp}/${name}.log)`)), 30000);
    child.stdout.on('data', (d) => {
      out += d;
      fs.appendFileSync(path.join(tmp, `${name}.log`), d);
      const m = out.match(/listening on (\S+)/);
      if (m) { clearTimeout(timer); resolve(m[1]); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`${name} exited ${code} (${tmp}/${name}.log)`)); });
  });
}

// The ```sh blocks of README.md that run grpcurl.
function readmeBlocks() {
  const text = fs.readFileSync(path.join(repo, 'README.md'), 'utf8');
  const blocks = [...text.matchAll(/```sh\n([\s\S]*?)```/g)].map((m) => m[1]);
  return blocks.filter((b) => /(^|[|(]\s*)grpcurl /m.test(b));
}

// Runs one README block in bash (set -euo pipefail) with grpcurl = grpcurl.js; returns the
// logged calls.
function runBlock(block, target, cwd) {
  const logFile = path.join(tmp, `calls-${Math.random().toString(36).slice(2)}.jsonl`);
  const script = `set -euo pipefail\ngrpcurl() { node ${JSON.stringify(path.join(__dirname, 'grpcurl.js'))} "$@"; }\n`
    + block.replaceAll('localhost:50051', target);
  const r = spawnSync('bash', ['-c', script], {
    cwd, env: { ...process.env, GRPCURL_JS_LOG: logFile }, encoding: 'utf8', timeout: 120000,
  });
  process.stdout.write(r.stdout.split('\n').map((l) => `    | ${l}`).join('\n') + '\n');
  if (r.stderr) process.stdout.write(r.stderr.split('\n').map((l) => `    ! ${l}`).join('\n') + '\n');
  check(r.status === 0, `the README block ran to the end (bash exit ${r.status})`);
  if (!fs.existsSync(logFile)) return [];
  return fs.readFileSync(logFile, 'utf8').trim().split('\n').map((l) => JSON.parse(l));
}

const METHODS = ['CreateSession', 'GetSession', 'ListSessions', 'DeleteSession', 'UploadMap',
  'UploadMapStream', 'StreamPointCloud', 'Translate', 'Plan', 'Execute'];
const STREAMING = { UploadMapStream: 'client', StreamPointCloud: 'client', Execute: 'bidi' };
const P = 'ltlcodegen.v1.PlannerService';

// What each README example must answer (keyed by the method the example calls).
const EXPECT = {
  list: (c) => {
    for (const s of [P, 'grpc.health.v1.Health', 'grpc.reflection.v1alpha.ServerReflection']) {
      check(c.responses.includes(s), `list: ${s}`);
    }
  },
  describe: (c) => {
    const text = c.responses.join('\n');
    for (const m of METHODS) {
      const s = STREAMING[m];
      const re = new RegExp(`rpc ${m} \\( ${s ? 'stream ' : ''}\\.ltlcodegen\\.v1\\.\\w+ \\) returns \\( ${s === 'bidi' ? 'stream ' : ''}\\.ltlcodegen\\.v1\\.\\w+ \\)`);
      check(re.test(text), `describe: rpc ${m}${s ? ` (${s} streaming)` : ''}`);
    }
  },
  'grpc.health.v1.Health/Check': (c) => check(c.responses[0]?.status === 'SERVING', 'Health/Check: SERVING'),
  [`${P}/CreateSession`]: (c) => {
    const s = c.responses[0] || {};
    check(/^\S+$/.test(s.sessionId || ''), `CreateSession: sessionId ${s.sessionId}`);
    check(s.name === c.requests[0].name, `CreateSession: name "${s.name}"`);
    check(/^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?Z$/.test(s.createTime || ''), `CreateSession: createTime as RFC 3339 (${s.createTime})`);
  },
  [`${P}/UploadMap`]: (c) => {
    const m = (c.responses[0] || {}).map || {};
    const file = JSON.parse(c.requests[0].gridJson);
    check(m.width === file.width && m.height === file.height, `UploadMap: ${m.width}x${m.height} as the file`);
    const names = file.classes.map((k) => k.name).filter((n) => !['free', 'null', 'unknown'].includes(n));
    check(names.every((n) => (m.propositions || []).includes(n)), `UploadMap: propositions ${m.propositions}`);
    check(m.version === '1' && m.source === 'grid_json', `UploadMap: version "${m.version}" (int64 as a JSON string), source ${m.source}`);
    check(m.numSafeCells > 0, `UploadMap: ${m.numSafeCells} safe cells`);
    const largest = Number(m.largestComponentCells);
    check(m.numSafeComponents >= 1 && typeof m.largestComponentCells === 'string' && largest > 0 && largest <= m.numSafeCells,
      `UploadMap: ${m.numSafeComponents} safe component(s), the largest "${m.largestComponentCells}" cells (int64 as a JSON string)`);
  },
  [`${P}/Translate`]: (c) => {
    const t = c.responses[0] || {};
    check(t.status === 'TRANSLATION_STATUS_OK', `Translate: ${t.status} "${t.formula}"`);
    check(/kitchen/.test(t.formula) && /sofa/.test(t.formula) && /!\s*chair/.test(t.formula), 'Translate: kitchen, sofa and !chair in the formula');
    check(/def question/.test(t.code || ''), 'Translate: the generated code comes back');
    check(t.model === 'mock', `Translate: model ${t.model} (the MOCK LLM)`);
  },
  [`${P}/Plan`]: (c) => {
    const p = c.responses[0] || {};
    check(p.cost > 0 && (p.cells || []).length > 1, `Plan: cost ${p.cost} m over ${(p.cells || []).length} cells`);
    check((p.states || []).length === (p.cells || []).length, 'Plan: one automaton state per cell');
    check((p.waypoints || []).length >= 1, `Plan: ${(p.waypoints || []).length} waypoints`);
    check(typeof p.expanded === 'string' && Number(p.expanded) > 0, `Plan: expanded "${p.expanded}"`);
  },
  [`${P}/GetSession`]: (c) => check(c.responses[0]?.map?.version === '1', 'GetSession: the uploaded map is there'),
  [`${P}/ListSessions`]: (c) => check((c.responses[0]?.sessions || []).length >= 1, `ListSessions: ${(c.responses[0]?.sessions || []).length} session(s)`),
  [`${P}/DeleteSession`]: (c) => check(c.code === 'OK', 'DeleteSession: OK'),
};

async function reflectionChecks(target) {
  console.log('== reflection, from nothing');
  const client = new ReflectionClient(target);
  try {
    const services = await client.listServices();
    console.log(`    services: ${services.join(', ')}`);
    for (const s of [P, 'grpc.health.v1.Health']) {
      try {
        const reg = await client.loadSymbol(s);
        check(!!reg.getService(s), `${s}: descriptors and every import served`);
      } catch (e) { check(false, `${s}: ${e.message}`); }
    }
    console.log(`    files: ${[...client.files.keys()].join(', ')}`);
    console.log(describe(client.registry, P).split('\n').map((l) => `    ${l}`).join('\n'));
    const health = async (service) => {
      try { return (await client.invoke('grpc.health.v1.Health/Check', [{ service }]))[0].status; }
      catch (e) { return e instanceof RpcError ? e.codeName : e.message; }
    };
    check(await health(P) === 'SERVING', `Health/Check {"service":"${P}"}: SERVING`);
    check(await health('no.such.Service') === 'NOT_FOUND', 'Health/Check of an unknown service: NOT_FOUND');
    try {
      await client.invoke(`${P}/UploadMap`, [{ sessionId: 'nope', gridJson: '{}' }]);
      check(false, 'UploadMap into an unknown session fails');
    } catch (e) { check(e.codeName === 'NOT_FOUND', `UploadMap into an unknown session: ${e.codeName} (${e.message})`); }
    await diagnosisCheck(client);
    await executeCheck(client);
  } finally { client.close(); }
}

// FAILED_PRECONDITION for an infeasible task carries google.rpc.Status details with an
// ltlcodegen.v1.PlanDiagnosis: both types must be obtainable through reflection alone.
async function diagnosisCheck(client) {
  const map = fs.readFileSync(path.join(repo, 'deploy/demo/apartment.json'), 'utf8');
  const { sessionId } = (await client.invoke(`${P}/CreateSession`, [{ name: 'diagnosis' }]))[0];
  await client.invoke(`${P}/UploadMap`, [{ sessionId, gridJson: map }]);
  let err = null;
  try {
    await client.invoke(`${P}/Plan`, [{ sessionId, formula: 'F nosuch_object', start: { position: { x: 2, y: 2 } } }]);
  } catch (e) { err = e; }
  check(err?.codeName === 'FAILED_PRECONDITION', `Plan of 'F nosuch_object': ${err?.codeName} (${err?.message})`);
  if (!err?.statusDetails) { check(false, 'FAILED_PRECONDITION carries grpc-status-details-bin'); return; }
  try {
    const reg = await client.loadSymbol('google.rpc.Status');
    const status = fromBinary(reg.getMessage('google.rpc.Status'), err.statusDetails);
    const unpacked = status.details.map((any) => anyUnpack(any, reg));
    const diag = unpacked.find((m) => m?.$typeName === 'ltlcodegen.v1.PlanDiagnosis');
    check(!!diag && /nosuch_object/.test(diag.diagnosis),
      `status details: google.rpc.Status + ltlcodegen.v1.PlanDiagnosis via reflection ("${diag?.diagnosis?.slice(0, 60)}...")`);
  } catch (e) { check(false, `status details decode: ${e.message}`); }
}

// Execute (bidi streaming) through reflection: a robot that drives through the centre of every
// cell of the plan it gets must see PLAN, PROGRESS ... and DONE, and an OK end of the stream.
async function executeCheck(client) {
  const map = fs.readFileSync(path.join(repo, 'deploy/demo/apartment.json'), 'utf8');
  const { sessionId } = (await client.invoke(`${P}/CreateSession`, [{ name: 'execute' }]))[0];
  const info = (await client.invoke(`${P}/UploadMap`, [{ sessionId, gridJson: map }]))[0].map;
  const res = info.resolution; const ox = info.originX || 0; const oy = info.originY || 0;
  const stream = await client.openBidi(`${P}/Execute`);
  const events = [];
  const finished = new Promise((resolve) => {
    stream.call.on('error', (e) => resolve(new RpcError(e).codeName));
    stream.call.on('end', () => resolve('OK'));
  });
  let t = 0;
  stream.call.on('data', (u) => {
    events.push(u.event);
    if (u.event === 'EXECUTE_EVENT_PLAN') {
      for (const c of u.plan.cells) {
        stream.write({ odometry: { t: t += 0.1, x: ox + ((c.col || 0) + 0.5) * res, y: oy + ((c.row || 0) + 0.5) * res } });
      }
    }
  });
  stream.write({ start: { sessionId, formula: 'F kitchen & G !chair' } });
  stream.write({ odometry: { t: 0, x: 2, y: 2, yaw: 0 } });
  const status = await finished;
  stream.end();
  const counts = events.reduce((m, e) => ({ ...m, [e]: (m[e] || 0) + 1 }), {});
  console.log(`    Execute events: ${JSON.stringify(counts)}, stream ${status}`);
  check(events[0] === 'EXECUTE_EVENT_PLAN' && events.includes('EXECUTE_EVENT_PROGRESS')
    && events.at(-1) === 'EXECUTE_EVENT_DONE' && status === 'OK', 'Execute (bidi): PLAN, PROGRESS..., DONE, OK');
}

async function main() {
  for (const tool of ['bash', 'jq']) {
    if (spawnSync('sh', ['-c', `command -v ${tool}`]).status !== 0) {
      console.error(`run-readme-examples: ${tool} is missing (apt-get install ${tool}); the README examples use it`);
      process.exit(2);
    }
  }
  console.log(`== binaries ${bin}, scratch ${tmp}`);
  console.log('== ltlcg-mock-llm: the MOCK LLM (canned demo fixtures, not a model)');
  const llm = await start('mock-llm', path.join(bin, 'ltlcg-mock-llm'),
    ['--port', '0', '--fixtures', path.join(repo, 'deploy/demo/mock-llm-fixtures.jsonl')]);
  const serverArgs = ['--listen=127.0.0.1:0', '--metrics_listen=', `--llm_url=http://${llm}/v1`,
    '--llm_model=mock', `--prompt_dir=${path.join(repo, 'prompts')}`];
  const target = await start('server', path.join(bin, 'ltlcg-server'), serverArgs);
  console.log(`    mock LLM ${llm}, ltlcg-server ${target}`);

  await reflectionChecks(target);

  const token = 'interop-check-token';
  fs.writeFileSync(path.join(tmp, 'token.txt'), `${token}\n`);
  let authTarget = null;
  const blocks = readmeBlocks();
  check(blocks.length >= 2, `README.md: ${blocks.length} grpcurl blocks (the examples, the token one)`);
  const seen = new Set();
  for (const block of blocks) {
    const auth = /authorization:/.test(block);
    if (auth && !authTarget) {
      authTarget = await start('server-auth', path.join(bin, 'ltlcg-server'),
        [...serverArgs, `--auth_token_file=${path.join(tmp, 'token.txt')}`]);
      // README: reflection needs no token; a session made with the token is what it lists.
      const withToken = new ReflectionClient(authTarget, { headers: [['authorization', `Bearer ${token}`]] });
      const bare = new ReflectionClient(authTarget);
      try {
        check((await bare.listServices()).includes(P), 'auth server: reflection without a token');
        await withToken.invoke(`${P}/CreateSession`, [{ name: 'with-token' }]);
      } finally { withToken.close(); bare.close(); }
    }
    console.log(`== README block (${auth ? `server with --auth_token_file=token.txt, run in ${tmp}` : 'server without auth, run in the repo'})`);
    const calls = runBlock(block, auth ? authTarget : target, auth ? tmp : repo);
    for (const c of calls) {
      console.log(`  -- grpcurl ${c.args.slice(0, -1).map((a) => (a.length > 60 ? `${a.slice(0, 57)}...` : a)).join(' ')} ${c.args.at(-1)}: ${c.code}`);
      check(c.code === 'OK', `${c.method}: ${c.code}${c.message ? ` (${c.message})` : ''}`);
      if (c.code === 'OK' && EXPECT[c.method]) { EXPECT[c.method](c); seen.add(c.method); }
      if (auth && c.method.startsWith(P)) {
        // The same call without the header must be refused.
        const bare = new ReflectionClient(authTarget);
        try {
          await bare.invoke(c.method, c.requests);
          check(false, `${c.method} without the token is refused`);
        } catch (e) { check(e.codeName === 'UNAUTHENTICATED', `${c.method} without the token: ${e.codeName}`); }
        finally { bare.close(); }
      }
    }
  }
  for (const m of ['list', 'describe', 'grpc.health.v1.Health/Check', `${P}/CreateSession`,
    `${P}/UploadMap`, `${P}/Translate`, `${P}/Plan`]) {
    check(seen.has(m), `README has a working ${m} example`);
  }
}

main().catch((e) => { failures.push(e.message); console.error(`error: ${e.stack || e.message}`); })
  .finally(() => {
    for (const c of children) c.kill('SIGTERM');
    console.log(failures.length ? `== FAILED: ${failures.length} of ${checks} checks\n${failures.map((f) => `  - ${f}`).join('\n')}`
      : `== OK: ${checks} checks`);
    process.exitCode = failures.length ? 1 : 0;
    if (!failures.length) {
      // Sessions and logs are kept for a failed run only.
      Promise.all(children.map((c) => (c.exitCode !== null ? null : new Promise((r) => c.on('exit', r)))))
        .then(() => fs.rmSync(tmp, { recursive: true, force: true }));
    }
  });
