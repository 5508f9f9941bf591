// The Calibrate panel (paper 5): load measured flights (a *.flights.json or the hand-filled
// CSV, with the design files it names, or the shipped example set), learn the air model
// (the RBF coefficients) from them in a module worker (web/worker/fit-worker.mjs) with a
// progress bar and Cancel, compare the filmed snapshots with the flights the simulator
// predicts under the standard and the learned model, switch the session between the two
// (the flight graph follows) and download the learned *.aero.json.
//
// Cancel: on a cross-origin isolated page the worker shares a flag and returns the best model
// so far; elsewhere the worker is terminated and nothing is kept. A worker that fails or
// dies (web/app/sim/worker-lifecycle.mjs) is thrown away and a fresh one serves the next run.
import { createCalibrateChart } from './calibrate-chart.mjs';
import { messageOf } from '../sim/engine.mjs';
import { forgetLearnedAero, loadLearnedAero, saveLearnedAero } from '../io/autosave.mjs';
import { el } from '../views/dom.mjs';
import { download } from '../io/files.mjs';
import { createWorkerLifecycle } from '../sim/worker-lifecycle.mjs';
import { localize, onLanguageChange, t, tCount } from '../i18n/i18n.mjs';
import '../i18n/messages/calibrate.mjs';
import '../i18n/messages/designs.mjs';

export const kDefaultCenters = 3; // a few seconds in the browser; `bamboo fit` uses 8
const kMaxCenters = 12;
const kExampleFile = 'flights/synthetic.flights.json';

// the panel's markup; its words are message keys (messages/calibrate.mjs), filled in by localize
const words = (key, props = {}) => el('span', { ...props, 'data-i18n': key });
const button = (id, key, props = {}) =>
  el('button', { type: 'button', id: `calibrate-${id}`, ...props, 'data-i18n': key });
const modelChoice = (value, key) =>
  el('label', {}, [
    el('input', { type: 'radio', name: 'calibrate-model', value, checked: value === 'standard' }),
    ' ',
    words(key),
  ]);
function panelMarkup() {
  return [
    el('h2', { id: 'calibrate-title', 'data-i18n': 'calibrate.title' }),
    el('p', { className: 'muted', 'data-i18n': 'calibrate.intro' }),
    el('p', { className: 'calibrate-kept', id: 'calibrate-kept', hidden: true }, [
      words('calibrate.kept'),
      ' ',
      button('forget', 'calibrate.forget'),
    ]),
    el('div', { className: 'button-row' }, [
      button('example', 'calibrate.example'),
      button('open', 'calibrate.open', { 'data-i18n-title': 'calibrate.openTitle' }),
      el('input', {
        type: 'file',
        id: 'calibrate-file',
        multiple: true,
        accept: '.json,.csv',
        hidden: true,
        'data-i18n-aria-label': 'calibrate.fileInput',
      }),
    ]),
    el('p', {
      className: 'calibrate-loaded',
      id: 'calibrate-loaded',
      'aria-live': 'polite',
      'data-i18n': 'calibrate.noneLoaded',
    }),
    el('div', { className: 'calibrate-run' }, [
      el('label', { htmlFor: 'calibrate-centers' }, [
        words('calibrate.detail'),
        ' ',
        words('calibrate.detailHint', { className: 'control-hint' }),
      ]),
      el('input', {
        type: 'number',
        id: 'calibrate-centers',
        min: 1,
        max: kMaxCenters,
        step: 1,
        value: kDefaultCenters,
      }),
      button('start', 'calibrate.start', { className: 'primary', disabled: true }),
    ]),
    el('div', { className: 'calibrate-status', id: 'calibrate-status', hidden: true }, [
      el('progress', {
        id: 'calibrate-progress',
        max: 1,
        value: 0,
        'data-i18n-aria-label': 'calibrate.progress',
      }),
      el('span', { id: 'calibrate-stage', 'aria-live': 'polite' }),
      button('cancel', 'calibrate.cancel'),
    ]),
    resultMarkup(),
  ];
}

