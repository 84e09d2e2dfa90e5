// The Mandelbrot and Julia explorer: the view lives in decimal strings (any
// depth), each change asks the server for a stream (a coarse preview, the
// full picture's tiles as they finish, then the full picture) and cancels
// the one before; the picture drawn last is the server's PNG pixel for
// pixel, the one `glint mandelbrot` writes for the same options.

import { addScaled, digitsFor, formatZoom, log10Decimal, scaleZoom } from './decimal.js';
import { readStream, text } from './stream.js';

const $ = (id) => document.getElementById(id);
const canvas = $('picture');
const context = canvas.getContext('2d', { willReadFrequently: true });
const session = Math.random().toString(36).slice(2, 12);

const DEFAULT_VIEWS = { mandelbrot: { re: '-0.75', im: '0', zoom: '1' }, julia: { re: '0', im: '0', zoom: '1' } };
const state = {
  set: 'mandelbrot',
  ...DEFAULT_VIEWS.mandelbrot,
  c: '-0.8,0.156',
  iterations: '',  // '' = automatic from the zoom
  palette: 'fire',
  coloring: '',    // '' = the command's default colouring
  distance: false,
  cycle: '',
  mandelbrotView: null,  // the Mandelbrot view to return to from a Julia set
};

// Iterations for a view: 256 for the whole set (the command's default),
// growing with the depth as deep-zoom renderers grow them.
export function autoIterations(zoom) {
  const depth = Math.max(0, log10Decimal(zoom));
  return Math.min(10000000, Math.round(256 * Math.pow(1 + depth / 2, 1.25)));
}

function iterations() {
  return state.iterations !== '' ? state.iterations : String(autoIterations(state.zoom));
}

// The picture's parameters, named as the command's options.
function pictureQuery(width, height) {
  const q = new URLSearchParams();
  if (state.set === 'julia') q.set('c', state.c);
  q.set('re', state.re);
  q.set('im', state.im);
  q.set('zoom', state.zoom);
  q.set('iterations', iterations());
  q.set('size', `${width}x${height}`);
  q.set('palette', state.palette);
  if (state.coloring === 'bands') q.set('bands', '1');
  if (state.coloring === 'smooth') q.set('smooth', '1');
  if (state.coloring === 'equalize') q.set('equalize', '1');
  if (state.distance) q.set('distance', '1');
  if (state.cycle !== '') q.set('cycle', state.cycle);
  return q;
}

// The page's address: the view and the controls, for sharing.
function writeAddress() {
  const q = new URLSearchParams();
  q.set('set', state.set);
  for (const key of ['re', 'im', 'zoom']) q.set(key, state[key]);
  if (state.set === 'julia') q.set('c', state.c);
  if (state.iterations !== '') q.set('iterations', state.iterations);
  if (state.palette !== 'fire') q.set('palette', state.palette);
  if (state.coloring) q.set('coloring', state.coloring);
  if (state.distance) q.set('distance', '1');
  if (state.cycle !== '') q.set('cycle', state.cycle);
  history.replaceState(null, '', '?' + q.toString());
}

function readAddress() {
  const q = new URLSearchParams(location.search);
  if (q.get('set') === 'julia') state.set = 'julia';
  Object.assign(state, DEFAULT_VIEWS[state.set]);
  for (const key of ['re', 'im', 'zoom', 'c', 'iterations', 'palette', 'coloring', 'cycle'])
    if (q.has(key)) state[key] = q.get(key);
  state.distance = q.get('distance') === '1';
}

function showControls() {
  $('set').value = state.set;
  $('c-field').hidden = state.set !== 'julia';
  $('c').value = state.c;
  $('iterations').value = state.iterations;
  $('palette').value = state.palette;
  $('coloring').value = state.coloring;
  $('distance').checked = state.distance;
  $('cycle').value = state.cycle;
  $('zoom-shown').textContent = formatZoom(state.zoom);
  $('re-shown').textContent = state.re;
  $('im-shown').textContent = state.im;
  $('iterations-shown').textContent = iterations() + (state.iterations === '' ? ' (auto)' : '');
}

