// `vgpu dap` driven by @vscode/debugadapter-testsupport's DebugClient, the client VS Code's own
// debug adapters are tested with: every request and capability the adapter advertises.
// VGPU names the vgpu executable (default: the build beside the checkout).
'use strict';

const { test, describe, beforeEach, afterEach } = require('node:test');
const assert = require('node:assert');
const path = require('path');
const fs = require('fs');
const { DebugClient } = require('@vscode/debugadapter-testsupport');

const root = path.resolve(__dirname, '../../..');
const vgpu = process.env.VGPU || path.join(root, 'build', 'vgpu');
const dir = path.join(root, 'tests', 'debugger', 'transcripts');
const program = path.join(dir, 'expressions.shader_test');
const other = path.join(dir, 'lighting.shader_test');

// Hand-derived for pixel (124, 124) of expressions.shader_test (250x250 window):
// N = (2 * 124.5 / 250 - 1, same, 1) = (-0.004, -0.004, 1); dot(normalize(N), L) with L = (0, 0.6, 0.8).
const nx = 2 * 124.5 / 250 - 1;
const k = (nx * 0.6 + 0.8) / Math.hypot(nx, nx, 1);

let dc;
let events;

beforeEach(async () => {
  dc = new DebugClient(vgpu, 'dap', 'vgpu');
  dc.defaultTimeout = 10000;
  await dc.start();
  events = [];
  for (const name of ['output', 'exited', 'terminated', 'stopped']) dc.on(name, (e) => events.push(e));
});

afterEach(async () => {
  await dc.stop();
});

async function launchAt(launch, breakpoints = [], init = {}) {
  await dc.initializeRequest({ adapterID: 'vgpu', linesStartAt1: true, columnsStartAt1: true, pathFormat: 'path', ...init });
  await dc.launchRequest({ program, pixel: [124, 124], ...launch });
  if (breakpoints.length) await dc.setBreakpointsRequest({ source: { path: program }, breakpoints });
  const stopped = dc.waitForEvent('stopped');
  await dc.configurationDoneRequest();
  return stopped;
}

async function evaluate(expression, frameId, context = 'watch') {
  const r = await dc.evaluateRequest({ expression, frameId, context });
  return r.body;
}

async function topFrame() {
  const st = await dc.stackTraceRequest({ threadId: 1 });
  return st.body.stackFrames[0];
}

describe('capabilities', () => {
  test('initialize advertises what the adapter implements', async () => {
    const r = await dc.initializeRequest({ adapterID: 'vgpu' });
    for (const c of ['supportsConfigurationDoneRequest', 'supportsStepBack', 'supportsFunctionBreakpoints',
      'supportsConditionalBreakpoints', 'supportsHitConditionalBreakpoints', 'supportsLogPoints',
      'supportsDataBreakpoints', 'supportsSetVariable', 'supportsRestartRequest', 'supportsEvaluateForHovers',
      'supportsTerminateRequest']) {
      assert.strictEqual(r.body[c], true, c);
    }
  });
});

describe('session', () => {
  test('setExceptionBreakpoints, pause; unknown requests are errors', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await assert.rejects(dc.stackTraceRequest({ threadId: 1 }), /needs a successful launch/);
    await dc.launchRequest({ program, pixel: [124, 124], stopOnEntry: true });
    const ex = await dc.setExceptionBreakpointsRequest({ filters: [] });
    assert.deepStrictEqual(ex.body.breakpoints, []);
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    await stopped;
    await dc.pauseRequest({ threadId: 1 });  // a recorded invocation is always paused
    await assert.rejects(dc.send('goto', { threadId: 1, targetId: 1 }), /unsupported request 'goto'/);
  });
});

