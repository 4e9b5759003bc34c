// A gRPC client that knows nothing of ltlcg-server's API in advance: it learns every service,
// message and enum through grpc.reflection.v1alpha.ServerReflection, as grpcurl does, and
// converts requests and responses with the canonical proto3 JSON mapping.
//
//   transport:    @grpc/grpc-js (an HTTP/2 gRPC implementation independent of grpc++)
//   descriptors:  FileDescriptorProtos fetched by reflection, decoded and linked by
//                 @bufbuild/protobuf (which also does the proto3 JSON mapping, well-known types
//                 such as google.protobuf.Timestamp included)
//
// The only schema embedded here is the reflection protocol's own (grpcurl embeds it too).
'use strict';

const grpc = require('@grpc/grpc-js');
const {
  create, fromBinary, toBinary, fromJson, toJson, createFileRegistry,
} = require('@bufbuild/protobuf');
const {
  FileDescriptorProtoSchema, FileDescriptorSetSchema, FieldDescriptorProto_Type: T, FieldDescriptorProto_Label: L,
} = require('@bufbuild/protobuf/wkt');

// grpc/reflection/v1alpha/reflection.proto, the parts a client needs (field numbers as upstream).
function reflectionSchema() {
  const str = (name, number, oneofIndex) => ({
    name, number, type: T.STRING, label: L.OPTIONAL, ...(oneofIndex === undefined ? {} : { oneofIndex }),
  });
  const msg = (name, number, typeName, label = L.OPTIONAL, oneofIndex) => ({
    name, number, type: T.MESSAGE, typeName, label,
    ...(oneofIndex === undefined ? {} : { oneofIndex }),
  });
  const p = '.grpc.reflection.v1alpha.';
  const file = create(FileDescriptorProtoSchema, {
    name: 'grpc/reflection/v1alpha/reflection.proto',
    package: 'grpc.reflection.v1alpha',
    syntax: 'proto3',
    messageType: [
      {
        name: 'ServerReflectionRequest',
        field: [str('host', 1), str('file_by_filename', 3, 0), str('file_containing_symbol', 4, 0),
          str('list_services', 7, 0)],
        oneofDecl: [{ name: 'message_request' }],
      },
      {
        name: 'ServerReflectionResponse',
        field: [str('valid_host', 1), msg('original_request', 2, `${p}ServerReflectionRequest`),
          msg('file_descriptor_response', 4, `${p}FileDescriptorResponse`, L.OPTIONAL, 0),
          msg('list_services_response', 6, `${p}ListServiceResponse`, L.OPTIONAL, 0),
          msg('error_response', 7, `${p}ErrorResponse`, L.OPTIONAL, 0)],
        oneofDecl: [{ name: 'message_response' }],
      },
      {
        name: 'FileDescriptorResponse',
        field: [{ name: 'file_descriptor_proto', number: 1, type: T.BYTES, label: L.REPEATED }],
      },
      { name: 'ListServiceResponse', field: [msg('service', 1, `${p}ServiceResponse`, L.REPEATED)] },
      { name: 'ServiceResponse', field: [str('name', 1)] },
      {
        name: 'ErrorResponse',
        field: [{ name: 'error_code', number: 1, type: T.INT32, label: L.OPTIONAL },
          str('error_message', 2)],
      },
    ],
  });
  const registry = createFileRegistry(file, () => undefined);
  return {
    request: registry.getMessage('grpc.reflection.v1alpha.ServerReflectionRequest'),
    response: registry.getMessage('grpc.reflection.v1alpha.ServerReflectionResponse'),
  };
}

const REFLECTION_METHOD = '/grpc.reflection.v1alpha.ServerReflection/ServerReflectionInfo';
const identity = (b) => b;

// A failed call, with the gRPC status code and its canonical name (as grpcurl prints them).
class RpcError extends Error {
  constructor(status) {
    super(status.details || status.message);
    this.code = status.code;
    this.codeName = Object.keys(grpc.status).find((k) => grpc.status[k] === status.code);
    this.details = status.details;
    // google.rpc.Status bytes when the server sent rich error details.
    this.statusDetails = status.metadata?.get('grpc-status-details-bin')?.[0];
  }
}

class ReflectionClient {
  // target: "host:port"; options.headers: [["authorization", "Bearer x"], ...]
  constructor(target, options = {}) {
    this.target = target;
    this.client = new grpc.Client(target, grpc.credentials.createInsecure(), {
      'grpc.max_receive_message_length': 64 << 20,
    });
    this.headers = options.headers || [];
    this.deadlineMs = options.deadlineMs || 30000;
    this.reflection = reflectionSchema();
    this.files = new Map(); // file name -> FileDescriptorProto (as served)
    this.registry = null;
  }

  close() { this.client.close(); }

  metadata() {
    const md = new grpc.Metadata();
    for (const [k, v] of this.headers) md.add(k, v);
    return md;
  }

