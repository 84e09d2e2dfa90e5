// The scene viewer: the server draws the scene from the camera the mouse
// moves (orbit, pan, dolly), one frame in flight at a time with the latest
// camera next, with the page's overrides (wireframe, shininess, a light
// dragged on a sphere about the centre of view); a click explains the pixel
// (/api/scene.explain, the numbers `glint explain` prints); a scene with an
// error shows the command's message and puts the cursor at its line and column.

const $ = (id) => document.getElementById(id);
const canvas = $('scene');
const context = canvas.getContext('2d');
const camera = { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 };
// The scene's lights and camera (/api/scene.lights), and the chosen light's
// position once dragged: [x, y, z, w] in world coordinates.
const scene = { lights: [], camera: null, moved: null };
let loadedText = null;  // the chosen file's text, to draw it by path while unedited
let busy = false, again = false, frames = 0, since = performance.now();

// The view's parameters, shared by the picture and the explanation, as `glint render` takes them.
function viewQuery(width) {
  const q = new URLSearchParams({ size: `${width}x480`, yaw: camera.yaw.toFixed(3), pitch: camera.pitch.toFixed(3),
                                  dolly: camera.dolly.toFixed(4), 'pan-x': camera.panX.toFixed(4),
                                  'pan-y': camera.panY.toFixed(4) });
  if ($('shading').value) q.set('shading', $('shading').value);
  if ($('wireframe').checked) q.set('wireframe', '1');
  if ($('shininess-on').checked) q.set('shininess', $('shininess').value);
  if (scene.moved && $('light').value !== '') {
    q.set('light', $('light').value);
    q.set('light-position', scene.moved.slice(0, 3).map((v) => v.toFixed(4)).join(','));
  }
  return q;
}

function pictureWidth() { return $('compare').value ? 480 : 640; }

function pictureQuery() {
  const q = viewQuery(pictureWidth());
  if ($('compare').value) q.set('compare', $('compare').value);
  // While the mouse moves: no supersampling and quick compression; the scene's own once it stops.
  if (drag || wheelling) {
    q.set('samples', '1');
    q.set('compression', '1');
  }
  return q;
}