// the result: the comparison table, a flight's chart, the model in use and the download
function resultMarkup() {
  return el('div', { className: 'calibrate-result', id: 'calibrate-result', hidden: true }, [
    el('table', { className: 'calibrate-table', id: 'calibrate-summary' }, [
      el('caption', { 'data-i18n': 'calibrate.tableCaption' }),
      el('thead', {}, [
        el('tr', {}, [
          el('td'),
          el('th', { scope: 'col', 'data-i18n': 'calibrate.standardAir' }),
          el('th', { scope: 'col', 'data-i18n': 'calibrate.learnedAir' }),
        ]),
      ]),
      el('tbody'),
    ]),
    el('label', {
      className: 'calibrate-pick',
      htmlFor: 'calibrate-flight',
      'data-i18n': 'calibrate.pick',
    }),
    el('select', { id: 'calibrate-flight' }),
    el('canvas', { id: 'calibrate-chart', role: 'img' }),
    el('fieldset', { className: 'calibrate-model' }, [
      el('legend', { 'data-i18n': 'calibrate.modelLegend' }),
      modelChoice('standard', 'calibrate.modelStandard'),
      modelChoice('learned', 'calibrate.modelLearned'),
    ]),
    button('download', 'calibrate.download', { 'data-i18n-title': 'calibrate.downloadTitle' }),
  ]);
}

// root-mean-square difference between simulated and measured values after the first snapshot
function offBy(flights, side, key) {
  let sum = 0;
  let n = 0;
  for (const f of flights) {
    for (let i = 1; i < f.t_s.length; i++) {
      const d = f[side][key][i] - f.measured[key][i];
      if (!Number.isFinite(d)) continue;
      sum += d * d;
      n++;
    }
  }
  return n ? Math.sqrt(sum / n) : NaN;
}

// a table row: how far each model's flights are from the filmed ones, for one role
function comparisonRow(flights, role) {
  const group = flights.filter((f) => f.role === role);
  if (!group.length) return null;
  const cells = ['default', 'fitted'].map((side) => {
    const spin = offBy(group, side, 'spin_rad_s');
    const lines = [t('calibrate.cm', { cm: 100 * offBy(group, side, 'height_m') })];
    if (Number.isFinite(spin)) lines.push(t('calibrate.radS', { spin }));
    return el(
      'td',
      {},
      lines.map((text) => el('span', {}, text)),
    );
  });
  return el('tr', {}, [el('th', { scope: 'row' }, tCount(`calibrate.row.${role}`, group.length)), ...cells]);
}

// the file among those picked that holds the flights; the others are designs it may name
function splitPicked(files) {
  const flights =
    files.find((f) => /\.csv$/i.test(f.name) || /\.flights\.json$/i.test(f.name)) ??
    (files.length === 1 ? files[0] : null);
  if (!flights) throw new Error(t('calibrate.pickFlights'));
  return { flights, designs: files.filter((f) => f !== flights) };
}

