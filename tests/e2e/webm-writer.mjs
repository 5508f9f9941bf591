// A minimal WebM writer for the browser tests, run inside the page: VP8 frames from WebCodecs'
// VideoEncoder, each at the time stamp it was given, in one cluster (so at most 32 s). It
// writes only what Chromium needs to play and seek a file: the EBML header, Info with the
// duration, one video track and the frames as SimpleBlocks.

/// In the page: encodes `frames` canvases drawn by draw(ctx, k), frame k at k * frame_ms, and
/// resolves with the webm bytes. Pass it to page.evaluate as a string-free function.
export async function encodeWebm({ width, height, frames, frame_ms, draw }) {
  const canvas = Object.assign(document.createElement('canvas'), { width, height });
  const ctx = canvas.getContext('2d');
  const chunks = [];
  const encoder = new VideoEncoder({
    output: (chunk) => chunks.push(chunk),
    error: (err) => {
      throw err;
    },
  });
  encoder.configure({ codec: 'vp8', width, height, bitrate: 2e6, framerate: 1000 / frame_ms });
  for (let k = 0; k < frames; k++) {
    draw(ctx, k);
    const frame = new VideoFrame(canvas, { timestamp: k * frame_ms * 1000, duration: frame_ms * 1000 });
    encoder.encode(frame, { keyFrame: k % 10 === 0 });
    frame.close();
  }
  await encoder.flush();
  encoder.close();

  // EBML: an element is its id, its size as an 8-byte number and its body
  const bytes = (...parts) => {
    const out = new Uint8Array(parts.reduce((n, p) => n + p.length, 0));
    let at = 0;
    for (const p of parts) {
      out.set(p, at);
      at += p.length;
    }
    return out;
  };
  const id = (hex) => Uint8Array.from(hex.match(/../g), (h) => parseInt(h, 16));
  const size = (n) => {
    const s = new Uint8Array(8);
    s[0] = 1;
    for (let i = 7, v = n; i > 0; i--, v = Math.floor(v / 256)) s[i] = v % 256;
    return s;
  };
  const element = (hex, ...body) => {
    const b = bytes(...body);
    return bytes(id(hex), size(b.length), b);
  };
  const uint = (hex, v) => {
    const b = new Uint8Array(4);
    new DataView(b.buffer).setUint32(0, v);
    return element(hex, b);
  };
  const text = (hex, s) => element(hex, new TextEncoder().encode(s));
  const float = (hex, v) => {
    const b = new Uint8Array(8);
    new DataView(b.buffer).setFloat64(0, v);
    return element(hex, b);
  };
  const block = (chunk) => {
    const head = new Uint8Array(4);
    head[0] = 0x81; // track 1
    new DataView(head.buffer).setInt16(1, Math.round(chunk.timestamp / 1000));
    head[3] = chunk.type === 'key' ? 0x80 : 0;
    const data = new Uint8Array(chunk.byteLength);
    chunk.copyTo(data);
    return element('A3', head, data);
  };
  return bytes(
    element(
      '1A45DFA3',
      uint('4286', 1),
      uint('42F7', 1),
      uint('42F2', 4),
      uint('42F3', 8),
      text('4282', 'webm'),
      uint('4287', 2),
      uint('4285', 2),
    ),
    element(
      '18538067',
      element(
        '1549A966',
        uint('2AD7B1', 1e6),
        text('4D80', 'bamboo test'),
        text('5741', 'bamboo test'),
        float('4489', frames * frame_ms),
      ),
      element(
        '1654AE6B',
        element(
          'AE',
          uint('D7', 1),
          uint('73C5', 1),
          uint('83', 1),
          text('86', 'V_VP8'),
          element('E0', uint('B0', width), uint('BA', height)),
        ),
      ),
      element('1F43B675', uint('E7', 0), ...chunks.map(block)),
    ),
  );
}