describe('launch and sources', () => {
  test('a relative program gives absolute source paths, and the source request answers', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    const cwdRelative = path.relative(process.cwd(), program);
    await dc.launchRequest({ program: cwdRelative, pixel: [124, 124], stopOnEntry: true });
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    assert.strictEqual((await stopped).body.reason, 'entry');
    const frame = await topFrame();
    assert.strictEqual(frame.source.path, program);
    assert.strictEqual(frame.line, 31);
    const src = await dc.sourceRequest({ source: { path: frame.source.path }, sourceReference: 0 });
    assert.strictEqual(src.body.content.split('\n')[30], fs.readFileSync(program, 'utf8').split('\n')[30]);
  });

  test('a generated source (fixed function) is served by reference', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program: path.join(dir, 'fixed_function.shader_test'), vertex: 0, stopOnEntry: true });
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    await stopped;
    const frame = await topFrame();
    assert.ok(frame.source.sourceReference > 0, JSON.stringify(frame.source));
    const src = await dc.sourceRequest({ sourceReference: frame.source.sourceReference });
    assert.match(src.body.content, /void main/);
    await assert.rejects(dc.sourceRequest({ sourceReference: 999 }), /unknown sourceReference 999/);
  });

  test('a launch that cannot start fails with the reason', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await assert.rejects(dc.launchRequest({ program, pixel: [999, 1] }), /pixel \(999, 1\) is outside the 250x250 window/);
    await assert.rejects(dc.launchRequest({ program }), /launch needs "pixel"/);
  });

  test('a trace: the pixel selects the draw, breakpoints go in its shader by reference', async () => {
    // glxgears' red gear at pixel (60, 100) of frame 0, vertex 0: the light's position is what
    // the trace's glLightfv set with the identity modelview.
    const trace = path.join(root, 'tests', 'trace', 'data', 'glxgears.trace');
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ trace, frame: 0, pixel: [60, 100], vertex: 0, stopOnEntry: true });
    assert.ok(events.some((e) => e.event === 'output' && /^debugging call 1357 glCallList \(draw 1\)/.test(e.body.output)),
      JSON.stringify(events.filter((e) => e.event === 'output')));
    let stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    assert.strictEqual((await stopped).body.reason, 'entry');
    const entry = await topFrame();
    assert.strictEqual(entry.source.name, 'fixed-function vertex shader');
    assert.ok(entry.source.sourceReference > 0, JSON.stringify(entry.source));
    const bp = await dc.setBreakpointsRequest({ source: entry.source, breakpoints: [{ line: 35 }] });
    assert.strictEqual(bp.body.breakpoints[0].verified, true);
    stopped = dc.waitForEvent('stopped');
    await dc.continueRequest({ threadId: 1 });
    assert.strictEqual((await stopped).body.reason, 'breakpoint');
    const frame = await topFrame();
    assert.strictEqual(frame.line, 35);
    assert.strictEqual((await evaluate('gl_LightSource[0].position', frame.id)).result, 'vec4(5, 5, 10, 0)');
    await assert.rejects(dc.setBreakpointsRequest({ source: { sourceReference: 99 }, breakpoints: [{ line: 1 }] }),
      /unknown sourceReference 99/);
  });

  test('noDebug runs to the end: exited and terminated, no stop', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program, pixel: [124, 124], noDebug: true });
    await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 31 }] });
    const terminated = dc.waitForEvent('terminated');
    await dc.configurationDoneRequest();
    await terminated;
    assert.ok(events.some((e) => e.event === 'exited' && e.body.exitCode === 0));
    assert.ok(!events.some((e) => e.event === 'stopped'));
  });
});

