// What the simulator predicts for each logged flight: the time aloft and the peak height
// from the logged launch height, under the standard air model and, once Calibrate has
// learned one, the learned model. Each model runs in its own session over the app's wasm
// module, so the flight graph's session is never switched underneath it.

/// bamboo: the app's session. Returns { predict(entry) -> {standard, learned|null}, setLearned(aero|null) }.
export function createPredictions(bamboo) {
  const Session = bamboo.constructor;
  const standard = new Session(bamboo.module);
  let learned = null;
  const cache = new Map(); // entry id + model -> prediction

  function fly(session, kind, entry) {
    const key = `${kind}|${entry.id}|${entry.launch_height_m}`;
    if (!cache.has(key)) {
      try {
        const r = session.simulate(entry.design, { height_m: entry.launch_height_m });
        cache.set(key, { time_aloft_s: r.flight_time_s, peak_height_m: r.max_height_m });
      } catch (err) {
        cache.set(key, { problem: err.message });
      }
    }
    return cache.get(key);
  }

  return {
    predict(entry) {
      return {
        standard: fly(standard, 'standard', entry),
        learned: learned && fly(learned, 'learned', entry),
      };
    },
    /// Uses a learned *.aero.json text for the "learned" predictions (null: none).
    setLearned(aero) {
      for (const key of [...cache.keys()]) if (key.startsWith('learned|')) cache.delete(key);
      learned?.dispose();
      learned = null;
      if (aero) {
        learned = new Session(bamboo.module);
        learned.setAero(aero);
      }
    },
  };
}
