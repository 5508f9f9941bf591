// The page side of a long-job worker (web/worker/worker-host.mjs), for both the Optimize and
// the Calibrate panels: creates the worker when a job starts, shares the job's cancel flag,
// answers the worker's replies by their type (progress, done, error), and notices when it died:
// an error event, a message the page cannot read, or silence while busy (the worker posts
// progress throughout a job, so a long silence means it was killed or hangs). A dead worker
// is thrown away; the next job gets a fresh one.
import { t } from '../i18n/i18n.mjs';
import { messageOf } from './engine.mjs';
import '../i18n/messages/worker.mjs';

const kSilence_ms = 30000; // far longer than any gap between two progress messages
const kCheck_ms = 1000;

/// url: the worker module. While a job runs: onProgress(reply) for each 'progress' reply,
/// onDone(reply) for its 'done' (the worker stays for the next job), onFail(text) once when it
/// fails: an 'error' reply, a message that cannot be posted, or the worker's death (`text`
/// says how, for the panel's message); the worker is then thrown away. Returns { start(message),
/// cancel(), running, stopping, discard(), current (the Worker, for tests), silence_ms }.
export function createWorkerLifecycle({ url, onProgress, onDone, onFail }) {
  let worker = null;
  let busy = false;
  let lastHeard_ms = 0;
  let watchdog = null;
  let cancelFlag = null; // the job's Int32Array on a SharedArrayBuffer (cross-origin isolated pages)

  const replies = {
    progress: (reply) => onProgress(reply),
    done(reply) {
      idle();
      onDone(reply);
    },
    error(reply) {
      lifecycle.discard();
      onFail(reply.message);
    },
  };

  const lifecycle = {
    silence_ms: kSilence_ms,
    get current() {
      return worker;
    },
    /// Whether a job is under way.
    get running() {
      return busy;
    },
    /// Whether the user asked the job to stop and the worker is finishing with its best so far.
    get stopping() {
      return cancelFlag !== null && Atomics.load(cancelFlag, 0) !== 0;
    },

    /// Sends a job's message with a fresh cancel flag (`cancel`), starting a worker when there
    /// is none; a message that cannot be sent fails the job.
    start(message) {
      cancelFlag = globalThis.crossOriginIsolated ? new Int32Array(new SharedArrayBuffer(4)) : null;
      try {
        if (!worker) spawn();
        busy = true;
        lastHeard_ms = performance.now();
        watchdog ??= setInterval(checkSilence, kCheck_ms);
        worker.postMessage({ ...message, cancel: cancelFlag });
      } catch (err) {
        lifecycle.discard();
        onFail(messageOf(err));
      }
    },

    /// Stops the job: true when the worker was asked to stop and will reply 'done' with its
    /// best so far (the flag is shared), false when it was terminated and nothing will come.
    cancel() {
      if (cancelFlag) {
        Atomics.store(cancelFlag, 0, 1);
        return true;
      }
      lifecycle.discard();
      return false;
    },

    /// Terminates the worker; the next job starts a fresh one.
    discard() {
      idle();
      worker?.terminate();
      worker = null;
    },
  };

  function idle() {
    busy = false;
    clearInterval(watchdog);
    watchdog = null;
  }

  function died(text) {
    const wasBusy = busy;
    lifecycle.discard();
    if (wasBusy) onFail(text);
  }

  function checkSilence() {
    if (busy && performance.now() - lastHeard_ms > lifecycle.silence_ms) {
      died(t('worker.silent', { seconds: Math.round(lifecycle.silence_ms / 1000) }));
    }
  }

  function spawn() {
    const w = new Worker(url, { type: 'module' });
    // events of a worker already replaced are not about the current job
    const current = (handler) => (event) => {
      if (w === worker) handler(event);
    };
    w.addEventListener(
      'message',
      current((event) => {
        lastHeard_ms = performance.now();
        const reply = event.data;
        if (busy && Object.hasOwn(replies, reply?.type ?? '')) replies[reply.type](reply);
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