function showMessage(message) {
  $('message').textContent = message;
}

// What is on the canvas: a bitmap and the transform that maps it to the
// current view while the next picture is on its way.
let shown = null;  // {bitmap, scale, x, y}

function drawShown() {
  if (!shown) return;
  context.setTransform(1, 0, 0, 1, 0, 0);
  context.fillStyle = '#000';
  context.fillRect(0, 0, canvas.width, canvas.height);
  context.imageSmoothingEnabled = false;
  context.setTransform(shown.scale, 0, 0, shown.scale, shown.x, shown.y);
  context.drawImage(shown.bitmap, 0, 0, canvas.width, canvas.height);
  context.setTransform(1, 0, 0, 1, 0, 0);
}

// Tiles come faster than frames: the canvas is redrawn once a frame for them.
let redrawPending = false;
function redrawSoon() {
  if (redrawPending) return;
  redrawPending = true;
  requestAnimationFrame(() => {
    redrawPending = false;
    drawShown();
  });
}

async function decode(bytes) {
  return createImageBitmap(new Blob([bytes], { type: 'image/png' }),
                           { colorSpaceConversion: 'none', premultiplyAlpha: 'none' });
}

let generation = 0;
let controller = null;

// The last stream's milestones in milliseconds after the view changed, each
// once drawn (performance.now()): preview, firstTile, picture; the tiles
// drawn before the picture; when the picture's record had arrived
// (pictureArrived: the rest is its decoding), and the same for the preview
// (previewArrived); and the server's own phases, in ms from its handler's
// start (server: the stats record's). Read by the browser test and
// bench/serve.
const noTimings = { preview: null, firstTile: null, picture: null, pictureArrived: null, previewArrived: null, tiles: 0,
                    server: null };
const timings = { ...noTimings };

// A canvas the picture in progress is put together in: the preview scaled
// up, each tile drawn over it as it comes. Made when the first tile comes:
// the preview itself is drawn straight onto the page's canvas (one scaled
// copy, not two: each costs several ms in a software-drawn page).
function compositeOf(bitmap) {
  const composite = document.createElement('canvas');
  composite.width = canvas.width;
  composite.height = canvas.height;
  const c = composite.getContext('2d');
  c.imageSmoothingEnabled = false;
  c.drawImage(bitmap, 0, 0, canvas.width, canvas.height);
  return composite;
}

function render() {
  showControls();
  writeAddress();
  controller?.abort();
  controller = new AbortController();
  const mine = ++generation;
  const query = pictureQuery(canvas.width, canvas.height);
  query.set('session', session);
  document.body.dataset.state = 'rendering';
  $('progress-bar').style.width = '0';
  const started = performance.now();
  Object.assign(timings, noTimings);
  // Pictures are decoded and drawn in the order they came.
  let drawn = Promise.resolve();
  let preview = null;
  let composite = null;
  const onRecord = (type, payload) => {
    if (mine !== generation) return;
    if (type === 'p') {
      const [done, total] = text(payload).split(' ').map(Number);
      $('progress-bar').style.width = `${(100 * done) / Math.max(1, total)}%`;
    } else if (type === 's') {
      const stats = JSON.parse(text(payload));
      $('stats').textContent = `${stats.method}, ${stats.seconds.toFixed(2)} s`;
      timings.server = stats.phases ?? null;
    } else if (type === 'e') {
      showMessage(text(payload));
      document.body.dataset.state = 'error';
    } else if (type === 'T') {
      // x, y, width, height (big-endian 32 bits each), then the tile's PNG.
      const place = new DataView(payload.buffer, payload.byteOffset, 16);
      const x = place.getUint32(0), y = place.getUint32(4);
      const png = payload.subarray(16);
      drawn = drawn.then(() => decode(png)).then((bitmap) => {
        if (mine !== generation || !preview) return;
        if (!composite) {
          composite = compositeOf(preview);
          if (shown?.bitmap === preview) shown.bitmap = composite;
        }
        composite.getContext('2d').drawImage(bitmap, x, y);
        timings.tiles += 1;
        timings.firstTile ??= performance.now() - started;
        if (shown?.bitmap === composite) redrawSoon();
      });
    } else if (type === 'P' || type === 'F') {
      if (type === 'F') timings.pictureArrived = performance.now() - started;
      if (type === 'P') timings.previewArrived = performance.now() - started;
      drawn = drawn.then(() => decode(payload)).then((bitmap) => {
        if (mine !== generation) return;
        if (type === 'P') {
          preview = bitmap;
          shown = { bitmap, scale: 1, x: 0, y: 0 };
          drawShown();
          timings.preview = performance.now() - started;
          return;
        }
        shown = { bitmap, scale: 1, x: 0, y: 0 };
        drawShown();
        timings.picture = performance.now() - started;
        showMessage('');
        $('progress-bar').style.width = '0';
        canvas.dataset.query = pictureQuery(canvas.width, canvas.height).toString();
        canvas.dataset.tiles = String(timings.tiles);
        canvas.dataset.pictures = String(Number(canvas.dataset.pictures || 0) + 1);
        document.body.dataset.state = 'ready';
      });
    }
  };
  readStream(`/api/${state.set}.stream?${query}`, controller.signal, onRecord)
    .then(() => drawn)
    .catch((error) => {
      if (error.name === 'AbortError' || mine !== generation) return;
      showMessage(error.message);
      document.body.dataset.state = 'error';
    });
}