/// parts: { slot, bamboo, messages, dataBase (URL of data/), onAeroChange(), onFit(result) }.
/// Returns { loadExample(), loadText(label, text, {csv, loadDesign}), start(), cancel(),
/// useModel(kind), state, worker } (the last two for tests).
export function createCalibrate({ slot, bamboo, messages, dataBase, onAeroChange, onFit = () => {} }) {
  slot.replaceChildren(...panelMarkup());
  localize(slot);
  slot.hidden = false;
  slot.setAttribute('aria-labelledby', 'calibrate-title');
  const $ = (id) => slot.querySelector(`#calibrate-${id}`);
  const chart = createCalibrateChart($('chart'));
  const state = { loaded: null, result: null, using: 'standard', running: false };
  let run = null; // { centers, started_ms } while a fit is under way

  // --- loading --------------------------------------------------------------------------

  async function load(label, text, { csv = false, loadDesign = null } = {}) {
    let set;
    try {
      set = await bamboo.readFlights(text, { csv, loadDesign });
    } catch (err) {
      messages.problem(t('calibrate.readFailed', { label }), [], messageOf(err));
      return false;
    }
    const learn = set.flights.filter((f) => f.role === 'training').length;
    state.loaded = { label, text, csv, designs: set.designs, set };
    showLoaded();
    $('start').disabled = learn === 0;
    if (!learn) messages.problem(t('calibrate.noTraining', { label }));
    return true;
  }

  function showLoaded() {
    if (!state.loaded) return;
    const { label, set } = state.loaded;
    const learn = set.flights.filter((f) => f.role === 'training').length;
    const loaded = tCount('calibrate.loaded', set.flights.length, {
      name: set.name || label,
      learn,
      check: set.flights.length - learn,
    });
    const sentences = set.synthetic ? [loaded, t('calibrate.synthetic')] : [loaded];
    $('loaded').replaceChildren(...sentences.flatMap((text, i) => [i ? ' ' : '', el('span', {}, text)]));
  }

  async function loadExample() {
    const url = new URL(kExampleFile, dataBase);
    try {
      const response = await fetch(url);
      if (!response.ok) throw new Error(`the server answered ${response.status}`);
      return await load(t('calibrate.exampleLabel'), await response.text(), {
        loadDesign: async (path) => (await fetch(new URL(path, url))).text(),
      });
    } catch (err) {
      messages.problem(t('calibrate.exampleFailed'), [], messageOf(err));
      return false;
    }
  }

  async function loadPicked(files) {
    let picked;
    try {
      picked = splitPicked(files);
    } catch (err) {
      messages.problem(err.message);
      return;
    }
    const byName = new Map(picked.designs.map((f) => [f.name, f]));
    const loadDesign = async (path) => {
      const file = byName.get(path.split('/').pop());
      if (!file) throw new Error(t('calibrate.needsDesign', { path }));
      return await file.text();
    };
    await load(picked.flights.name, await picked.flights.text(), {
      csv: /\.csv$/i.test(picked.flights.name),
      loadDesign,
    });
  }

  // --- the fit in the worker ------------------------------------------------------------

  function showRunning(on) {
    state.running = on;
    $('status').hidden = !on;
    for (const id of ['start', 'example', 'open', 'centers']) $(id).disabled = on;
    if (!on) {
      $('start').disabled = !state.loaded;
      $('progress').value = 0;
      $('stage').textContent = '';
      $('cancel').disabled = false;
    }
  }

  function fail(text) {
    run = null;
    showRunning(false);
    messages.problem(t('calibrate.failed'), [], text);
  }

  function showProgress(reply) {
    $('progress').value = reply.fraction;
    if (jobs.stopping) return; // "stopping" stays until the best model so far arrives
    $('stage').textContent = t('calibrate.stage', {
      part: reply.centers,
      parts: run.centers,
      tries: reply.evaluations,
      error: reply.misfit.toPrecision(2),
    });
  }

  // a worker that fails or dies mid-fit is noticed (worker-lifecycle.mjs) and the panel comes back
  const jobs = createWorkerLifecycle({
    url: new URL('../../worker/fit-worker.mjs', import.meta.url),
    onProgress: showProgress,
    onDone: finished,
    onFail: fail,
  });

  function start() {
    if (run || !state.loaded) return;
    const centers = Number($('centers').value);
    if (!Number.isInteger(centers) || centers < 1 || centers > kMaxCenters) {
      messages.problem(t('calibrate.detailRange', { max: kMaxCenters }));
      return;
    }
    run = { centers, started_ms: performance.now() };
    showRunning(true);
    $('stage').textContent = t('calibrate.starting');
    const { text, csv, designs } = state.loaded;
    jobs.start({ type: 'fit', flights: text, csv, designs, centers });
  }

  function cancel() {
    if (!run) return;
    if (jobs.cancel()) {
      // the worker stops at its next try and sends the best model so far
      $('cancel').disabled = true;
      $('stage').textContent = t('calibrate.stopping');
      return;
    }
    run = null;
    showRunning(false);
    messages.note(t('calibrate.stopped'));
  }

  // --- the result -----------------------------------------------------------------------

  function finished(result) {
    const seconds = (performance.now() - run.started_ms) / 1000;
    run = null;
    showRunning(false);
    state.result = { ...result, seconds };
    showResult();
    $('result').hidden = false;
    onFit(state.result);
    // the session keeps the model it uses; a newer learned one replaces an older one in use
    if (state.using === 'learned') useModel('learned', { quiet: true });
    const how = result.cancelled
      ? tCount('calibrate.stoppedEarly', result.centers)
      : t('calibrate.learned', { seconds, digits: 1 });
    const next = t(state.using === 'learned' ? 'calibrate.usedNow' : 'calibrate.chooseLearned');
    messages.note([how, next]);
  }

  // the comparison table and the flight menu, in the current language
  function showResult() {
    const { flights } = state.result;
    $('summary').tBodies[0].replaceChildren(
      ...['training', 'validation'].map((role) => comparisonRow(flights, role)).filter(Boolean),
    );
    const chosen = $('flight').value;
    $('flight').replaceChildren(
      ...flights.map(
        (f, i) => new Option(t(`calibrate.flightOption.${f.role}`, { name: f.name }), String(i)),
      ),
    );
    if (chosen) $('flight').value = chosen;
    showFlight();
  }

  function showFlight() {
    const f = state.result.flights[Number($('flight').value) || 0];
    chart.draw(f);
    $('chart').setAttribute('aria-label', t('calibrate.chartLabel', { name: f.name }));
  }

  /// Switches the session's coefficient model ('standard' or 'learned'); the flight graph follows.
  function useModel(kind, { quiet = false } = {}) {
    try {
      bamboo.setAero(kind === 'learned' ? state.result.aero : null);
    } catch (err) {
      messages.problem(t('calibrate.cannotUse'), [], messageOf(err));
      kind = 'standard';
      bamboo.setAero(null);
    }
    state.using = kind;
    if (kind === 'learned') saveLearnedAero(state.result.aero);
    else forgetLearnedAero();
    $('kept').hidden = true;
    slot.querySelector(`input[name=calibrate-model][value=${kind}]`).checked = true;
    onAeroChange();
    if (!quiet) {
      messages.note(t(kind === 'learned' ? 'calibrate.nowLearned' : 'calibrate.nowStandard'));
    }
  }

  // every control answers its own events
  function listen() {
    $('example').addEventListener('click', loadExample);
    $('open').addEventListener('click', () => $('file').click());
    $('file').addEventListener('change', async (event) => {
      const files = [...event.target.files];
      event.target.value = '';
      if (files.length) await loadPicked(files);
    });
    $('start').addEventListener('click', start);
    $('cancel').addEventListener('click', cancel);
    $('flight').addEventListener('change', showFlight);
    for (const radio of slot.querySelectorAll('input[name=calibrate-model]')) {
      radio.addEventListener('change', () => {
        if (radio.checked) useModel(radio.value);
      });
    }
    $('download').addEventListener('click', () => {
      download('learned-air.aero.json', state.result.aero + '\n');
      messages.note(t('app.saved', { file: 'learned-air.aero.json' }));
    });

    $('forget').addEventListener('click', () => useModel('standard'));
  }
  listen();

  // a model learned on an earlier visit is used again until the user goes back to the standard
  function restoreKept() {
    const kept = loadLearnedAero();
    if (kept) {
      try {
        bamboo.setAero(kept);
        state.using = 'learned';
        $('kept').hidden = false;
        onAeroChange();
      } catch (err) {
        // a model this version cannot read: the standard model is used; the text stays kept
        // until the user downloads or forgets it
        messages.problem(t('designs.aeroBroken', { reason: messageOf(err) }), [
          { label: t('designs.downloadBroken'), run: () => download('learned-air-model.aero.json', kept) },
          {
            label: t('designs.forgetAero'),
            run: () => {
              forgetLearnedAero();
              messages.clear();
            },
          },
        ]);
      }
    }
  }
  restoreKept();

  onLanguageChange(() => {
    showLoaded();
    if (state.result) showResult();
  });

  return { loadExample, loadText: load, start, cancel, useModel, state, worker: jobs };
}