// The scene by path while the text is the file's, else the text itself.
function sceneFetch(endpoint, q) {
  const file = $('scene-file').value;
  if (file && $('text').value === loadedText) {
    q.set('path', file);
    return fetch(`${endpoint}?${q}`);
  }
  return fetch(`${endpoint}?${q}`, { method: 'POST', body: $('text').value });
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
  try {
    const q = pictureQuery();
    const response = await sceneFetch('/api/scene.png', q);
    if (response.ok) {
      const bitmap = await createImageBitmap(await response.blob());
      canvas.width = bitmap.width;
      canvas.height = bitmap.height;
      context.drawImage(bitmap, 0, 0);
      $('message').textContent = '';
      document.body.dataset.state = 'ready';
      canvas.dataset.query = q.toString();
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

async function loadLights() {
  const response = await sceneFetch('/api/scene.lights', new URLSearchParams());
  if (!response.ok) return;
  const info = await response.json();
  scene.lights = info.lights.map((l) => l.position);
  scene.camera = info.camera;
  scene.moved = null;
  const chosen = $('light').value;
  $('light').length = 1;
  scene.lights.forEach((p, i) => $('light').add(new Option(`${i} (${p[3] === 0 ? 'directional' : 'positional'})`, i)));
  $('light').value = chosen !== '' && Number(chosen) < scene.lights.length ? chosen : (scene.lights.length ? '0' : '');
}

async function loadFile(name) {
  const response = await fetch('/api/scene-file?' + new URLSearchParams({ path: name }));
  if (!response.ok) return showError((await response.text()).trim());
  loadedText = await response.text();
  $('text').value = loadedText;
  Object.assign(camera, { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 });
  draw();
  loadLights();
}

// Vector helpers for the light drag (Rodrigues' rotation about a unit axis).
const sub = (a, b) => a.map((v, i) => v - b[i]);
const add = (a, b) => a.map((v, i) => v + b[i]);
const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const unit = (a) => { const l = Math.hypot(...a); return l > 0 ? a.map((v) => v / l) : a; };
function rotate(v, axis, degrees) {
  const t = (degrees * Math.PI) / 180, c = Math.cos(t), s = Math.sin(t), k = cross(axis, v), d = dot(axis, v);
  return v.map((x, i) => x * c + k[i] * s + axis[i] * d * (1 - c));
}

// Moves the chosen light on a sphere about the centre of view (a directional
// light's direction about the origin): dx turns it about the camera's up
// vector, dy about the orbited view's right vector.
function dragLight(dx, dy) {
  const index = $('light').value;
  if (index === '' || !scene.camera) return;
  const position = scene.moved || scene.lights[Number(index)].slice();
  const directional = position[3] === 0;
  const centre = directional ? [0, 0, 0] : scene.camera.center;
  const up = unit(scene.camera.up);
  const right = rotate(unit(cross(sub(scene.camera.center, scene.camera.eye), up)), up, camera.yaw);
  let v = rotate(sub(position.slice(0, 3), centre), up, dx * 0.5);
  v = rotate(v, right, dy * 0.5);
  scene.moved = [...add(centre, v), position[3]];
  draw();
}

// C's %.6g, as `glint explain` prints its numbers.
function g(v) {
  if (Object.is(v, -0)) return '-0';
  const [mantissa, exponent] = Number(v).toExponential(5).split('e');
  const power = Number(exponent);
  if (power < -4 || power >= 6)
    return `${Number(mantissa)}e${power < 0 ? '-' : '+'}${String(Math.abs(power)).padStart(2, '0')}`;
  return String(Number(Number(v).toPrecision(6)));
}
const vec = (v) => `(${v.map(g).join(', ')})`;

// The explanation as `glint explain` prints it.
function explanationText(e) {
  const lines = [];
  const terms = (t, indent) => {
    lines.push(`${indent}position ${vec(t.position)} (eye space)`);
    lines.push(`${indent}N ${vec(t.N)}  V ${vec(t.V)}`);
    lines.push(`${indent}emission ${vec(t.emission)}`);
    lines.push(`${indent}global ambient ${vec(t.global_ambient)}`);
    t.lights.forEach((l, i) => {
      let line = `${indent}light ${i}: L ${vec(l.L)}  N.L ${g(l.N_dot_L)}`;
      if (l.H) line += `  H ${vec(l.H)}  N.H ${g(l.N_dot_H)}`;
      if (l.R) line += `  R ${vec(l.R)}  R.V ${g(l.R_dot_V)}`;
      lines.push(line);
      lines.push(`${indent}  distance ${g(l.distance)}  attenuation ${g(l.attenuation)}  spot ${g(l.spot)}`);
      lines.push(`${indent}  ambient ${vec(l.ambient)}  diffuse ${vec(l.diffuse)}  specular ${vec(l.specular)}`);
      lines.push(`${indent}  attenuation x spot x sum ${vec(l.total)}`);
    });
    lines.push(`${indent}before clamping ${vec(t.unclamped)}`);
    lines.push(`${indent}after clamping  ${vec(t.clamped)}`);
  };
  const t = e.triangle;
  const material = e.object.material ? `, material ${e.object.material.index} "${e.object.material.name}"` : '';
  lines.push(`pixel ${e.pixel.join(',')} of ${e.size.join('x')}: ${e.object.path} (${e.object.type})${material}`);
  lines.push(`triangle ${t.number} of range ${t.range}, vertices ${t.vertices.join(' ')} (provoking ${t.provoking}), ` +
             `${t.back_facing ? 'back' : 'front'} face, depth ${g(t.depth)}`);
  lines.push(`shading ${e.shading}, ${e.lit ? 'lit' : 'unlit'}${e.two_sided_back ? ' (back material, -N: two-sided lighting)' : ''}`);
  if (e.terms) {
    lines.push(e.shading === 'phong' ? 'at the pixel:' : "the face's colour:");
    terms(e.terms, '  ');
  } else {
    e.corners.forEach((c) => {
      lines.push(`vertex ${c.vertex}: weight ${g(c.weight)}, colour ${vec(c.color)}`);
      if (c.terms) terms(c.terms, '  ');
    });
    lines.push(`interpolated ${vec(e.color)}`);
  }
  lines.push(`colour ${vec(e.color)}, in 8 bits (${e.explained.join(', ')}); rendered (${e.rendered.join(', ')})` +
             (e.textured ? ' (textured: the texture modulates the colour explained)'
               : e.blended ? ' (translucent: blended over what lies behind)' : ''));
  return lines.join('\n');
}

// The command that prints the same explanation.
function explainCommand(q, x, y) {
  const file = $('scene-file').value && $('text').value === loadedText ? $('scene-file').value : 'scene.json';
  const args = ['glint', 'explain', file, '--pixel', `${x},${y}`, '--size', q.get('size'),
                '--orbit', `${q.get('yaw')},${q.get('pitch')}`, '--dolly', q.get('dolly'),
                '--pan', `${q.get('pan-x')},${q.get('pan-y')}`];
  if (q.get('shading')) args.push('--shading', q.get('shading'));
  if (q.get('wireframe')) args.push('--wireframe');
  if (q.get('shininess')) args.push('--shininess', q.get('shininess'));
  if (q.get('light')) args.push('--light', q.get('light'), '--light-position', q.get('light-position'));
  return args;
}

// Explains the canvas pixel (x, y); in the side-by-side view, a pixel of the
// right picture is explained under the second shading.
async function explain(x, y) {
  const width = pictureWidth();
  const q = viewQuery(width);
  if (x >= width && $('compare').value) {
    x -= width;
    q.set('shading', $('compare').value);
  }
  q.set('pixel', `${x},${y}`);
  $('explain').hidden = false;
  $('explain-pixel').textContent = `${x},${y}`;
  const command = explainCommand(q, x, y);
  const response = await sceneFetch('/api/scene.explain', q);
  const panel = $('explain');
  if (response.ok) {
    const explanation = await response.json();
    $('explain-text').textContent = explanationText(explanation);
    panel.dataset.json = JSON.stringify(explanation);
  } else {
    $('explain-text').textContent = (await response.text()).trim();
    panel.dataset.json = '';
  }
  $('explain-command').textContent = command.join(' ');
  panel.dataset.command = JSON.stringify(command);
  panel.dataset.done = String(Number(panel.dataset.done || 0) + 1);
}

let drag = null;
canvas.addEventListener('pointerdown', (event) => {
  const light = event.altKey || $('move-light').checked;
  drag = { x: event.clientX, y: event.clientY, pan: event.shiftKey, light, moved: false,
           pixel: [event.offsetX, event.offsetY] };
  canvas.setPointerCapture(event.pointerId);
});
canvas.addEventListener('pointermove', (event) => {
  if (!drag) return;
  const dx = event.clientX - drag.x, dy = event.clientY - drag.y;
  if (dx === 0 && dy === 0) return;
  drag.x = event.clientX;
  drag.y = event.clientY;
  drag.moved = true;
  if (drag.light) return dragLight(dx, dy);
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
  const click = drag && !drag.moved ? drag.pixel : null;
  drag = null;
  if (click) {
    const scale = canvas.width / canvas.clientWidth;
    explain(Math.floor(click[0] * scale), Math.floor(click[1] * scale));
  } else {
    draw();
  }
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
  editTimer = setTimeout(() => {
    draw();
    loadLights();
  }, 300);
});
for (const id of ['shading', 'compare', 'wireframe']) $(id).addEventListener('change', draw);
$('shininess-on').addEventListener('change', () => {
  $('shininess').disabled = !$('shininess-on').checked;
  $('shininess-value').textContent = $('shininess-on').checked ? $('shininess').value : "the scene's";
  draw();
});
$('shininess').addEventListener('input', () => {
  $('shininess-value').textContent = $('shininess').value;
  draw();
});
$('light').addEventListener('change', () => {
  scene.moved = null;
  draw();
});
$('explain-close').addEventListener('click', () => { $('explain').hidden = true; });
$('scene-file').addEventListener('change', (event) => event.target.value && loadFile(event.target.value));
// A scene file from the computer: its text, drawn as pasted text.
$('upload').addEventListener('change', async (event) => {
  const file = event.target.files[0];
  if (!file) return;
  $('scene-file').value = '';
  loadedText = null;
  $('text').value = await file.text();
  Object.assign(camera, { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 });
  scene.moved = null;
  draw();
  loadLights();
});
$('reset-camera').addEventListener('click', () => {
  Object.assign(camera, { yaw: 0, pitch: 0, dolly: 1, panX: 0, panY: 0 });
  scene.moved = null;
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
window.glintScene = { camera, scene, draw, explain, dragLight };