// View changes, in the picture's pixels (x right, y down from the top left).
function zoomAt(px, py, factor) {
  const h = canvas.height;
  const ox = (px - canvas.width / 2) / h, oy = (h / 2 - py) / h;
  const places = digitsFor(scaleZoom(state.zoom, factor));
  state.re = addScaled(state.re, ox * (1 - 1 / factor), state.zoom, places);
  state.im = addScaled(state.im, oy * (1 - 1 / factor), state.zoom, places);
  state.zoom = scaleZoom(state.zoom, factor);
  if (shown) {
    shown.x = px + (shown.x - px) * factor;
    shown.y = py + (shown.y - py) * factor;
    shown.scale *= factor;
    drawShown();
  }
  render();
}

function pan(dx, dy) {
  const h = canvas.height, places = digitsFor(state.zoom);
  state.re = addScaled(state.re, -dx / h, state.zoom, places);
  state.im = addScaled(state.im, dy / h, state.zoom, places);
  render();
}

function boxZoom(x0, y0, x1, y1) {
  const w = Math.abs(x1 - x0), h = Math.abs(y1 - y0);
  if (w < 4 || h < 4) return;
  const cx = (x0 + x1) / 2, cy = (y0 + y1) / 2;
  const factor = Math.min(canvas.width / w, canvas.height / h);
  const places = digitsFor(scaleZoom(state.zoom, factor));
  state.re = addScaled(state.re, (cx - canvas.width / 2) / canvas.height, state.zoom, places);
  state.im = addScaled(state.im, (canvas.height / 2 - cy) / canvas.height, state.zoom, places);
  state.zoom = scaleZoom(state.zoom, factor);
  render();
}

// The point under the cursor as "RE,IM" (doubles: a Julia set's c is one).
function pointAt(px, py) {
  const h = canvas.height, places = digitsFor(state.zoom);
  const re = addScaled(state.re, (px - canvas.width / 2) / h, state.zoom, places);
  const im = addScaled(state.im, (h / 2 - py) / h, state.zoom, places);
  return `${Number(re)},${Number(im)}`;
}

function showJulia(c) {
  state.mandelbrotView = { re: state.re, im: state.im, zoom: state.zoom, iterations: state.iterations };
  state.set = 'julia';
  state.c = c;
  Object.assign(state, DEFAULT_VIEWS.julia);
  state.iterations = '';
  shown = null;
  render();
}

function showMandelbrot() {
  if (state.set === 'mandelbrot') return;
  state.set = 'mandelbrot';
  Object.assign(state, state.mandelbrotView || { ...DEFAULT_VIEWS.mandelbrot, iterations: '' });
  shown = null;
  render();
}

