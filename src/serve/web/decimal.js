// Deep-zoom coordinates as decimal strings, with arithmetic in BigInt fixed
// point scaled to the zoom, so that no view is limited by a double's 17
// digits or its exponent range (a zoom of 1e1086 is shown and changed from
// its string, never as a float that overflows).

const DECIMAL = /^([+-]?)(\d*)(?:\.(\d*))?(?:[eE]([+-]?\d+))?$/;

// "−1.25e-3" -> {digits: 125n (signed), exponent: -5}: value = digits * 10^exponent.
export function parseDecimal(text) {
  const match = DECIMAL.exec(String(text).trim());
  if (!match || (match[2] === '' && (match[3] === undefined || match[3] === ''))) return null;
  const fraction = match[3] || '';
  let digits = BigInt((match[2] || '0') + fraction);
  if (match[1] === '-') digits = -digits;
  return { digits, exponent: Number(match[4] || 0) - fraction.length };
}

// log10 of a positive decimal string, for any exponent.
export function log10Decimal(text) {
  const parsed = parseDecimal(text);
  if (!parsed || parsed.digits <= 0n) return NaN;
  const digits = parsed.digits.toString();
  const lead = Number('0.' + digits.slice(0, 17));
  return Math.log10(lead) + digits.length + parsed.exponent;
}

// A zoom for display: 1e1086, 3.2e15, 250.
export function formatZoom(text) {
  const log = log10Decimal(text);
  if (!Number.isFinite(log)) return String(text);
  if (log < 4) return String(Number(Math.pow(10, log).toPrecision(3)));
  let exponent = Math.floor(log);
  let mantissa = Math.pow(10, log - exponent);
  if (mantissa >= 9.995) {
    mantissa = 1;
    exponent += 1;
  }
  const shown = mantissa.toFixed(2).replace(/\.?0+$/, '');
  return `${shown}e${exponent}`;
}

// The zoom times `factor`, as a decimal string with 6 significant digits.
export function scaleZoom(text, factor) {
  const log = log10Decimal(text) + Math.log10(factor);
  let exponent = Math.floor(log);
  let mantissa = Math.pow(10, log - exponent);
  let rounded = mantissa.toPrecision(6);
  if (Number(rounded) >= 10) {
    exponent += 1;
    rounded = (mantissa / 10).toPrecision(6);
  }
  rounded = rounded.includes('.') ? rounded.replace(/0+$/, '').replace(/\.$/, '') : rounded;
  return exponent === 0 ? rounded : `${rounded}e${exponent}`;
}

// Digits after the point that a centre needs at this zoom: a pixel is about
// 10^-log10(zoom) / H, kept to 20 more digits.
export function digitsFor(zoomText) {
  return Math.max(20, Math.ceil(log10Decimal(zoomText)) + 20);
}

// A decimal string as an integer scaled by 10^places (rounded toward zero).
export function toFixedPoint(text, places) {
  const parsed = parseDecimal(text);
  if (!parsed) return null;
  const shift = parsed.exponent + places;
  if (shift >= 0) return parsed.digits * 10n ** BigInt(shift);
  return parsed.digits / 10n ** BigInt(-shift);
}

// The inverse: an integer scaled by 10^places as a decimal string without
// trailing zeros ("-0.75", "0", "1.0000000000000000000003").
export function fromFixedPoint(value, places) {
  const negative = value < 0n;
  let digits = (negative ? -value : value).toString().padStart(places + 1, '0');
  let whole = digits.slice(0, digits.length - places);
  let fraction = digits.slice(digits.length - places).replace(/0+$/, '');
  const text = fraction ? `${whole}.${fraction}` : whole;
  return negative && text !== '0' ? '-' + text : text;
}

// `text` + offset * 4 / zoom, at `places` digits after the point. offset is
// a share of the picture's height (pixels / H), a double of modest size; the
// zoom enters through its mantissa and exponent, so any depth works.
export function addScaled(text, offset, zoomText, places) {
  const log = log10Decimal(zoomText);
  const exponent = Math.floor(log);
  const mantissa = Math.pow(10, log - exponent);
  // offset * 4 / zoom = (offset * 4 / mantissa) * 10^-exponent
  const scaled = (offset * 4) / mantissa;
  const shift = places - exponent - 15;
  let delta = BigInt(Math.round(scaled * 1e15));
  delta = shift >= 0 ? delta * 10n ** BigInt(shift) : delta / 10n ** BigInt(-shift);
  return fromFixedPoint(toFixedPoint(text, places) + delta, places);
}
