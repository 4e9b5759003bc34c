#!/usr/bin/env node
// grpcurl.js: the subset of grpcurl's command line that README.md uses, implemented on
// reflection-client.js (grpc-js + server reflection, no .proto files), so the README's examples
// can be run exactly as printed where grpcurl itself is not packaged (Debian bookworm).
//
//   grpcurl.js [-plaintext] [-H 'name: value']... [-d JSON|@] [-max-time S] [-emit-defaults]
//              HOST:PORT (list [SERVICE] | describe [SYMBOL] | SERVICE/METHOD)
//
// Output and exit codes follow grpcurl: responses as indented proto3 JSON, `list` one service per
// line, errors as "ERROR:\n  Code: X\n  Message: Y" on stderr with exit code 64 + the gRPC code;
// usage errors exit 2, other failures 1. -d @ reads the request(s) from stdin; several JSON
// objects in a row are several messages of a client or bidi stream.
//
// With GRPCURL_JS_LOG=FILE every invocation appends one JSON line {args, method, requests,
// responses, code, message} so run-readme-examples.js can assert on what the examples did.
'use strict';

const fs = require('fs');
const { ReflectionClient, RpcError, describe } = require('./reflection-client');

function usage(msg) {
  process.stderr.write(`grpcurl.js: ${msg}\n`);
  process.exit(2);
}

function parseArgs(argv) {
  const a = { headers: [], data: null, plaintext: false, emitDefaults: false, maxTime: 30, rest: [] };
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i].replace(/^--/, '-');
    const value = () => (i + 1 < argv.length ? argv[++i] : usage(`${arg} needs a value`));
    if (arg === '-plaintext') a.plaintext = true;
    else if (arg === '-emit-defaults') a.emitDefaults = true;
    else if (arg === '-H' || arg === '-rpc-header') {
      const h = value();
      const colon = h.indexOf(':');
      if (colon <= 0) usage(`bad header '${h}' (want 'name: value')`);
      a.headers.push([h.slice(0, colon).trim().toLowerCase(), h.slice(colon + 1).trim()]);
    } else if (arg === '-d') a.data = value();
    else if (arg === '-max-time') a.maxTime = Number(value());
    else if (arg === '-format') { if (value() !== 'json') usage('only -format json is supported'); }
    else if (arg.startsWith('-') && a.rest.length === 0) usage(`unsupported flag ${arg}`);
    else a.rest.push(argv[i]);
  }
  if (!a.plaintext) usage('only -plaintext connections are supported (TLS is not implemented here)');
  if (a.rest.length < 1) usage('missing HOST:PORT');
  return a;
}

// Splits concatenated JSON values ("{..} {..}") the way grpcurl's -d does.
function splitJson(text) {
  const out = [];
  let depth = 0; let start = -1; let inString = false; let escaped = false;
  for (let i = 0; i < text.length; i++) {
    const c = text[i];
    if (inString) {
      if (escaped) escaped = false;
      else if (c === '\\') escaped = true;
      else if (c === '"') inString = false;
      continue;
    }
    if (c === '"') inString = true;
    else if (c === '{') { if (depth++ === 0) start = i; }
    else if (c === '}') { if (--depth === 0) out.push(JSON.parse(text.slice(start, i + 1))); }
    else if (depth === 0 && !/\s/.test(c)) throw new Error(`bad JSON request data near '${text.slice(i, i + 20)}'`);
  }
  if (depth !== 0 || inString) throw new Error('truncated JSON request data');
  return out;
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const [target, verb, symbol] = a.rest;
  const log = { args: process.argv.slice(2), method: null, requests: [], responses: [] };
  const client = new ReflectionClient(target, { headers: a.headers, deadlineMs: a.maxTime * 1000 });
  let exitCode = 0;
  try {
    if (verb === undefined || verb === 'list') {
      log.method = 'list';
      if (symbol) {
        const reg = await client.loadSymbol(symbol);
        const service = reg.getService(symbol);
        if (!service) throw new Error(`Symbol not found: ${symbol}`);
        log.responses = service.methods.map((m) => `${symbol}.${m.name}`);
      } else {
        log.responses = await client.listServices();
      }
      process.stdout.write(`${log.responses.join('\n')}\n`);
    } else if (verb === 'describe') {
      log.method = 'describe';
      const names = symbol ? [symbol] : await client.listServices();
      const texts = [];
      for (const name of names) texts.push(describe(await client.loadSymbol(name), name));
      log.responses = texts;
      process.stdout.write(`${texts.join('\n')}\n`);
    } else {
      log.method = verb.replace(/^\//, '');
      let data = a.data;
      if (data === '@') data = fs.readFileSync(0, 'utf8');
      log.requests = data === null ? [] : splitJson(data);
      log.responses = await client.invoke(log.method, log.requests);
      const indent = (j) => JSON.stringify(j, null, 2);
      process.stdout.write(log.responses.map(indent).join('\n') + '\n');
    }
  } catch (e) {
    if (e instanceof RpcError) {
      process.stderr.write(`ERROR:\n  Code: ${camel(e.codeName)}\n  Message: ${e.details}\n`);
      log.code = e.codeName; log.message = e.details;
      exitCode = 64 + e.code;
    } else {
      process.stderr.write(`Failed: ${e.message}\n`);
      log.code = 'CLIENT_ERROR'; log.message = e.message;
      exitCode = 1;
    }
  } finally {
    client.close();
  }
  if (log.code === undefined) log.code = 'OK';
  if (process.env.GRPCURL_JS_LOG) fs.appendFileSync(process.env.GRPCURL_JS_LOG, `${JSON.stringify(log)}\n`);
  process.exit(exitCode);
}

// NOT_FOUND -> NotFound, as grpcurl (Go's codes.Code.String()) prints it.
const camel = (name) => name.toLowerCase().replace(/(^|_)([a-z])/g, (_, __, c) => c.toUpperCase());

main();