// The live Julia preview: one request at a time, the latest point next.
let previewBusy = false, previewNext = null;
async function previewJulia(c) {
  $('julia-c').textContent = 'c = ' + c;
  if (previewBusy) {
    previewNext = c;
    return;
  }
  previewBusy = true;
  const q = new URLSearchParams({ c, size: '192x192', iterations: '256', palette: state.palette,
                                  session: session + '-julia' });
  try {
    const response = await fetch('/api/julia.png?' + q);
    if (response.ok) {
      const bitmap = await decode(new Uint8Array(await response.arrayBuffer()));
      $('julia-preview').getContext('2d').drawImage(bitmap, 0, 0);
    }
  } catch (error) {
    // A preview that fails is replaced by the next one.
  }
  previewBusy = false;
  if (previewNext !== null) {
    const next = previewNext;
    previewNext = null;
    previewJulia(next);
  }
}

function canvasPoint(event) {
  const rect = canvas.getBoundingClientRect();
  return [((event.clientX - rect.left) * canvas.width) / rect.width,
          ((event.clientY - rect.top) * canvas.height) / rect.height];
}

let cursor = null, drag = null;

function wireMouse() {
  canvas.addEventListener('wheel', (event) => {
    event.preventDefault();
    const [x, y] = canvasPoint(event);
    canvas.dataset.cursor = `${x},${y}`;
    zoomAt(x, y, Math.min(4, Math.max(0.25, Math.pow(2, -event.deltaY / 100))));
  }, { passive: false });
  canvas.addEventListener('contextmenu', (event) => event.preventDefault());
  canvas.addEventListener('pointerdown', (event) => {
    const [x, y] = canvasPoint(event);
    canvas.dataset.cursor = `${x},${y}`;
    drag = { x, y, lastX: x, lastY: y, box: event.shiftKey, button: event.button, alt: event.altKey, moved: false };
    canvas.setPointerCapture(event.pointerId);
  });
  canvas.addEventListener('pointermove', (event) => {
    const [x, y] = canvasPoint(event);
    cursor = [x, y];
    canvas.dataset.cursor = `${x},${y}`;
    if (state.set === 'mandelbrot' && !drag) previewJulia(pointAt(x, y));
    if (!drag) return;
    if (Math.hypot(x - drag.x, y - drag.y) > 3) drag.moved = true;
    if (drag.box) {
      const box = $('box');
      box.hidden = false;
      Object.assign(box.style, { left: `${Math.min(x, drag.x)}px`, top: `${Math.min(y, drag.y)}px`,
                                 width: `${Math.abs(x - drag.x)}px`, height: `${Math.abs(y - drag.y)}px` });
    } else if (drag.moved && shown) {
      shown.x += x - drag.lastX;
      shown.y += y - drag.lastY;
      drawShown();
    }
    drag.lastX = x;
    drag.lastY = y;
  });
  canvas.addEventListener('pointerup', (event) => {
    if (!drag) return;
    const [x, y] = canvasPoint(event);
    canvas.dataset.cursor = `${x},${y}`;
    const start = drag;
    drag = null;
    $('box').hidden = true;
    if (start.box) return boxZoom(start.x, start.y, x, y);
    if (start.moved) return pan(x - start.x, y - start.y);
    zoomAt(x, y, start.button === 2 || start.alt ? 0.5 : 2);
  });
}

function wireKeys() {
  document.addEventListener('keydown', (event) => {
    if (event.target instanceof HTMLInputElement || event.target instanceof HTMLSelectElement) return;
    const w = canvas.width, h = canvas.height, step = h / 8;
    const actions = {
      '+': () => zoomAt(w / 2, h / 2, 2),
      '=': () => zoomAt(w / 2, h / 2, 2),
      '-': () => zoomAt(w / 2, h / 2, 0.5),
      ArrowLeft: () => pan(step, 0),
      ArrowRight: () => pan(-step, 0),
      ArrowUp: () => pan(0, step),
      ArrowDown: () => pan(0, -step),
      r: () => reset(),
      j: () => state.set === 'mandelbrot' && showJulia(cursor ? pointAt(...cursor) : pointAt(w / 2, h / 2)),
      m: () => showMandelbrot(),
      s: () => saveLocation(),
      d: () => downloadPng(),
    };
    const action = actions[event.key];
    if (action) {
      event.preventDefault();
      action();
    }
  });
}

