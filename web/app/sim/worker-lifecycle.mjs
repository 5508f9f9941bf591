// The page side of a long-job worker (web/worker/worker-host.mjs), for both the Optimize and
// the Calibrate panels: creates the worker when a job starts, and notices when it died: an
// error event, a message the page cannot read, or silence while busy (the worker posts
// progress throughout a job, so a long silence means it was killed or hangs). A dead worker
// is thrown away; the next job gets a fresh one.
import { t } from '../i18n/i18n.mjs';
import '../i18n/messages/worker.mjs';

const kSilence_ms = 30000; // far longer than any gap between two progress messages
const kCheck_ms = 1000;

/// url: the worker module; onMessage(reply) while a job runs; onDead(text) once when the
/// worker dies during a job (`text` says how, for the panel's message). Returns
/// { post(message), idle(), discard(), current (the Worker, for tests), silence_ms }.
export function createWorkerLifecycle({ url, onMessage, onDead }) {
  let worker = null;
  let busy = false;
  let lastHeard_ms = 0;
  let watchdog = null;

  const lifecycle = {
    silence_ms: kSilence_ms,
    get current() {
      return worker;
    },

    /// Sends a job's message, starting a worker when there is none.
    post(message) {
      if (!worker) start();
      busy = true;
      lastHeard_ms = performance.now();
      watchdog ??= setInterval(checkSilence, kCheck_ms);
      worker.postMessage(message);
    },

    /// The job is over (done, error, or cancelled by the flag): the worker stays for the next.
    idle() {
      busy = false;
      clearInterval(watchdog);
      watchdog = null;
    },

    /// Terminates the worker (cancel, or after a failure); the next post starts a fresh one.
    discard() {
      lifecycle.idle();
      worker?.terminate();
      worker = null;
    },
  };

  function died(text) {
    const wasBusy = busy;
    lifecycle.discard();
    if (wasBusy) onDead(text);
  }

  function checkSilence() {
    if (busy && performance.now() - lastHeard_ms > lifecycle.silence_ms) {
      died(t('worker.silent', { seconds: Math.round(lifecycle.silence_ms / 1000) }));
    }
  }

  function start() {
    const w = new Worker(url, { type: 'module' });
    // events of a worker already replaced are not about the current job
    const current = (handler) => (event) => {
      if (w === worker) handler(event);
    };
    w.addEventListener(
      'message',
      current((event) => {
        lastHeard_ms = performance.now();
        if (busy) onMessage(event.data);
      }),
    );
    w.addEventListener(
      'messageerror',
      current(() => died(t('worker.unreadable'))),
    );
    w.addEventListener('error', (event) => {
      event.preventDefault();
      if (w === worker)
        died(event.message ? t('worker.crashed-because', { reason: event.message }) : t('worker.crashed'));
    });
    worker = w;
  }

  return lifecycle;
}
