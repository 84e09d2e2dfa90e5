// The fractal workbench: a Koch-style generator edited on a canvas (its
// points dragged, added and removed), drawn from the points the server's
// library builds, with the segment count, the similarity dimension and the
// box-counting estimate it computes; Hilbert and Peano curves by order;
// terrains (view, heightmap, measured dimension) and planets.

const $ = (id) => document.getElementById(id);

// Numbers as `glint curve` prints them (%.6g) and to a few figures.
const g6 = (value) => String(Number(value.toPrecision(6)));
const figures = (value, digits) => String(Number(value.toPrecision(digits)));

// ---- The generator editor ------------------------------------------------

const editor = $('generator');
const editorContext = editor.getContext('2d');
const presets = {
  koch: [[0, 0], [1 / 3, 0], [0.5, 0.2887], [2 / 3, 0], [1, 0]],
  'square-bump': [[0, 0], [1 / 3, 0], [1 / 3, 1 / 3], [2 / 3, 1 / 3], [2 / 3, 0], [1, 0]],
  'quadratic-koch': [[0, 0], [0.25, 0], [0.25, 0.25], [0.5, 0.25], [0.5, 0], [0.5, -0.25], [0.75, -0.25],
                     [0.75, 0], [1, 0]],
  levy: [[0, 0], [0.5, 0.5], [1, 0]],
};
let points = presets.koch.map((p) => [...p]);
let selected = -1, dragging = -1;

// The editor shows x in [-0.1, 1.1] and y in [-0.45, 0.45] (its canvas is 440 x 330), y up.
const scale = editor.width / 1.2;
const toCanvas = ([x, y]) => [(x + 0.1) * scale, editor.height / 2 - y * scale];
const fromCanvas = (cx, cy) => [cx / scale - 0.1, (editor.height / 2 - cy) / scale];
const rounded = (v) => Math.round(v * 10000) / 10000;

function generatorText() {
  return points.map(([x, y]) => `${rounded(x)},${rounded(y)}`).join(' ');
}

function drawEditor() {
  const c = editorContext;
  c.clearRect(0, 0, editor.width, editor.height);
  c.strokeStyle = '#ccc';
  c.beginPath();
  c.moveTo(...toCanvas([0, 0]));
  c.lineTo(...toCanvas([1, 0]));
  c.stroke();
  c.strokeStyle = '#246';
  c.lineWidth = 2;
  c.beginPath();
  points.forEach((p, i) => (i ? c.lineTo(...toCanvas(p)) : c.moveTo(...toCanvas(p))));
  c.stroke();
  points.forEach((p, i) => {
    const [x, y] = toCanvas(p);
    c.fillStyle = i === 0 || i === points.length - 1 ? '#888' : i === selected ? '#e40' : '#fa3';
    c.beginPath();
    c.arc(x, y, 6, 0, 2 * Math.PI);
    c.fill();
  });
}

function pointAt(cx, cy) {
  for (let i = 1; i < points.length - 1; ++i) {
    const [x, y] = toCanvas(points[i]);
    if (Math.hypot(x - cx, y - cy) <= 9) return i;
  }
  return -1;
}

function canvasPosition(event) {
  const box = editor.getBoundingClientRect();
  return [event.clientX - box.left, event.clientY - box.top];
}

editor.addEventListener('mousedown', (event) => {
  if (event.button !== 0) return;
  const hit = pointAt(...canvasPosition(event));
  selected = hit;
  dragging = hit;
  drawEditor();
});
window.addEventListener('mousemove', (event) => {
  if (dragging < 0) return;
  const [x, y] = fromCanvas(...canvasPosition(event));
  points[dragging] = [Math.min(1.1, Math.max(-0.1, x)), Math.min(0.45, Math.max(-0.45, y))];
  generatorChanged();
});
window.addEventListener('mouseup', () => {
  if (dragging >= 0) generatorChanged();
  dragging = -1;
});
editor.addEventListener('contextmenu', (event) => {
  event.preventDefault();
  const hit = pointAt(...canvasPosition(event));
  if (hit > 0) removePoint(hit);
});
editor.addEventListener('dblclick', (event) => {
  const [cx, cy] = canvasPosition(event);
  const [x, y] = fromCanvas(cx, cy);
  // Into the piece nearest the click.
  let best = 0, bestDistance = Infinity;
  for (let i = 0; i + 1 < points.length; ++i) {
    const [ax, ay] = points[i], [bx, by] = points[i + 1];
    const length2 = (bx - ax) ** 2 + (by - ay) ** 2 || 1;
    const t = Math.min(1, Math.max(0, ((x - ax) * (bx - ax) + (y - ay) * (by - ay)) / length2));
    const d = Math.hypot(ax + t * (bx - ax) - x, ay + t * (by - ay) - y);
    if (d < bestDistance) [best, bestDistance] = [i, d];
  }
  points.splice(best + 1, 0, [x, y]);
  selected = best + 1;
  generatorChanged();
});