  // One ServerReflectionInfo stream, one request, one response (like grpcurl's lookups).
  reflect(requestInit) {
    const { request, response } = this.reflection;
    return new Promise((resolve, reject) => {
      const call = this.client.makeBidiStreamRequest(
        REFLECTION_METHOD, identity, identity, this.metadata(),
        { deadline: Date.now() + this.deadlineMs });
      let answer = null;
      call.on('data', (bytes) => { answer = fromBinary(response, bytes); call.end(); });
      call.on('error', (e) => reject(new RpcError(e)));
      call.on('end', () => (answer ? resolve(answer) : reject(new Error('reflection: no answer'))));
      call.write(Buffer.from(toBinary(request, create(request, requestInit))));
    });
  }

  async listServices() {
    const r = await this.reflect({ messageRequest: { case: 'listServices', value: '*' } });
    if (r.messageResponse.case !== 'listServicesResponse') throw reflectionError(r);
    return r.messageResponse.value.service.map((s) => s.name).sort();
  }

  // Fetches the file defining `symbol` and, transitively, every file it imports. A dependency
  // the server does not serve is an error naming it: a client without .protos cannot work then.
  async loadSymbol(symbol) {
    await this.addFiles(await this.reflect(
      { messageRequest: { case: 'fileContainingSymbol', value: symbol } }), `symbol ${symbol}`);
    for (;;) {
      const missing = [...this.files.values()].flatMap((f) => f.dependency)
        .filter((d) => !this.files.has(d));
      if (missing.length === 0) break;
      await this.addFiles(await this.reflect(
        { messageRequest: { case: 'fileByFilename', value: missing[0] } }),
      `file ${missing[0]} (imported by a served file)`);
      if (!this.files.has(missing[0])) {
        throw new Error(`reflection: asked for ${missing[0]}, got other files`);
      }
    }
    this.registry = this.link();
    return this.registry;
  }

  async addFiles(r, what) {
    if (r.messageResponse.case !== 'fileDescriptorResponse') {
      throw new Error(`reflection: ${what}: ${reflectionError(r).message}`);
    }
    for (const bytes of r.messageResponse.value.fileDescriptorProto) {
      const file = fromBinary(FileDescriptorProtoSchema, bytes);
      fillJsonNames(file.messageType);
      this.files.set(file.name, file);
    }
  }

  // Links the served files, imports first (their order on the wire is not specified).
  link() {
    const ordered = [];
    const visit = (name, seen = new Set()) => {
      if (ordered.some((f) => f.name === name) || seen.has(name)) return;
      seen.add(name);
      const file = this.files.get(name);
      file.dependency.forEach((d) => visit(d, seen));
      ordered.push(file);
    };
    [...this.files.keys()].forEach((n) => visit(n));
    return createFileRegistry(create(FileDescriptorSetSchema, { file: ordered }));
  }

