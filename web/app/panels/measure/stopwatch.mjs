// The flight log's stopwatch: one tap at release, one at landing. Times come from `now`
// (performance.now by default, in ms), read in the tap's own event handler.

/// { tap() -> null while running, or the time aloft in s at the landing tap; running; reset() }.
export function createStopwatch(now = () => performance.now()) {
  let released_ms = null;
  return {
    tap() {
      const at_ms = now();
      if (released_ms === null) {
        released_ms = at_ms;
        return null;
      }
      const aloft_s = (at_ms - released_ms) / 1000;
      released_ms = null;
      return aloft_s;
    },
    get running() {
      return released_ms !== null;
    },
    reset() {
      released_ms = null;
    },
  };
}
