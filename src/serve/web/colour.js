// The colour page: RGB, CMY, CMYK, HSV, HSL, hex and wavelength fields kept
// in sync through /api/colour, which answers with glint's own conversions
// (`glint color VALUE --all`), so every number shown is the library's. The
// row being typed in keeps its text; the others, the swatch and the RGB cube
// follow the answer.

const $ = (id) => document.getElementById(id);
const rows = [...document.querySelectorAll('tr[data-space]')];
const inputs = (row) => [...row.querySelectorAll('input:not([type=range])')];
let timer = null, latest = 0, editing = null;

// The value a row's fields spell, in `glint color`'s notation.
function valueOf(row) {
  const space = row.dataset.space;
  const fields = inputs(row).map((input) => input.value.trim());
  if (space === 'hex') return 'hex:' + (fields[0].startsWith('#') ? fields[0] : '#' + fields[0]);
  return `${space}:${fields.join(',')}`;
}

function fill(answer) {
  for (const row of rows) {
    if (row === editing) continue;
    const space = row.dataset.space, fields = inputs(row);
    if (space === 'wavelength') {
      fields[0].value = answer.wavelength ? String(answer.wavelength.nm) : '';
      fields[0].placeholder = 'none';
      if (answer.wavelength) $('wavelength-range').value = String(answer.wavelength.nm);
      continue;
    }
    // The library's own text, "cmyk:0.1,0.2,0,0.6", split into the fields.
    const numbers = answer.spaces[space].text.slice(space.length + 1).split(',');
    fields.forEach((input, i) => (input.value = numbers[i]));
  }
  const hex = answer.spaces.hex.text.slice(4);
  $('swatch').style.background = hex;
  $('hex-shown').textContent = Object.values(answer.spaces).map((s) => s.text).join('  ');
  $('band').textContent = answer.wavelength
    ? `${answer.wavelength.nm} nm${answer.wavelength.band ? ', ' + answer.wavelength.band : ''}`
    : 'none (a grey, or a purple, which no single wavelength shows)';
  $('notes').textContent = answer.notes.join('; ');
  drawCube(answer.spaces.rgb.components, hex);
}

async function convert(value) {
  const ticket = ++latest;
  document.body.dataset.state = 'busy';
  const response = await fetch('/api/colour?' + new URLSearchParams({ value }));
  if (ticket !== latest) return;  // a newer edit has its own request
  if (response.ok) {
    fill(await response.json());
    $('message').textContent = '';
  } else {
    $('message').textContent = (await response.text()).trim();
  }
  document.body.dataset.state = 'ready';
  document.body.dataset.answers = String(Number(document.body.dataset.answers || 0) + 1);
}

for (const row of rows)
  for (const input of inputs(row))
    input.addEventListener('input', () => {
      editing = row;
      clearTimeout(timer);
      document.body.dataset.state = 'busy';
      timer = setTimeout(() => convert(valueOf(row)), 120);
    });
$('wavelength-range').addEventListener('input', () => {
  const row = $('wavelength-range').closest('tr');
  inputs(row)[0].value = $('wavelength-range').value;
  editing = row;
  clearTimeout(timer);
  document.body.dataset.state = 'busy';
  timer = setTimeout(() => convert(valueOf(row)), 120);
});

// ---- The RGB cube ---------------------------------------------------------

// The unit cube of R, G and B (blue up), turned by a drag: yaw about the
// blue axis, pitch tilting it towards the viewer, drawn in parallel
// projection. Its three faces through black (patches of their colours,
// farthest first), its edges, the R, G and B axes from black, and the
// colour: a ring at its point and its dashed path along the axes.
const cube = $('cube');
const context = cube.getContext('2d');
const unit = 175;
const view = { yaw: Math.PI / 4, pitch: Math.PI / 6 };
let shown = null;  // the colour drawn: [rgb, hex]

// Screen x, y and the depth towards the viewer of a point of the cube.
function project([r, g, b]) {
  const [x, y, z] = [r - 0.5, g - 0.5, b - 0.5];
  const across = x * Math.cos(view.yaw) - y * Math.sin(view.yaw);
  const towards = x * Math.sin(view.yaw) + y * Math.cos(view.yaw);
  const up = z * Math.cos(view.pitch) - towards * Math.sin(view.pitch);
  const depth = z * Math.sin(view.pitch) + towards * Math.cos(view.pitch);
  return [cube.width / 2 + across * unit, cube.height / 2 - up * unit, depth];
}
const at = (point) => project(point).slice(0, 2);