function removePoint(index) {
  if (index <= 0 || index >= points.length - 1 || points.length <= 3) return;
  points.splice(index, 1);
  selected = -1;
  generatorChanged();
}

$('add-point').addEventListener('click', () => {
  // At the middle of the longest piece.
  let longest = 0;
  const length = (i) => Math.hypot(points[i + 1][0] - points[i][0], points[i + 1][1] - points[i][1]);
  for (let i = 1; i + 1 < points.length; ++i) if (length(i) > length(longest)) longest = i;
  const [a, b] = [points[longest], points[longest + 1]];
  points.splice(longest + 1, 0, [(a[0] + b[0]) / 2, (a[1] + b[1]) / 2]);
  selected = longest + 1;
  generatorChanged();
});
$('remove-point').addEventListener('click', () => removePoint(selected > 0 ? selected : points.length - 2));

$('generator-text').addEventListener('change', () => {
  const parsed = $('generator-text').value.trim().split(/\s+/).map((pair) => pair.split(',').map(Number));
  if (parsed.every((p) => p.length === 2 && p.every(Number.isFinite))) points = parsed;
  selected = -1;
  drawEditor();
  requestCurve();
});
$('preset').addEventListener('change', () => {
  points = presets[$('preset').value].map((p) => [...p]);
  selected = -1;
  generatorChanged();
});

function generatorChanged() {
  $('generator-text').value = generatorText();
  drawEditor();
  requestCurve();
}

// ---- The curve -----------------------------------------------------------

const curveCanvas = $('curve');
const curveContext = curveCanvas.getContext('2d');
let curveBusy = false, curveAgain = false;

function curveQuery() {
  const kind = $('kind').value;
  const q = new URLSearchParams({ kind, depth: $('depth').value });
  if (kind === 'koch') {
    q.set('initiator', $('initiator').value);
    q.set('generator', $('generator-text').value);
    q.set('bump', $('bump').value);
  }
  return q;
}

function drawCurve(polylines) {
  const c = curveContext;
  c.clearRect(0, 0, curveCanvas.width, curveCanvas.height);
  let minX = Infinity, minY = Infinity, maxX = -Infinity, maxY = -Infinity;
  for (const line of polylines)
    for (let i = 0; i < line.length; i += 2) {
      minX = Math.min(minX, line[i]);
      maxX = Math.max(maxX, line[i]);
      minY = Math.min(minY, line[i + 1]);
      maxY = Math.max(maxY, line[i + 1]);
    }
  if (!Number.isFinite(minX)) return;
  // The bounding box into the canvas, aspect kept, y up, as `glint curve -o x.png` maps it.
  const margin = 0.04 * Math.max(curveCanvas.width, curveCanvas.height);
  const s = Math.min((curveCanvas.width - 2 * margin) / (maxX - minX || 1),
                     (curveCanvas.height - 2 * margin) / (maxY - minY || 1));
  const ox = (curveCanvas.width - s * (maxX - minX)) / 2, oy = (curveCanvas.height + s * (maxY - minY)) / 2;
  c.strokeStyle = '#000';
  c.lineWidth = 1;
  c.beginPath();
  for (const line of polylines) {
    c.moveTo(ox + s * (line[0] - minX), oy - s * (line[1] - minY));
    for (let i = 2; i < line.length; i += 2) c.lineTo(ox + s * (line[i] - minX), oy - s * (line[i + 1] - minY));
  }
  c.stroke();
}

async function requestCurve() {
  if (curveBusy) {
    curveAgain = true;
    return;
  }
  curveBusy = true;
  document.body.dataset.curve = 'busy';
  try {
    const response = await fetch('/api/curve?' + curveQuery());
    if (response.ok) {
      const answer = await response.json();
      drawCurve(answer.polylines);
      $('message').textContent = '';
      $('segments').textContent = String(answer.segments);
      $('length').textContent = g6(answer.length);
      $('similarity').textContent = answer.dimension ? g6(answer.dimension.value) : 'not known';
      $('formula').textContent = answer.dimension ? answer.dimension.formula : '';
      const boxes = answer.boxCounting;
      $('box-dimension').textContent = boxes.error ? '' : figures(boxes.dimension, 4);
      $('box-fit').textContent = boxes.error ? boxes.error
        : `(${boxes.scales.length} scales, r² = ${figures(boxes.rSquared, 4)})`;
    } else {
      $('message').textContent = (await response.text()).trim();
    }
  } finally {
    curveBusy = false;
    if (curveAgain) {
      curveAgain = false;
      requestCurve();
    } else {
      document.body.dataset.curve = 'ready';
    }
  }
}