describe('breakpoints', () => {
  test("another file's breakpoints do not stop this session", async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program, pixel: [124, 124] });
    const mine = await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 36 }] });
    const theirs = await dc.setBreakpointsRequest({ source: { path: other }, breakpoints: [{ line: 31 }] });
    assert.strictEqual(mine.body.breakpoints[0].verified, true);
    assert.strictEqual(theirs.body.breakpoints[0].verified, false);
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    assert.strictEqual((await stopped).body.reason, 'breakpoint');
    assert.strictEqual((await topFrame()).line, 36);
  });

  test('a condition stops only where it holds', async () => {
    const stop = await launchAt({}, [{ line: 34, condition: 'i == 2' }]);
    assert.strictEqual(stop.body.reason, 'breakpoint');
    const frame = await topFrame();
    assert.strictEqual((await evaluate('i', frame.id)).result, '2');
  });

  test('a condition that is not a bool is refused', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program, pixel: [124, 124] });
    const r = await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 34, condition: 'N' }] });
    assert.strictEqual(r.body.breakpoints[0].verified, false);
    assert.match(r.body.breakpoints[0].message, /is a vec3, not a bool/);
  });

  test('a hit condition counts the hits', async () => {
    await launchAt({}, [{ line: 34, hitCondition: '3' }]);
    assert.strictEqual((await evaluate('i', (await topFrame()).id)).result, '2');
    const terminated = dc.waitForEvent('terminated');
    await dc.continueRequest({ threadId: 1 });
    await terminated;
    // "3" is the third hit only: the fourth (i == 3) does not stop.
    assert.strictEqual(events.filter((e) => e.event === 'stopped').length, 1);
  });

  test('a hit condition holds at the same crossings going backwards', async () => {
    await launchAt({}, [{ line: 34, hitCondition: '>= 3' }]);
    assert.strictEqual((await evaluate('i', (await topFrame()).id)).result, '2');
    // Back past the second and first crossings (they are not ">= 3") to the start.
    let stopped = dc.waitForEvent('stopped');
    await dc.reverseContinueRequest({ threadId: 1 });
    assert.notStrictEqual((await stopped).body.reason, 'breakpoint');
    // Forwards again: the first and second crossings still do not stop, the third does.
    stopped = dc.waitForEvent('stopped');
    await dc.continueRequest({ threadId: 1 });
    assert.strictEqual((await stopped).body.reason, 'breakpoint');
    assert.strictEqual((await evaluate('i', (await topFrame()).id)).result, '2');
  });

  test('a logpoint prints its {expressions} and does not stop', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program, pixel: [124, 124] });
    await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 34, logMessage: 'i={i} twice={i * 2}' }] });
    const terminated = dc.waitForEvent('terminated');
    await dc.configurationDoneRequest();
    await terminated;
    const logs = events.filter((e) => e.event === 'output' && /^i=/.test(e.body.output)).map((e) => e.body.output.trim());
    assert.deepStrictEqual(logs, ['i=0 twice=0', 'i=1 twice=2', 'i=2 twice=4', 'i=3 twice=6']);
    assert.ok(!events.some((e) => e.event === 'stopped'));
  });

  test('a function breakpoint stops with its own reason', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu' });
    await dc.launchRequest({ program, pixel: [124, 124] });
    const r = await dc.setFunctionBreakpointsRequest({ breakpoints: [{ name: 'shade' }, { name: 'nosuch' }] });
    assert.strictEqual(r.body.breakpoints[0].verified, true);
    assert.strictEqual(r.body.breakpoints[1].verified, false);
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    assert.strictEqual((await stopped).body.reason, 'function breakpoint');
    assert.strictEqual((await topFrame()).name, 'shade');
  });

  test('a data breakpoint stops when the value changes', async () => {
    await launchAt({}, [{ line: 32 }]);
    const frame = await topFrame();
    const scopes = await dc.scopesRequest({ frameId: frame.id });
    const locals = scopes.body.scopes.find((s) => s.name === 'Locals');
    const info = await dc.dataBreakpointInfoRequest({ variablesReference: locals.variablesReference, name: 'sum' });
    assert.strictEqual(info.body.dataId, 'sum');
    const set = await dc.setDataBreakpointsRequest({ breakpoints: [{ dataId: info.body.dataId }] });
    assert.strictEqual(set.body.breakpoints[0].verified, true);
    const stopped = dc.waitForEvent('stopped');
    await dc.continueRequest({ threadId: 1 });
    const s = await stopped;
    assert.strictEqual(s.body.reason, 'data breakpoint');
    // sum += k * 0.0 leaves it 0; the first change is k * 1.0.
    assert.strictEqual(Number((await evaluate('sum', (await topFrame()).id)).result).toFixed(5), k.toFixed(5));
  });
});