function reset() {
  Object.assign(state, DEFAULT_VIEWS[state.set]);
  state.iterations = '';
  shown = null;
  render();
}

function download(blob, name) {
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = name;
  link.click();
  setTimeout(() => URL.revokeObjectURL(link.href), 10000);
}

async function fetchOrShow(url, options) {
  const response = await fetch(url, options);
  if (!response.ok) {
    showMessage((await response.text()).trim());
    return null;
  }
  return response;
}

async function saveLocation() {
  const q = new URLSearchParams({ re: state.re, im: state.im, zoom: state.zoom, iterations: iterations() });
  const response = await fetchOrShow('/api/location?' + q);
  if (response) download(await response.blob(), 'location.txt');
}

async function downloadPng() {
  const size = $('download-size').value.trim();
  const q = pictureQuery(canvas.width, canvas.height);
  if (size) q.set('size', size);
  const response = await fetchOrShow(`/api/${state.set}.png?${q}`);
  if (response) download(await response.blob(), `${state.set}.png`);
}

function applyLocation(location) {
  state.set = 'mandelbrot';
  state.re = location.re;
  state.im = location.im;
  state.zoom = location.zoom;
  state.iterations = String(location.iterations);
  shown = null;
  render();
}

async function loadLocationText(body) {
  const response = await fetchOrShow('/api/location', { method: 'POST', body });
  if (response) applyLocation(await response.json());
}

function wireControls() {
  const onChange = (id, apply) => $(id).addEventListener('change', () => {
    apply($(id));
    render();
  });
  onChange('set', (e) => (e.value === 'julia' ? showJulia(state.c) : showMandelbrot()));
  onChange('c', (e) => (state.c = e.value.trim()));
  onChange('iterations', (e) => (state.iterations = e.value.trim()));
  onChange('palette', (e) => (state.palette = e.value));
  onChange('coloring', (e) => (state.coloring = e.value));
  onChange('distance', (e) => (state.distance = e.checked));
  onChange('cycle', (e) => (state.cycle = e.value.trim()));
  $('reset').addEventListener('click', reset);
  $('julia-here').addEventListener('click', () => {
    if (state.set === 'mandelbrot') showJulia(pointAt(canvas.width / 2, canvas.height / 2));
  });
  $('save-location').addEventListener('click', saveLocation);
  $('download').addEventListener('click', downloadPng);
  $('location-file').addEventListener('change', async (event) => {
    const file = event.target.files[0];
    if (file) loadLocationText(await file.text());
  });
  $('root-files').addEventListener('change', async (event) => {
    if (!event.target.value) return;
    const response = await fetchOrShow('/api/file?' + new URLSearchParams({ path: event.target.value }));
    if (response) applyLocation(await response.json());
  });
}

// The root's location files for the "Open from the root" list, asked for
// after the first picture's stream so that it never waits behind them.
function listRootFiles() {
  fetch('/api/files').then((r) => r.json()).then((names) => {
    for (const name of names) $('root-files').add(new Option(name, name));
  }).catch(() => {});
}

function fitCanvas() {
  const width = Math.max(320, Math.min(1280, window.innerWidth - 360));
  const height = Math.max(240, Math.min(960, window.innerHeight - 90));
  canvas.width = Math.floor(width);
  canvas.height = Math.floor(height);
}

readAddress();
fitCanvas();
wireMouse();
wireKeys();
wireControls();
render();
listRootFiles();
window.glintExplorer = { state, timings, pictureQuery, zoomAt, pan, boxZoom, showJulia, loadLocationText };
