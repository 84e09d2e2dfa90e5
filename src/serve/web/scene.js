// The scene viewer: the server draws the scene from the camera the mouse
// moves (orbit, pan, dolly), one frame in flight at a time with the latest
// camera next; a scene with an error shows the command's message and puts
// the cursor at its line and column.

const $ = (id) => document.getElementById(id);
const canvas = $('scene');
const context = canvas.getContext('2d');
const camera = { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 };
let loadedText = null;  // the chosen file's text, to draw it by path while unedited
let busy = false, again = false, frames = 0, since = performance.now();

function query() {
  const compare = $('compare').value;
  const width = compare ? 480 : 640;
  const q = new URLSearchParams({ size: `${width}x480`, yaw: camera.yaw.toFixed(3), pitch: camera.pitch.toFixed(3),
                                  dolly: camera.dolly.toFixed(4), 'pan-x': camera.panX.toFixed(4),
                                  'pan-y': camera.panY.toFixed(4) });
  if ($('shading').value) q.set('shading', $('shading').value);
  if (compare) q.set('compare', compare);
  // While the mouse moves, frames without supersampling; the scene's own once it stops.
  if (drag || wheelling) q.set('samples', '1');
  return q;
}

function showError(message) {
  $('message').textContent = message;
  const place = /^[^:]*:(\d+):(\d+):/.exec(message);
  if (!place) return;
  const lines = $('text').value.split('\n');
  let offset = 0;
  for (let i = 0; i < Number(place[1]) - 1 && i < lines.length; ++i) offset += lines[i].length + 1;
  offset += Number(place[2]) - 1;
  $('text').setSelectionRange(offset, offset + 1);
}

async function draw() {
  if (busy) {
    again = true;
    return;
  }
  busy = true;
  const q = query();
  const file = $('scene-file').value;
  let response;
  try {
    if (file && $('text').value === loadedText) {
      q.set('path', file);
      response = await fetch('/api/scene.png?' + q);
    } else {
      response = await fetch('/api/scene.png?' + q, { method: 'POST', body: $('text').value });
    }
    if (response.ok) {
      const bitmap = await createImageBitmap(await response.blob());
      canvas.width = bitmap.width;
      canvas.height = bitmap.height;
      context.drawImage(bitmap, 0, 0);
      $('message').textContent = '';
      document.body.dataset.state = 'ready';
      canvas.dataset.frames = String(Number(canvas.dataset.frames || 0) + 1);
      ++frames;
    } else {
      showError((await response.text()).trim());
      document.body.dataset.state = 'error';
    }
  } catch (error) {
    showError(String(error));
  }
  const now = performance.now();
  if (now - since > 1000) {
    $('fps').textContent = `${((frames * 1000) / (now - since)).toFixed(1)} frames/s`;
    frames = 0;
    since = now;
  }
  busy = false;
  if (again) {
    again = false;
    draw();
  }
}

async function loadFile(name) {
  const response = await fetch('/api/scene-file?' + new URLSearchParams({ path: name }));
  if (!response.ok) return showError((await response.text()).trim());
  loadedText = await response.text();
  $('text').value = loadedText;
  Object.assign(camera, { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 });
  draw();
}

let drag = null;
canvas.addEventListener('pointerdown', (event) => {
  drag = { x: event.clientX, y: event.clientY, pan: event.shiftKey };
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener('pointermove', (event) => {
  if (!drag) return;
  const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
  drag.x = event.clientX;
  drag.y = event.clientY;
  if (drag.pan) {
    camera.panX -= dx / 480;
    camera.panY += dy / 480;
  } else {
    camera.yaw -= dx * 0.5;
    camera.pitch = Math.max(-89, Math.min(89, camera.pitch + dy * 0.5));
  }
  draw();
});
canvas.addEventListener('pointerup', () => {
  drag = null;
  draw();
});
let wheelling = null;
canvas.addEventListener('wheel', (event) => {
  event.preventDefault();
  camera.dolly = Math.max(0.01, Math.min(100, camera.dolly * Math.pow(1.1, event.deltaY / 100)));
  clearTimeout(wheelling);
  wheelling = setTimeout(() => {
    wheelling = null;
    draw();
  }, 300);
  draw();
}, { passive: false });

let editTimer = null;
$('text').addEventListener('input', () => {
  clearTimeout(editTimer);
  editTimer = setTimeout(draw, 300);
});
for (const id of ['shading', 'compare']) $(id).addEventListener('change', draw);
$('scene-file').addEventListener('change', (event) => event.target.value && loadFile(event.target.value));
$('reset-camera').addEventListener('click', () => {
  Object.assign(camera, { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 });
  draw();
});

fetch('/api/scenes').then((r) => r.json()).then((names) => {
  for (const name of names) $('scene-file').add(new Option(name, name));
  const wanted = new URLSearchParams(location.search).get('scene') ||
                 names.find((n) => n.endsWith('showcase.json')) || names[0];
  if (wanted) {
    $('scene-file').value = wanted;
    loadFile(wanted);
  }
});
window.glintScene = { camera, draw };
