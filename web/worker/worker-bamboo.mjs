// The simulator inside a module worker: loaded on the first message, once per worker.

/// A function that resolves with the Bamboo API (web/lib/bamboo.mjs over the wasm module),
/// loading it on its first call; a load that failed is tried again on the next call, and its
/// error names `what` ("the optimiser could not load the simulator: ...").
export function bambooLoader(what) {
  let loading = null;
  return () =>
    (loading ??= Promise.all([import('../lib/bamboo.mjs'), import('../wasm/bamboo_wasm.mjs')])
      .then(([{ createBamboo }, { default: factory }]) => createBamboo(factory))
      .catch((err) => {
        loading = null;
        throw new Error(`${what} could not load the simulator: ${err.message}`);
      }));
}
