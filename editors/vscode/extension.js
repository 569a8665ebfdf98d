// The vgpu debug type: VS Code starts `vgpu dap` as the debug adapter. The command
// "vgpu: Show the Rendered Frame" opens a view of the frame vgpu renders (and, on request, its
// difference from Mesa); a click on a pixel starts a debug session there, or moves the running
// one to that pixel.
'use strict';

const vscode = require('vscode');
const path = require('path');
const { pixelAt, render, FrameController } = require('./frame');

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

let panel = null;
let controller = null;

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
 const pixelAt = ${pixelAt.toString()};
 frame.addEventListener('click', (e) => {
   // GL window coordinates (the origin is the bottom-left pixel); the image has a 1px border.
   const pixel = pixelAt(e.clientX, e.clientY, frame.getBoundingClientRect(), size, 1);
   if (pixel) vscode.postMessage({ type: 'pick', pixel });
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

async function showFrame(context) {
  const editor = vscode.window.activeTextEditor;
  const file = editor && editor.document.fileName.endsWith('.shader_test') ? editor.document.fileName
                                                                           : controller && controller.file;
  if (!file) return vscode.window.showErrorMessage('vgpu: open a .shader_test file first');
  if (!panel) {
    panel = vscode.window.createWebviewPanel('vgpuFrame', 'vgpu frame', vscode.ViewColumn.Beside, { enableScripts: true });
    // The panel's state lives as long as it does: showing it again keeps the picked pixel.
    controller = new FrameController(vscode, (f, pixel, withDiff) => render(vgpuPath(), f, pixel, withDiff));
    panel.onDidDispose(() => { panel = null; controller = null; }, null, context.subscriptions);
    panel.webview.onDidReceiveMessage(async (m) => {
      const reply = await controller.receive(m);
      if (reply && panel) panel.webview.postMessage(reply);
    }, null, context.subscriptions);
  }
  panel.title = 'vgpu: ' + path.basename(file);
  panel.webview.html = html(panel.webview, file);
  panel.webview.postMessage(await controller.show(file));
}

function activate(context) {
  context.subscriptions.push(
    vscode.debug.registerDebugAdapterDescriptorFactory('vgpu', new AdapterFactory()),
    vscode.debug.registerDebugConfigurationProvider('vgpu', new ConfigurationProvider()),
    vscode.commands.registerCommand('vgpu.showFrame', () => showFrame(context)));
}

function deactivate() {}

module.exports = { activate, deactivate };