function kindChanged() {
  const koch = $('kind').value === 'koch';
  for (const id of ['initiator', 'preset', 'bump', 'add-point', 'remove-point', 'generator-text'])
    $(id).disabled = !koch;
  requestCurve();
}
$('kind').addEventListener('change', () => {
  $('depth').value = { koch: 4, hilbert: 5, peano: 3 }[$('kind').value];
  kindChanged();
});
for (const id of ['depth', 'initiator', 'bump']) $(id).addEventListener('change', requestCurve);

// ---- Terrain and planets -----------------------------------------------------

// The server cancels this page's terrain (or planet) request in progress
// when the next one comes (its session and kind); the superseded answer
// (409) and any answer to a request that is no longer the latest are ignored.
const session = Math.random().toString(36).slice(2, 12);
const latest = { terrain: 0, planet: 0 };

// A PNG endpoint's picture into an <img>, or its message; false when the
// request was superseded or failed.
async function showPicture(image, messageId, url, isLatest) {
  const response = await fetch(url);
  if (!isLatest()) return false;
  if (!response.ok) {
    $(messageId).textContent = (await response.text()).trim();
    return false;
  }
  const blob = await response.blob();
  if (!isLatest()) return false;
  URL.revokeObjectURL(image.src);
  image.src = URL.createObjectURL(blob);
  await image.decode();
  $(messageId).textContent = '';
  return isLatest();
}

async function requestTerrain() {
  const request = ++latest.terrain;
  const isLatest = () => request === latest.terrain;
  document.body.dataset.terrain = 'busy';
  const q = new URLSearchParams({ method: $('terrain-method').value, dimension: $('terrain-dimension').value,
                                  seed: $('terrain-seed').value, size: $('terrain-size').value,
                                  'image-size': '720x405', samples: '1', session });
  const response = await fetch('/api/terrain?' + q);
  if (!isLatest()) return;
  if (!response.ok) {
    $('terrain-message').textContent = (await response.text()).trim();
    document.body.dataset.terrain = 'ready';
    return;
  }
  const answer = await response.json();
  if (!isLatest()) return;
  const measured = answer.measured, spectrum = answer.spectrum;
  $('terrain-measured').textContent = measured.error ? measured.error
    : `D = ${measured.dimension.toFixed(3)} (${measured.method}, r² = ${measured.rSquared.toFixed(4)})`;
  $('terrain-spectrum').textContent = spectrum.error ? '' : `power spectrum: D = ${spectrum.dimension.toFixed(3)}`;
  await showPicture($('terrain-heightmap'), 'terrain-message', '/api/terrain-heightmap.png?' + q, isLatest);
  if (!isLatest()) return;
  await showPicture($('terrain-view'), 'terrain-message', '/api/terrain.png?' + q, isLatest);
  if (isLatest()) document.body.dataset.terrain = 'ready';
}
for (const id of ['terrain-method', 'terrain-dimension', 'terrain-seed', 'terrain-size'])
  $(id).addEventListener('change', requestTerrain);

async function requestPlanet() {
  const request = ++latest.planet;
  const isLatest = () => request === latest.planet;
  document.body.dataset.planet = 'busy';
  const q = new URLSearchParams({ seed: $('planet-seed').value, dimension: $('planet-dimension').value,
                                  ocean: $('planet-ocean').value, clouds: $('planet-clouds').value,
                                  atmosphere: $('planet-atmosphere').checked ? '1' : '0',
                                  size: '360x360', subdivisions: '6', session });
  await showPicture($('planet'), 'planet-message', '/api/planet.png?' + q, isLatest);
  if (isLatest()) document.body.dataset.planet = 'ready';
}
for (const id of ['planet-seed', 'planet-dimension', 'planet-ocean', 'planet-clouds', 'planet-atmosphere'])
  $(id).addEventListener('change', requestPlanet);

$('generator-text').value = generatorText();
drawEditor();
kindChanged();
requestTerrain();
requestPlanet();
