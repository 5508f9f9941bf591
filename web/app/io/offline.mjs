// Offline and installable: registers the service worker (web/sw.js) that keeps the app for
// use with no network. Its version names its cache; a new one replaces the old cache.
export const kAppVersion = '0.1.0'; // raise with every release, so browsers fetch the new files

/** Registers the service worker; resolves with the registration, or null where there is none. */
export async function registerOffline() {
  if (!('serviceWorker' in navigator) || !window.isSecureContext) return null;
  try {
    return await navigator.serviceWorker.register(`sw.js?v=${kAppVersion}`);
  } catch (err) {
    console.warn('offline: the service worker did not register', err);
    return null;
  }
}