function facePatches() {
  // The three faces through black, as small patches of their colours.
  const steps = 12, patches = [];
  for (const fixedAxis of [0, 1, 2]) {
    const [a, b] = [0, 1, 2].filter((k) => k !== fixedAxis);
    const corner = (u, v) => {
      const p = [0, 0, 0];
      p[a] = u / steps;
      p[b] = v / steps;
      return p;
    };
    for (let i = 0; i < steps; ++i)
      for (let j = 0; j < steps; ++j)
        patches.push({
          colour: corner(i + 0.5, j + 0.5).map((x) => Math.round(x * 255)),
          depth: project(corner(i + 0.5, j + 0.5))[2],
          outline: [[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]].map(([u, v]) => at(corner(u, v))),
        });
  }
  return patches.sort((p, q) => p.depth - q.depth);
}

function drawCube(rgb, hex) {
  shown = [rgb, hex];
  context.clearRect(0, 0, cube.width, cube.height);
  context.lineWidth = 0.5;
  context.strokeStyle = 'rgba(0,0,0,0.15)';
  for (const patch of facePatches()) {
    context.fillStyle = `rgb(${patch.colour[0]},${patch.colour[1]},${patch.colour[2]})`;
    context.beginPath();
    for (const point of patch.outline) context.lineTo(...point);
    context.closePath();
    context.fill();
    context.stroke();
  }
  context.strokeStyle = '#888';
  context.lineWidth = 1;
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((n) => [n & 1, (n >> 1) & 1, (n >> 2) & 1]);
  for (const a of corners)
    for (const b of corners)
      if (a.reduce((sum, x, k) => sum + Math.abs(x - b[k]), 0) === 1 && a < b) {
        context.beginPath();
        context.moveTo(...at(a));
        context.lineTo(...at(b));
        context.stroke();
      }
  // The axes from black, a little past the cube, in their colours.
  context.lineWidth = 2;
  for (const [axis, colour, label] of [[0, '#f44', 'R'], [1, '#4d4', 'G'], [2, '#48f', 'B']]) {
    const end = [0, 0, 0];
    end[axis] = 1.15;
    context.strokeStyle = colour;
    context.beginPath();
    context.moveTo(...at([0, 0, 0]));
    context.lineTo(...at(end));
    context.stroke();
    context.fillStyle = colour;
    context.font = 'bold 13px system-ui, sans-serif';
    const [lx, ly] = at(end);
    context.fillText(label, lx + 4, ly - 4);
  }
  const [r, g, b] = rgb.map((x) => Math.min(1, Math.max(0, x)));
  // The colour's distances along the axes, from black.
  context.strokeStyle = '#fff';
  context.lineWidth = 1;
  context.setLineDash([4, 3]);
  context.beginPath();
  context.moveTo(...at([0, 0, 0]));
  context.lineTo(...at([r, 0, 0]));
  context.lineTo(...at([r, g, 0]));
  context.lineTo(...at([r, g, b]));
  context.stroke();
  context.setLineDash([]);
  const [x, y] = at([r, g, b]);
  context.fillStyle = hex;
  context.strokeStyle = '#fff';
  context.lineWidth = 2;
  context.beginPath();
  context.arc(x, y, 9, 0, 2 * Math.PI);
  context.fill();
  context.stroke();
  context.fillStyle = '#ddd';
  context.font = '13px system-ui, sans-serif';
  for (const [label, point] of [['black', [0, 0, 0]], ['white', [1, 1, 1]]]) {
    const [lx, ly] = at(point);
    context.fillText(label, lx + 6, ly - 6);
  }
  cube.dataset.yaw = view.yaw.toFixed(4);
  cube.dataset.pitch = view.pitch.toFixed(4);
}

// A drag turns the cube: across about the blue axis, up and down tilting it.
let dragging = null;
cube.addEventListener('pointerdown', (event) => {
  dragging = { x: event.clientX, y: event.clientY };
  cube.setPointerCapture(event.pointerId);
});
cube.addEventListener('pointermove', (event) => {
  if (!dragging || !shown) return;
  view.yaw -= (event.clientX - dragging.x) * 0.01;
  view.pitch = Math.max(-Math.PI / 2, Math.min(Math.PI / 2, view.pitch + (event.clientY - dragging.y) * 0.01));
  dragging = { x: event.clientX, y: event.clientY };
  drawCube(...shown);
});
for (const end of ['pointerup', 'pointercancel']) cube.addEventListener(end, () => (dragging = null));

convert('rgb:0.3,0.2,0.4');
