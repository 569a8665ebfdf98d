// The rendered-frame view without a VS Code window: the click-to-pixel mapping the view's script
// runs, the panel's handling of a pick (the running session stopped, a new one launched at that
// pixel: its configuration then run by `vgpu dap` under DebugClient) and of the difference toggle,
// and the frame vgpu renders for it.
'use strict';

const { test, describe } = require('node:test');
const assert = require('node:assert');
const path = require('path');
const { DebugClient } = require('@vscode/debugadapter-testsupport');
const { pixelAt, launchConfig, render, FrameController } = require('../frame');

const root = path.resolve(__dirname, '../../..');
const vgpu = process.env.VGPU || path.join(root, 'build', 'vgpu');
const program = path.join(root, 'tests', 'debugger', 'transcripts', 'expressions.shader_test');

describe('a click on the frame', () => {
  // A 250x250 frame shown 500 pixels wide (2 screen pixels a frame pixel) inside a 1px border.
  const rect = { left: 10, top: 20, width: 502, height: 502 };
  const size = [250, 250];
  const at = (fx, fyFromTop) => [10 + 1 + 2 * fx + 1, 20 + 1 + 2 * fyFromTop + 1];  // the centre of a frame pixel

  test('names the pixel in GL window coordinates (origin bottom left)', () => {
    assert.deepStrictEqual(pixelAt(...at(0, 0), rect, size, 1), [0, 249]);
    assert.deepStrictEqual(pixelAt(...at(249, 249), rect, size, 1), [249, 0]);
    assert.deepStrictEqual(pixelAt(...at(124, 125), rect, size, 1), [124, 124]);
    // The first and last screen pixels of frame pixel 3.
    assert.deepStrictEqual(pixelAt(10 + 1 + 6, 20 + 1 + 6, rect, size, 1), [3, 246]);
    assert.deepStrictEqual(pixelAt(10 + 1 + 7.99, 20 + 1 + 7.99, rect, size, 1), [3, 246]);
  });

  test('outside the frame (the border, before the image loaded) names none', () => {
    assert.strictEqual(pixelAt(10, 100, rect, size, 1), null);
    assert.strictEqual(pixelAt(10 + 501, 100, rect, size, 1), null);
    assert.strictEqual(pixelAt(100, 20 + 501.5, rect, size, 1), null);
    assert.strictEqual(pixelAt(100, 100, rect, null, 1), null);
  });
});

// VS Code's debug API, recording what the panel asks of it.
function fakeCode(active) {
  const calls = [];
  return {
    calls,
    debug: {
      activeDebugSession: active,
      stopDebugging: async (s) => { calls.push(['stop', s]); },
      startDebugging: async (folder, config) => { calls.push(['start', folder, config]); return true; },
    },
    workspace: { workspaceFolders: [{ name: 'w' }] },
  };
}

describe('the panel', () => {
  test('a pick moves the vgpu session to the pixel and shows the frame there', async () => {
    const running = { type: 'vgpu', name: 'Debug pixel 125,125' };
    const code = fakeCode(running);
    const rendered = [];
    const c = new FrameController(code, async (file, pixel, diff) => { rendered.push([file, pixel, diff]); return { frame: 'png' }; });
    assert.deepStrictEqual((await c.show(program)).pixel, [125, 125]);
    const reply = await c.receive({ type: 'pick', pixel: [200, 40] });
    assert.deepStrictEqual(code.calls[0], ['stop', running]);
    assert.deepStrictEqual(code.calls[1], ['start', { name: 'w' }, launchConfig(program, [200, 40])]);
    assert.deepStrictEqual(reply, { frame: 'png', pixel: [200, 40] });
    // The difference toggle keeps the pixel; showing the panel again too.
    assert.deepStrictEqual((await c.receive({ type: 'diff', on: true })).pixel, [200, 40]);
    assert.deepStrictEqual((await c.show(program)).pixel, [200, 40]);
    assert.deepStrictEqual(rendered.map((r) => r[1]), [[125, 125], [200, 40], [200, 40], [200, 40]]);
    assert.deepStrictEqual(rendered.map((r) => r[2]), [false, false, true, true]);
    assert.strictEqual(code.calls.length, 2);
  });

  test('another debugger\'s session is left alone; bad messages do nothing', async () => {
    const code = fakeCode({ type: 'node' });
    const c = new FrameController(code, async () => ({}));
    assert.strictEqual(await c.receive({ type: 'pick', pixel: [1, 2] }), null);  // nothing shown yet
    await c.show(program);
    for (const bad of [{ type: 'pick', pixel: [-1, 2] }, { type: 'pick', pixel: [1.5, 2] }, { type: 'pick' }, { type: 'zoom' }, null])
      assert.strictEqual(await c.receive(bad), null, JSON.stringify(bad));
    await c.receive({ type: 'pick', pixel: [3, 4] });
    assert.deepStrictEqual(code.calls.map((x) => x[0]), ['start']);
  });

  test('the configuration a pick launches debugs that pixel under vgpu dap', async () => {
    const dc = new DebugClient(vgpu, 'dap', 'vgpu');
    dc.defaultTimeout = 10000;
    await dc.start();
    try {
      const config = launchConfig(program, [200, 40]);
      await dc.initializeRequest({ adapterID: 'vgpu', linesStartAt1: true, pathFormat: 'path' });
      const out = dc.waitForEvent('output');
      await dc.launchRequest(config);
      assert.match((await out).body.output, /fragment shader at pixel \(200, 40\)/);
      const stopped = dc.waitForEvent('stopped');
      await dc.configurationDoneRequest();
      assert.strictEqual((await stopped).body.reason, 'entry');
      // gl_FragCoord of the debugged lane is the pixel's centre.
      const frame = (await dc.stackTraceRequest({ threadId: 1 })).body.stackFrames[0];
      const r = await dc.evaluateRequest({ expression: 'gl_FragCoord.xy', frameId: frame.id, context: 'watch' });
      assert.strictEqual(r.body.result, 'vec2(200.5, 40.5)');
    } finally {
      await dc.stop();
    }
  });
});

describe('the frame', () => {
  test('vgpu renders the file\'s window as a PNG, and the difference from Mesa on request', async () => {
    const r = await render(vgpu, program, [124, 124], false);
    const png = Buffer.from(r.frame, 'base64');
    assert.strictEqual(png.toString('latin1', 1, 4), 'PNG');
    // IHDR: the 250x250 window of the shader_test.
    assert.strictEqual(png.readUInt32BE(16), 250);
    assert.strictEqual(png.readUInt32BE(20), 250);
    assert.match(r.message, /pixel \(124, 124\)/);
    assert.strictEqual(r.diff, undefined);
    // With the difference: vgpu compare's verdict and its picture (vgpu | mesa | difference).
    const withDiff = await render(vgpu, program, [124, 124], true);
    assert.match(withDiff.compare, /vgpu: pass +mesa: pass +\(250x250\)/);
    assert.strictEqual(Buffer.from(withDiff.diff, 'base64').readUInt32BE(16), 3 * 250);
    const bad = await render(vgpu, program, [400, 10], false);
    assert.strictEqual(bad.frame, undefined);
    assert.match(bad.message, /pixel \(400, 10\) is outside the 250x250 window/);
  });
});
