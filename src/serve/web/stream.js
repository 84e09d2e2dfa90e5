// Reads a picture stream (/api/mandelbrot.stream): records of one type byte,
// a 4-byte big-endian length and the payload, handed to `onRecord` as they
// arrive. A refusal (HTTP 400 and the like) throws an Error whose message is
// the server's one line.

export async function readStream(url, signal, onRecord) {
  const response = await fetch(url, { signal });
  if (!response.ok) throw new Error((await response.text()).trim());
  const reader = response.body.getReader();
  let buffer = new Uint8Array(0);
  for (;;) {
    const { value, done } = await reader.read();
    if (done) return;
    const joined = new Uint8Array(buffer.length + value.length);
    joined.set(buffer);
    joined.set(value, buffer.length);
    buffer = joined;
    while (buffer.length >= 5) {
      const length = ((buffer[1] << 24) >>> 0) + (buffer[2] << 16) + (buffer[3] << 8) + buffer[4];
      if (buffer.length < 5 + length) break;
      const type = String.fromCharCode(buffer[0]);
      onRecord(type, buffer.slice(5, 5 + length));
      buffer = buffer.slice(5 + length);
    }
  }
}

export function text(bytes) {
  return new TextDecoder().decode(bytes);
}
