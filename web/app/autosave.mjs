// Keeps the current design in localStorage so a reload or a crash loses nothing.
// A saved design that no longer opens is moved aside (never deleted) so it can be downloaded.
const kKey = 'bamboo-copter.autosave.v1';
const kBrokenKey = 'bamboo-copter.autosave.broken';

export function saveDesign(design) {
  try {
    localStorage.setItem(kKey, JSON.stringify(design));
    return true;
  } catch {
    return false;  // private mode or full storage: the app still works, only without autosave
  }
}

/// The saved design text, or null.
export function loadSavedText() {
  try {
    return localStorage.getItem(kKey);
  } catch {
    return null;
  }
}

/// Moves a saved text that does not open aside, so the next autosave cannot overwrite it.
export function setAsideBroken(text) {
  try {
    localStorage.setItem(kBrokenKey, text);
    localStorage.removeItem(kKey);
  } catch {
    // nothing more we can do; the caller still offers the text for download
  }
}

export function loadBrokenText() {
  try {
    return localStorage.getItem(kBrokenKey);
  } catch {
    return null;
  }
}

// The learned air model the session uses (the Calibrate panel), so a reload keeps flying
// with it; forgotten when the user goes back to the standard model.
const kAeroKey = 'bamboo-copter.learned-aero.v1';

export function saveLearnedAero(text) {
  try {
    localStorage.setItem(kAeroKey, text);
  } catch {
    // private mode or full storage: the model is still used, only not kept
  }
}

/// The saved *.aero.json text, or null.
export function loadLearnedAero() {
  try {
    return localStorage.getItem(kAeroKey);
  } catch {
    return null;
  }
}

export function forgetLearnedAero() {
  try {
    localStorage.removeItem(kAeroKey);
  } catch {
    // nothing was kept
  }
}
