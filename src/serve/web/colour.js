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

const cube = $('cube');
const context = cube.getContext('2d');
// An oblique view from above white: R to the right, G to the left, B up;
// the three faces through black are drawn behind the colour.
const unit = 140;
function project([r, g, b]) {
  return [cube.width / 2 + (r - g) * unit * 0.87, cube.height / 2 + unit * 0.2 + (r + g) * unit * 0.3 - b * unit];
}

function face(fixedAxis) {
  // The three faces through black, drawn as small patches of their colours.
  const steps = 12;
  for (let i = 0; i < steps; ++i)
    for (let j = 0; j < steps; ++j) {
      const corner = (u, v) => {
        const p = [0, 0, 0];
        const [a, b] = [0, 1, 2].filter((k) => k !== fixedAxis);
        p[a] = u / steps;
        p[b] = v / steps;
        return p;
      };
      const mid = corner(i + 0.5, j + 0.5).map((x) => Math.round(x * 255));
      context.fillStyle = `rgb(${mid[0]},${mid[1]},${mid[2]})`;
      context.beginPath();
      for (const [u, v] of [[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]]) context.lineTo(...project(corner(u, v)));
      context.closePath();
      context.fill();
      context.stroke();
    }
}

function drawCube(rgb, hex) {
  context.clearRect(0, 0, cube.width, cube.height);
  context.lineWidth = 0.5;
  for (const axis of [0, 1, 2]) {
    context.strokeStyle = 'rgba(0,0,0,0.15)';
    face(axis);
  }
  context.strokeStyle = '#888';
  context.lineWidth = 1;
  const corners = [0, 1, 2, 3, 4, 5, 6, 7].map((n) => [n & 1, (n >> 1) & 1, (n >> 2) & 1]);
  for (const a of corners)
    for (const b of corners)
      if (a.reduce((sum, x, k) => sum + Math.abs(x - b[k]), 0) === 1 && a < b) {
        context.beginPath();
        context.moveTo(...project(a));
        context.lineTo(...project(b));
        context.stroke();
      }
  const [r, g, b] = rgb.map((x) => Math.min(1, Math.max(0, x)));
  // The colour's distances along the axes, from black.
  context.strokeStyle = '#fff';
  context.setLineDash([4, 3]);
  context.beginPath();
  context.moveTo(...project([0, 0, 0]));
  context.lineTo(...project([r, 0, 0]));
  context.lineTo(...project([r, g, 0]));
  context.lineTo(...project([r, g, b]));
  context.stroke();
  context.setLineDash([]);
  const [x, y] = project([r, g, b]);
  context.fillStyle = hex;
  context.strokeStyle = '#fff';
  context.lineWidth = 2;
  context.beginPath();
  context.arc(x, y, 9, 0, 2 * Math.PI);
  context.fill();
  context.stroke();
  context.fillStyle = '#ddd';
  context.font = '13px system-ui, sans-serif';
  for (const [label, at] of [['black', [0, 0, 0]], ['red', [1, 0, 0]], ['green', [0, 1, 0]], ['blue', [0, 0, 1]],
                             ['white', [1, 1, 1]]]) {
    const [lx, ly] = project(at);
    context.fillText(label, lx + 6, ly - 6);
  }
}

convert('rgb:0.3,0.2,0.4');
