// Prepended to the ES6 module (--extern-pre-js). Emscripten 3.1.6's Node branch calls
// `require` and reads `__dirname`, which an ES module lacks; give it both under Node only.
// In browsers and workers `process` is absent and these stay undefined, as they were.
var require =
  typeof process === 'object' && typeof process.getBuiltinModule === 'function'
    ? process.getBuiltinModule
    : undefined;
var __dirname = require ? require('path').dirname(require('url').fileURLToPath(import.meta.url)) : undefined;
