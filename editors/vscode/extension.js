// The vgpu debug type: VS Code starts `vgpu dap` as the debug adapter. The command
// "vgpu: Show the Rendered Frame" opens a view of the frame vgpu renders (and, on request, its
// difference from Mesa); a click on a pixel starts a debug session there, or moves the running
// one to that pixel.
'use strict';

const vscode = require('vscode');
const cp = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

function vgpuPath() {
  return vscode.workspace.getConfiguration('vgpu').get('path') || 'vgpu';
}

class AdapterFactory {
  createDebugAdapterDescriptor() {
    return new vscode.DebugAdapterExecutable(vgpuPath(), ['dap']);
  }
}

class ConfigurationProvider {
  // F5 on a shader_test with no launch.json: debug the pixel at the window's centre.
  resolveDebugConfiguration(folder, config) {
    if (!config.type && !config.request && !config.name) {
      const editor = vscode.window.activeTextEditor;
      if (editor && editor.document.fileName.endsWith('.shader_test')) {
        config.type = 'vgpu';
        config.name = 'Debug a pixel';
        config.request = 'launch';
        config.program = '${file}';
        config.pixel = [125, 125];
        config.stopOnEntry = true;
      }
    }
    if (config.trace) {
      // A trace's pixel selects the draw: the adapter says what is missing.
      return config;
    }
    if (!config.program) {
      return vscode.window
        .showInformationMessage('vgpu: no shader_test ("program") or apitrace trace ("trace") to debug')
        .then(() => undefined);
    }
    if (!config.pixel && config.vertex === undefined) config.pixel = [125, 125];
    return config;
  }
}

// Runs vgpu and resolves with its exit status and output.
function run(args) {
  return new Promise((resolve) => {
    cp.execFile(vgpuPath(), args, { maxBuffer: 64 << 20 }, (error, stdout, stderr) => {
      resolve({ status: error ? (typeof error.code === 'number' ? error.code : 1) : 0, stdout, stderr });
    });
  });
}

let panel = null;
let panelFile = null;

async function render(file, pixel, withDiff) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'vgpu-'));
  const frame = path.join(dir, 'frame.png');
  const args = ['debug', file, '--pixel', `${pixel[0]},${pixel[1]}`, '--png', frame, '--script', '/dev/null'];
  const r = await run(args);
  const images = {};
  if (fs.existsSync(frame)) images.frame = fs.readFileSync(frame).toString('base64');
  if (withDiff) {
    const diff = path.join(dir, 'diff.png');
    const c = await run(['compare', file, '--diff', diff]);
    images.compare = (c.stdout + c.stderr).trim();
    if (fs.existsSync(diff)) images.diff = fs.readFileSync(diff).toString('base64');
  }
  fs.rmSync(dir, { recursive: true, force: true });
  images.message = (r.stdout + r.stderr).split('\n').slice(0, 3).join('\n');
  return images;
}

function html(webview, file) {
  const nonce = Math.random().toString(36).slice(2);
  return `<!DOCTYPE html><html><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'nonce-${nonce}';">
<style>
 body { font-family: var(--vscode-font-family); }
 img { image-rendering: pixelated; width: 500px; cursor: crosshair; border: 1px solid var(--vscode-panel-border); }
 #diff { cursor: default; }
 pre { white-space: pre-wrap; }
</style></head><body>
<div>${path.basename(file)}: click a pixel to debug it. <label><input type="checkbox" id="withDiff"> vgpu's difference from Mesa</label></div>
<div><img id="frame" alt="the frame vgpu renders"></div>
<div id="where"></div>
<div><img id="diff" alt="" hidden></div>
<pre id="message"></pre>
<script nonce="${nonce}">
 const vscode = acquireVsCodeApi();
 const frame = document.getElementById('frame');
 let size = null;
 frame.addEventListener('load', () => { size = [frame.naturalWidth, frame.naturalHeight]; });
 frame.addEventListener('click', (e) => {
   if (!size) return;
   const r = frame.getBoundingClientRect();
   const x = Math.floor((e.clientX - r.left) / r.width * size[0]);
   const row = Math.floor((e.clientY - r.top) / r.height * size[1]);
   // GL window coordinates: the origin is the bottom-left pixel.
   vscode.postMessage({ type: 'pick', pixel: [x, size[1] - 1 - row] });
 });
 document.getElementById('withDiff').addEventListener('change', (e) => vscode.postMessage({ type: 'diff', on: e.target.checked }));
 window.addEventListener('message', (e) => {
   const m = e.data;
   if (m.frame) frame.src = 'data:image/png;base64,' + m.frame;
   const diff = document.getElementById('diff');
   diff.hidden = !m.diff;
   if (m.diff) diff.src = 'data:image/png;base64,' + m.diff;
   document.getElementById('where').textContent = m.pixel ? 'pixel (' + m.pixel[0] + ', ' + m.pixel[1] + '), its quad marked' : '';
   document.getElementById('message').textContent = (m.message || '') + (m.compare ? '\\n' + m.compare : '');
 });
</script></body></html>`;
}

async function pick(file, pixel) {
  const config = { type: 'vgpu', request: 'launch', name: `Debug pixel ${pixel[0]},${pixel[1]}`, program: file, pixel, stopOnEntry: true };
  const active = vscode.debug.activeDebugSession;
  if (active && active.type === 'vgpu') await vscode.debug.stopDebugging(active);
  await vscode.debug.startDebugging(vscode.workspace.workspaceFolders ? vscode.workspace.workspaceFolders[0] : undefined, config);
}

async function showFrame(context) {
  const editor = vscode.window.activeTextEditor;
  const file = editor && editor.document.fileName.endsWith('.shader_test') ? editor.document.fileName : panelFile;
  if (!file) return vscode.window.showErrorMessage('vgpu: open a .shader_test file first');
  panelFile = file;
  let pixel = [125, 125];
  let withDiff = false;
  if (!panel) {
    panel = vscode.window.createWebviewPanel('vgpuFrame', 'vgpu frame', vscode.ViewColumn.Beside, { enableScripts: true });
    panel.onDidDispose(() => { panel = null; }, null, context.subscriptions);
    panel.webview.onDidReceiveMessage(async (m) => {
      if (m.type === 'pick') {
        pixel = m.pixel;
        await pick(panelFile, pixel);
      } else if (m.type === 'diff') {
        withDiff = m.on;
      }
      panel.webview.postMessage({ ...(await render(panelFile, pixel, withDiff)), pixel });
    }, null, context.subscriptions);
  }
  panel.title = 'vgpu: ' + path.basename(file);
  panel.webview.html = html(panel.webview, file);
  panel.webview.postMessage({ ...(await render(file, pixel, withDiff)), pixel });
}

function activate(context) {
  context.subscriptions.push(
    vscode.debug.registerDebugAdapterDescriptorFactory('vgpu', new AdapterFactory()),
    vscode.debug.registerDebugConfigurationProvider('vgpu', new ConfigurationProvider()),
    vscode.commands.registerCommand('vgpu.showFrame', () => showFrame(context)));
}

function deactivate() {}

module.exports = { activate, deactivate };