  // "pkg.Service/Method" or "pkg.Service.Method" -> method descriptor (loads it if needed).
  async method(fullName) {
    const m = fullName.replace(/^\//, '').match(/^(.*)[/.]([^/.]+)$/);
    if (!m) throw new Error(`not a method name: ${fullName}`);
    const [, serviceName, methodName] = m;
    if (!this.registry || !this.registry.getService(serviceName)) await this.loadSymbol(serviceName);
    const service = this.registry.getService(serviceName);
    if (!service) throw new Error(`service ${serviceName} not found through reflection`);
    const method = service.methods.find((x) => x.name === methodName);
    if (!method) throw new Error(`${serviceName} has no method ${methodName}`);
    return method;
  }

  // An open bidi stream with JSON in and out: { write(json), end(), call } where `call` emits
  // 'data' (JSON), 'error' (RpcError) and 'end'.
  async openBidi(fullName) {
    const method = await this.method(fullName);
    if (method.methodKind !== 'bidi_streaming') throw new Error(`${fullName} is not bidi streaming`);
    const registry = this.registry;
    const call = this.client.makeBidiStreamRequest(`/${method.parent.typeName}/${method.name}`,
      (json) => Buffer.from(toBinary(method.input, fromJson(method.input, json, { registry }))),
      (bytes) => toJson(method.output, fromBinary(method.output, bytes), { registry }),
      this.metadata(), { deadline: Date.now() + this.deadlineMs });
    return { call, write: (json) => call.write(json), end: () => call.end() };
  }

  // Calls any method with JSON requests (proto3 JSON mapping); returns the JSON responses.
  // Unary and server-streaming take one request; client and bidi streaming take a list.
  async invoke(fullName, jsonRequests) {
    const method = await this.method(fullName);
    const registry = this.registry;
    const path = `/${method.parent.typeName}/${method.name}`;
    const ser = (json) => Buffer.from(toBinary(method.input, fromJson(method.input, json, { registry })));
    const de = (bytes) => toJson(method.output, fromBinary(method.output, bytes), { registry });
    const opts = { deadline: Date.now() + this.deadlineMs };
    const requests = jsonRequests.length ? jsonRequests : [{}];
    const bytes = requests.map(ser); // bad JSON fails here, before anything is sent
    const md = this.metadata();
    return new Promise((resolve, reject) => {
      const out = [];
      const done = (err) => {
        if (!err) { resolve(out); return; }
        const e = new RpcError(err);
        e.responses = out; // what a stream delivered before it failed
        reject(e);
      };
      switch (method.methodKind) {
        case 'unary':
          this.client.makeUnaryRequest(path, identity, identity, bytes[0], md, opts,
            (err, r) => { if (!err) out.push(de(r)); done(err); });
          break;
        case 'client_streaming': {
          const call = this.client.makeClientStreamRequest(path, identity, identity, md, opts,
            (err, r) => { if (!err) out.push(de(r)); done(err); });
          bytes.forEach((b) => call.write(b));
          call.end();
          break;
        }
        case 'server_streaming':
        case 'bidi_streaming': {
          const call = method.methodKind === 'server_streaming'
            ? this.client.makeServerStreamRequest(path, identity, identity, bytes[0], md, opts)
            : this.client.makeBidiStreamRequest(path, identity, identity, md, opts);
          call.on('data', (r) => out.push(de(r)));
          call.on('error', (e) => done(e));
          call.on('end', () => done(null));
          if (method.methodKind === 'bidi_streaming') { bytes.forEach((b) => call.write(b)); call.end(); }
          break;
        }
        default:
          reject(new Error(`unknown method kind ${method.methodKind}`));
      }
    });
  }
}

// grpc++ serves descriptors as FileDescriptor::CopyTo writes them: without json_name (protoc
// fills it in only for its plugins). It is optional, and a client must then derive it, as
// protoc does (ToJsonName: drop each '_' and capitalise the next character); @bufbuild/protobuf
// expects it filled and would otherwise map every field to the JSON key "".
function toJsonName(name) {
  let out = ''; let upper = false;
  for (const c of name) {
    if (c === '_') upper = true;
    else { out += upper ? c.toUpperCase() : c; upper = false; }
  }
  return out;
}
function fillJsonNames(messages) {
  for (const m of messages) {
    for (const f of m.field) if (!f.jsonName) f.jsonName = toJsonName(f.name);
    fillJsonNames(m.nestedType);
  }
}

function reflectionError(r) {
  if (r.messageResponse.case === 'errorResponse') {
    const e = r.messageResponse.value;
    return new Error(`error ${e.errorCode}: ${e.errorMessage}`);
  }
  return new Error(`unexpected reflection answer ${r.messageResponse.case}`);
}

// grpcurl-style text for `describe`: a service, message or enum in .proto syntax.
function describe(registry, symbol) {
  const service = registry.getService(symbol);
  if (service) {
    const kind = (m, input) => ((input ? ['client_streaming', 'bidi_streaming'] : ['server_streaming', 'bidi_streaming'])
      .includes(m.methodKind) ? 'stream ' : '');
    const lines = service.methods.map((m) => `  rpc ${m.name} ( ${kind(m, true)}.${m.input.typeName} )`
      + ` returns ( ${kind(m, false)}.${m.output.typeName} );`);
    return `${symbol} is a service:\nservice ${service.name} {\n${lines.join('\n')}\n}`;
  }
  const message = registry.getMessage(symbol);
  if (message) {
    const typeOf = (f) => {
      if (f.fieldKind === 'map') return `map<${scalarName(f.mapKey)}, ${f.mapKind === 'scalar' ? scalarName(f.scalar) : `.${(f.message || f.enum).typeName}`}>`;
      const base = f.message ? `.${f.message.typeName}` : f.enum ? `.${f.enum.typeName}` : scalarName(f.scalar);
      return (f.fieldKind === 'list' ? 'repeated ' : '') + base;
    };
    const lines = [];
    const oneofsDone = new Set();
    for (const f of message.fields) {
      if (f.oneof && !oneofsDone.has(f.oneof)) {
        oneofsDone.add(f.oneof);
        lines.push(`  oneof ${f.oneof.name} {`);
        for (const g of f.oneof.fields) lines.push(`    ${typeOf(g)} ${g.name} = ${g.number};`);
        lines.push('  }');
      } else if (!f.oneof) {
        lines.push(`  ${typeOf(f)} ${f.name} = ${f.number};`);
      }
    }
    return `${symbol} is a message:\nmessage ${message.name} {\n${lines.join('\n')}\n}`;
  }
  const en = registry.getEnum(symbol);
  if (en) {
    return `${symbol} is an enum:\nenum ${en.name} {\n${en.values.map((v) => `  ${v.name} = ${v.number};`).join('\n')}\n}`;
  }
  throw new Error(`Symbol not found: ${symbol}`);
}

const SCALARS = {
  1: 'double', 2: 'float', 3: 'int64', 4: 'uint64', 5: 'int32', 6: 'fixed64', 7: 'fixed32', 8: 'bool',
  9: 'string', 12: 'bytes', 13: 'uint32', 15: 'sfixed32', 16: 'sfixed64', 17: 'sint32', 18: 'sint64',
};
const scalarName = (s) => SCALARS[s] || `scalar${s}`;

module.exports = { ReflectionClient, RpcError, describe };