describe('ids, frames, values', () => {
  test('unknown ids are errors', async () => {
    await launchAt({ stopOnEntry: true });
    await assert.rejects(dc.evaluateRequest({ expression: 'N', frameId: 12345 }), /unknown frameId 12345/);
    await assert.rejects(dc.evaluateRequest({ expression: 'N', frameId: 4001 }), /unknown frameId 4001/);
    await assert.rejects(dc.stackTraceRequest({ threadId: 99 }), /unknown threadId 99/);
    await assert.rejects(dc.scopesRequest({ frameId: 77 }), /unknown frameId 77/);
    await assert.rejects(dc.variablesRequest({ variablesReference: 9999 }), /unknown variablesReference 9999/);
    // (5 to 7 are the vertices of the pixel's triangle.)
    await assert.rejects(dc.nextRequest({ threadId: 8 }), /unknown threadId 8/);
  });

  test('error messages keep their spaces', async () => {
    await launchAt({ stopOnEntry: true });
    await assert.rejects(dc.evaluateRequest({ expression: 'N +  L *', frameId: 1 }), /syntax error in 'N \+  L \*'/);
    await assert.rejects(dc.evaluateRequest({ expression: 'nosuch + 1', frameId: 1 }), /no variable 'nosuch' in the current scope/);
  });

  test('GLSL expressions with types, in watch, hover and repl', async () => {
    await launchAt({ stopOnEntry: true });
    const id = (await topFrame()).id;
    const dot = await evaluate('dot(normalize(N), L)', id, 'hover');
    assert.strictEqual(dot.type, 'float');
    assert.strictEqual(Number(dot.result).toFixed(5), k.toFixed(5));
    const sum = await evaluate('N + L', id, 'watch');
    assert.strictEqual(sum.type, 'vec3');
    assert.ok(sum.variablesReference > 0);
    const parts = await dc.variablesRequest({ variablesReference: sum.variablesReference });
    assert.deepStrictEqual(parts.body.variables.map((v) => v.name), ['x', 'y', 'z']);
    assert.strictEqual(Number(parts.body.variables[2].value), 1.8);
    assert.strictEqual(parts.body.variables[2].type, 'float');
    const fc = await evaluate('gl_FragCoord.xy', id, 'repl');
    assert.strictEqual(fc.result, 'vec2(124.5, 124.5)');
    const cmd = await evaluate('info frame', id, 'repl');
    assert.match(cmd.result, /Stack level 0, frame of main/);
  });

  test('threads are the quad, helpers marked; frames, startFrame and levels', async () => {
    await launchAt({}, [{ line: 25 }]);
    const threads = (await dc.threadsRequest()).body.threads;
    assert.strictEqual(threads.length, 4);
    assert.match(threads[0].name, /pixel \(124, 124\) \(debugged\)/);
    assert.match(threads[3].name, /helper/);
    const all = (await dc.stackTraceRequest({ threadId: 1 })).body;
    assert.deepStrictEqual(all.stackFrames.map((f) => f.name), ['shade', 'main']);
    assert.strictEqual(all.totalFrames, 2);
    const outer = (await dc.stackTraceRequest({ threadId: 1, startFrame: 1, levels: 1 })).body.stackFrames;
    assert.deepStrictEqual(outer.map((f) => f.name), ['main']);
    // The caller's frame id is valid in scopes and evaluate.
    assert.strictEqual((await evaluate('k', outer[0].id)).result, '0');
    const scopes = (await dc.scopesRequest({ frameId: all.stackFrames[0].id })).body.scopes;
    const args = scopes.find((s) => s.name === 'Arguments');
    const vars = (await dc.variablesRequest({ variablesReference: args.variablesReference })).body.variables;
    assert.deepStrictEqual(vars.map((v) => [v.name, v.type]), [['n', 'vec3'], ['l', 'vec3']]);
    // Another lane's frame: thread 2 is lane 1.
    const lane1 = (await dc.stackTraceRequest({ threadId: 2 })).body.stackFrames[0];
    assert.strictEqual((await evaluate('gl_FragCoord.x', lane1.id)).result, '125.5');
    const builtins = scopes.find((s) => s.name === 'Built-ins');
    const b = (await dc.variablesRequest({ variablesReference: builtins.variablesReference })).body.variables;
    assert.ok(b.some((v) => v.name === 'gl_FragCoord' && v.value === 'vec4(124.5, 124.5, 0.5, 1)'), JSON.stringify(b));
  });

  test('linesStartAt1: false', async () => {
    await launchAt({}, [{ line: 30 }], { linesStartAt1: false });
    assert.strictEqual((await topFrame()).line, 30);  // file line 31
    assert.strictEqual((await evaluate('k', (await topFrame()).id)).result, '0');
  });
});

