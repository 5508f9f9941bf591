// What the app's server says about each response: the content type of a file, and the
// security headers every response carries (see scripts/serve.mjs).
import crypto from 'node:crypto';

export const mimeTypes = {
  '.html': 'text/html; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.webmanifest': 'application/manifest+json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml; charset=utf-8',
  '.png': 'image/png',
  '.ico': 'image/x-icon',
  '.stl': 'model/stl',
  '.csv': 'text/csv; charset=utf-8',
  '.md': 'text/markdown; charset=utf-8',
  '.txt': 'text/plain; charset=utf-8',
};

// the cross-origin isolation a later worker needs for SharedArrayBuffer, no MIME sniffing,
// no referrer leaving the app
const baseHeaders = {
  'Cross-Origin-Opener-Policy': 'same-origin',
  'Cross-Origin-Embedder-Policy': 'require-corp',
  'Cross-Origin-Resource-Policy': 'same-origin',
  'X-Content-Type-Options': 'nosniff',
  'Referrer-Policy': 'no-referrer',
};

// Everything comes from the app's own origin. 'wasm-unsafe-eval' lets WebAssembly compile
// (the wasm module is built without eval: -sDYNAMIC_EXECUTION=0). Images may be data: or
// blob: URLs (canvas snapshots, export previews), and so may media (the video a user opens in
// the Measure panel is a blob: URL). Inline <script>/<style> blocks of a page
// are allowed by their hashes only (the import map, the demo page's script).
function contentSecurityPolicy(inlineScripts = [], inlineStyles = []) {
  const hashes = (blocks) =>
    blocks.map((b) => `'sha256-${crypto.createHash('sha256').update(b).digest('base64')}'`);
  return [
    "default-src 'self'",
    ["script-src 'self' 'wasm-unsafe-eval'", ...hashes(inlineScripts)].join(' '),
    ["style-src 'self'", ...hashes(inlineStyles)].join(' '),
    "img-src 'self' data: blob:",
    "media-src 'self' blob:",
    "connect-src 'self'",
    "worker-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
    "frame-ancestors 'none'",
  ].join('; ');
}

// the text of each inline <tag>...</tag> block (those without a src attribute)
function inlineBlocks(html, tag) {
  const blocks = [];
  const pattern = new RegExp(`<${tag}\\b([^>]*)>([\\s\\S]*?)</${tag}>`, 'gi');
  for (const [, attributes, body] of html.matchAll(pattern)) {
    if (!/\bsrc\s*=/i.test(attributes)) blocks.push(body);
  }
  return blocks;
}

/// Headers for any response; for an HTML page pass its text, so that its own inline blocks
/// (and nothing injected later) are allowed.
export function securityHeaders(html = '') {
  return {
    ...baseHeaders,
    'Content-Security-Policy': contentSecurityPolicy(
      inlineBlocks(html, 'script'),
      inlineBlocks(html, 'style'),
    ),
  };
}
