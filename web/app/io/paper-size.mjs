// The paper the build sheet is printed on: A4, or Letter where Letter is the usual size (the
// United States and Canada). The child's choice in the Export menu is kept in localStorage so
// that it stays; the core checks the value (options.paper).
const kStorageKey = 'bamboo-copter.paper';

/** The sizes the core's build sheet knows. */
export const kPapers = Object.freeze(['a4', 'letter']);

/** 'letter' for a US or Canadian locale (en-US, en-CA, fr-CA, es-US ...), else 'a4'. */
export function paperForLocales(locales) {
  const first = locales.find((tag) => typeof tag === 'string' && tag.length > 0) ?? '';
  let region;
  try {
    region = new Intl.Locale(first).region ?? ''; // 'en' alone names no country: A4
  } catch {
    region = ''; // not a language tag: the A4 world
  }
  return region === 'US' || region === 'CA' ? 'letter' : 'a4';
}

/** The kept choice, or the browser locale's paper. */
export function loadPaper() {
  let kept;
  try {
    kept = localStorage.getItem(kStorageKey);
  } catch {
    kept = null; // storage off: the locale decides
  }
  return kPapers.includes(kept)
    ? kept
    : paperForLocales([...(navigator.languages ?? []), navigator.language]);
}

export function savePaper(paper) {
  try {
    localStorage.setItem(kStorageKey, paper);
  } catch {
    // storage off or full: the choice lasts until the page closes
  }
}
