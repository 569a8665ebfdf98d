// The rendered-frame view's logic, apart from VS Code's API (which the extension passes in, and
// the tests replace): where a click on the frame lands in GL window coordinates, the launch
// configuration a picked pixel starts, rendering the frame with vgpu, and the panel's handling of
// the view's messages.
'use strict';

const cp = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

// The pixel under a click at (clientX, clientY) on the frame's image, whose bounding box is `rect`
// (border included, `border` pixels each side) and which shows a frame of `size` [width, height]:
// GL window coordinates, the origin at the bottom-left pixel. Null outside the frame (on the
// border, or before the image has loaded). The view's script runs this same function.
function pixelAt(clientX, clientY, rect, size, border) {
  if (!size || !rect) return null;
  const width = rect.width - 2 * border, height = rect.height - 2 * border;
  if (!(width > 0 && height > 0)) return null;
  const x = Math.floor(((clientX - rect.left - border) / width) * size[0]);
  const row = Math.floor(((clientY - rect.top - border) / height) * size[1]);
  if (x < 0 || row < 0 || x >= size[0] || row >= size[1]) return null;
  return [x, size[1] - 1 - row];
}

// The launch configuration that debugs `pixel` of the shader_test `file`, stopped before its
// first line.
function launchConfig(file, pixel) {
  return { type: 'vgpu', request: 'launch', name: `Debug pixel ${pixel[0]},${pixel[1]}`, program: file, pixel, stopOnEntry: true };
}

// Runs vgpu and resolves with its exit status and output.
function run(vgpu, args) {
  return new Promise((resolve) => {
    cp.execFile(vgpu, args, { maxBuffer: 64 << 20 }, (error, stdout, stderr) => {
      resolve({ status: error ? (typeof error.code === 'number' ? error.code : 1) : 0, stdout, stderr });
    });
  });
}

// The frame vgpu renders for `file` with the pixel's quad outlined (PNG, base64), with vgpu's
// difference from Mesa when asked, and the first lines vgpu printed.
async function render(vgpu, file, pixel, withDiff) {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'vgpu-'));
  const frame = path.join(dir, 'frame.png');
  const r = await run(vgpu, ['debug', file, '--pixel', `${pixel[0]},${pixel[1]}`, '--png', frame, '--script', '/dev/null']);
  const images = {};
  if (fs.existsSync(frame)) images.frame = fs.readFileSync(frame).toString('base64');
  if (withDiff) {
    const diff = path.join(dir, 'diff.png');
    const c = await run(vgpu, ['compare', file, '--diff', diff]);
    images.compare = (c.stdout + c.stderr).trim();
    if (fs.existsSync(diff)) images.diff = fs.readFileSync(diff).toString('base64');
  }
  fs.rmSync(dir, { recursive: true, force: true });
  images.message = (r.stdout + r.stderr).split('\n').slice(0, 3).join('\n');
  return images;
}

// One panel's state: the file it shows, the picked pixel and whether the difference is shown.
// `code` is VS Code's API (debug, workspace); `renderFrame(file, pixel, withDiff)` renders.
class FrameController {
  constructor(code, renderFrame) {
    this.code = code;
    this.renderFrame = renderFrame;
    this.file = null;
    this.pixel = [125, 125];
    this.withDiff = false;
  }

  // The message that shows `file` (the pixel picked in it is kept; another file starts at the
  // centre of a 250x250 window, piglit's default).
  async show(file) {
    if (file !== this.file) this.pixel = [125, 125];
    this.file = file;
    return { ...(await this.renderFrame(this.file, this.pixel, this.withDiff)), pixel: this.pixel };
  }

  // A message from the view: 'pick' debugs that pixel (a running vgpu session is stopped first,
  // so the session moves there), 'diff' shows or hides the difference. Resolves with the
  // message to post back, or null for one it does not know.
  async receive(m) {
    if (!m || !this.file) return null;
    if (m.type === 'pick') {
      const p = m.pixel;
      if (!Array.isArray(p) || p.length !== 2 || !p.every((v) => Number.isInteger(v) && v >= 0)) return null;
      this.pixel = p;
      const active = this.code.debug.activeDebugSession;
      if (active && active.type === 'vgpu') await this.code.debug.stopDebugging(active);
      const folders = this.code.workspace.workspaceFolders;
      await this.code.debug.startDebugging(folders ? folders[0] : undefined, launchConfig(this.file, p));
    } else if (m.type === 'diff') {
      this.withDiff = !!m.on;
    } else {
      return null;
    }
    return this.show(this.file);
  }
}

module.exports = { pixelAt, launchConfig, render, FrameController };