describe('motion', () => {
  test('stepIn, stepOut, next, stepBack, reverseContinue, continue to exited', async () => {
    await launchAt({}, [{ line: 31 }]);
    let stopped = dc.waitForEvent('stopped');
    await dc.stepInRequest({ threadId: 1 });
    await stopped;
    assert.strictEqual((await topFrame()).name, 'shade');
    stopped = dc.waitForEvent('stopped');
    await dc.stepOutRequest({ threadId: 1 });
    await stopped;
    assert.strictEqual((await topFrame()).name, 'main');
    stopped = dc.waitForEvent('stopped');
    await dc.nextRequest({ threadId: 1 });
    await stopped;
    assert.strictEqual((await topFrame()).line, 32);
    stopped = dc.waitForEvent('stopped');
    await dc.stepBackRequest({ threadId: 1 });
    await stopped;
    assert.strictEqual((await topFrame()).line, 31);
    stopped = dc.waitForEvent('stopped');
    await dc.nextRequest({ threadId: 1 });
    await stopped;
    stopped = dc.waitForEvent('stopped');
    await dc.reverseContinueRequest({ threadId: 1 });
    assert.strictEqual((await stopped).body.reason, 'breakpoint');
    assert.strictEqual((await topFrame()).line, 31);
    const terminated = dc.waitForEvent('terminated');
    await dc.continueRequest({ threadId: 1 });
    await terminated;
    const exited = events.find((e) => e.event === 'exited');
    assert.ok(exited);
    assert.ok(events.some((e) => e.event === 'output' && /shader finished/.test(e.body.output)));
  });

  test('setVariable recomputes the invocation and reports the new colour', async () => {
    await launchAt({}, [{ line: 36 }]);
    const frame = await topFrame();
    const scopes = (await dc.scopesRequest({ frameId: frame.id })).body.scopes;
    const locals = scopes.find((s) => s.name === 'Locals');
    const r = await dc.setVariableRequest({ variablesReference: locals.variablesReference, name: 'k', value: '1.0' });
    assert.strictEqual(r.body.value, '1');
    assert.strictEqual(r.body.type, 'float');
    await dc.threadsRequest();  // the output event follows the response
    // color.rgb * 1.0 = (1, 0.5, 0.25), as RGBA8: 255, 128, 64.
    assert.ok(events.some((e) => e.event === 'output' && /wrote vec4\(1, 0\.501961, 0\.25098,/.test(e.body.output)),
      JSON.stringify(events.filter((e) => e.event === 'output')));
    const uniforms = scopes.find((s) => s.name === 'Uniforms');
    await assert.rejects(dc.setVariableRequest({ variablesReference: uniforms.variablesReference, name: 'L', value: 'vec3(1.0)' }),
      /is a uniform/);
    await assert.rejects(dc.setVariableRequest({ variablesReference: locals.variablesReference, name: 'k', value: 'vec2(1.0)' }),
      /cannot convert/);
  });

  test('restart stops again from the start', async () => {
    await launchAt({}, [{ line: 34 }]);
    let stopped = dc.waitForEvent('stopped');
    await dc.continueRequest({ threadId: 1 });
    await stopped;
    assert.strictEqual((await evaluate('i', (await topFrame()).id)).result, '1');
    stopped = dc.waitForEvent('stopped');
    await dc.restartRequest({});
    assert.strictEqual((await stopped).body.reason, 'breakpoint');
    assert.strictEqual((await evaluate('i', (await topFrame()).id)).result, '0');
  });
});

describe('the vertex stage of a pixel session', () => {
  // The triangle of expressions.shader_test: its [vertex data] rows, in draw order.
  const corners = ['vec2(-1, -1)', 'vec2(1, -1)', 'vec2(-1, 1)'];

  async function resume(request) {
    const stopped = dc.waitForEvent('stopped');
    await request;
    return stopped;
  }

  test('a vertex shader breakpoint stops in each vertex of the primitive, then the fragment shader', async () => {
    let stop = await launchAt({}, [{ line: 14 }, { line: 34 }]);
    const bps = (await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 14 }, { line: 34 }] })).body;
    assert.deepStrictEqual(bps.breakpoints.map((b) => b.verified), [true, true]);
    const threads = (await dc.threadsRequest()).body.threads;
    assert.strictEqual(threads.length, 3);
    const stoppedIn = [];
    for (let v = 0; v < 3; v++) {
      assert.strictEqual(stop.body.reason, 'breakpoint');
      const id = stop.body.threadId;
      stoppedIn.push(id);
      assert.match(threads.find((t) => t.id === id).name, new RegExp(`^vertex ${v} \\(index ${v}\\) of the triangle`));
      const frames = (await dc.stackTraceRequest({ threadId: id })).body.stackFrames;
      assert.strictEqual(frames[0].line, 14);
      assert.strictEqual(frames[0].source.path, program);
      assert.strictEqual((await evaluate('piglit_vertex.xy', frames[0].id)).result, corners[v]);
      // The vertex stage's scopes: its attributes.
      const scopes = (await dc.scopesRequest({ frameId: frames[0].id })).body.scopes;
      assert.ok(scopes.some((s) => s.name === 'Attributes'));
      stop = await resume(dc.continueRequest({ threadId: id }));
    }
    assert.deepStrictEqual(stoppedIn.sort(), threads.map((t) => t.id).sort());
    // Then the fragment: the quad's four lanes, at line 34 of the fragment shader.
    assert.strictEqual(stop.body.reason, 'breakpoint');
    assert.strictEqual(stop.body.threadId, 1);
    assert.strictEqual((await dc.threadsRequest()).body.threads.length, 4);
    assert.strictEqual((await topFrame()).line, 34);
    assert.strictEqual((await evaluate('N.z', (await topFrame()).id)).result, '1');
    // Backwards across the stages: the last vertex's breakpoint, then its first line.
    stop = await resume(dc.reverseContinueRequest({ threadId: 1 }));
    assert.strictEqual(stop.body.threadId, stoppedIn[2]);
    let frame = (await dc.stackTraceRequest({ threadId: stop.body.threadId })).body.stackFrames[0];
    assert.strictEqual(frame.line, 14);
    stop = await resume(dc.stepBackRequest({ threadId: stop.body.threadId }));
    frame = (await dc.stackTraceRequest({ threadId: stop.body.threadId })).body.stackFrames[0];
    assert.strictEqual(frame.line, 13);
    // And forwards again into the fragment shader.
    await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 34 }] });
    stop = await resume(dc.continueRequest({ threadId: stop.body.threadId }));
    assert.strictEqual(stop.body.threadId, 1);
    assert.strictEqual((await topFrame()).line, 34);
    // The vertex threads are still known; a value cannot be set in them.
    await assert.rejects(dc.stackTraceRequest({ threadId: 9 }), /unknown threadId 9 .*5 to 7, the vertices/);
  });

  test('a line of the vertex shader with no code is refused', async () => {
    await launchAt({ stopOnEntry: true });
    const r = (await dc.setBreakpointsRequest({ source: { path: program }, breakpoints: [{ line: 10 }] })).body;
    assert.strictEqual(r.breakpoints[0].verified, false);
    assert.match(r.breakpoints[0].message, /line 10 of .* has no code of the vertex shader \(the nearest with code: line 13\)/);
  });
});

