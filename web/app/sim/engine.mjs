// Loads the simulator (the core compiled to WebAssembly) through its friendly API.

/// Resolves with the `bamboo` API, or throws an Error saying which module did not load (the
/// page leads with plain words, app.engineMissing, and shows this as the detail).
export async function loadEngine() {
  let api;
  let factory;
  try {
    [api, factory] = await Promise.all([
      import('../../lib/bamboo.mjs'),
      import('../../wasm/bamboo_wasm.mjs'),
    ]);
  } catch (err) {
    throw new Error(`the simulator's modules did not load: ${err.message}`, { cause: err });
  }
  return await api.createBamboo(factory.default);
}

/// The message of anything thrown by the core (an Error, a string or an Embind exception).
export function messageOf(err) {
  if (err instanceof Error) return err.message;
  if (typeof err === 'string') return err;
  return String(err?.message ?? err);
}