describe('expressions over the draw', () => {
  // textures.shader_test: piglit's 8x8 rgbw texture (red bottom left, green bottom right, blue top
  // left, white top right; nearest), gain = 0.5, scaled(c, k) = c * (2 k) * gain.
  const textured = path.join(dir, 'textures.shader_test');

  test('texture lookups sample the draw\'s textures; the shader\'s functions can be called', async () => {
    await dc.initializeRequest({ adapterID: 'vgpu', linesStartAt1: true, pathFormat: 'path' });
    await dc.launchRequest({ program: textured, pixel: [200, 50] });
    await dc.setBreakpointsRequest({ source: { path: textured }, breakpoints: [{ line: 35 }] });
    const stopped = dc.waitForEvent('stopped');
    await dc.configurationDoneRequest();
    await stopped;
    const frame = (await topFrame()).id;
    // uv = (200.5, 50.5) / 250: the bottom right quadrant.
    assert.strictEqual((await evaluate('uv', frame)).result, 'vec2(0.802, 0.202)');
    assert.strictEqual((await evaluate('texture2D(tex, uv)', frame)).result, 'vec4(0, 1, 0, 1)');
    assert.strictEqual((await evaluate('texture2D(tex, vec2(0.25, 0.75)).rgb', frame, 'hover')).result, 'vec3(0, 0, 1)');
    const call = await evaluate('scaled(vec3(1.0, 2.0, 4.0), 2.0)', frame, 'repl');
    assert.strictEqual(call.result, 'vec3(2, 4, 8)');
    assert.strictEqual(call.type, 'vec3');
    assert.strictEqual((await evaluate('twice(gain)', frame)).result, '1');
    await assert.rejects(evaluate('twice(uv)', frame), /no matching overloaded function/);
  });
});
