// The Measure panel (docs/measure.md): real flights into the app. A stopwatch logs each
// flight's time aloft (tap at release, tap at landing) with an estimated peak height, for
// the design in the editor; the chart shows the simulator's prediction against every logged
// flight. The video dialog (measure-dialog.mjs) turns a filmed flight into snapshots; the
// measured flights go to Calibrate as a flights set, alone or with the shipped example set.
// Everything is kept in this browser (measure-store.mjs) and can be downloaded.
import '../../i18n/messages/measure.mjs';
import { el } from '../../views/dom.mjs';
import { messageOf } from '../../sim/engine.mjs';
import { download } from '../../io/files.mjs';
import { onLanguageChange, t, tCount, translated } from '../../i18n/i18n.mjs';
import { mergedWithExample, measuredFlightsFile } from './flights-set.mjs';
import { createLogChart } from './log-chart.mjs';
import { createMeasureDialog } from './measure-dialog.mjs';
import { loadMeasureStore, newEntryId, saveMeasureStore } from './measure-store.mjs';
import { createPredictions } from './predictions.mjs';
import { createStopwatch } from './stopwatch.mjs';

const kExampleFile = 'flights/synthetic.flights.json';
const kDefaultLaunch_m = 1.5;
const kMaxLaunch_m = 100;

// the panel's markup: the video, the flight log and its chart, the measured flights
function panelControls() {
  const section = el('section', { className: 'panel-group measure-panel', id: 'measure-panel' });
  section.setAttribute('aria-labelledby', 'measure-title');
  const openVideo = translated(el('button', { type: 'button', id: 'measure-video' }), {
    text: 'measure.video.button',
  });
  const launch = el('input', {
    type: 'number',
    id: 'measure-launch-height',
    min: '0',
    max: String(kMaxLaunch_m),
    step: '0.1',
    value: String(kDefaultLaunch_m),
  });
  const tapButton = el('button', { type: 'button', id: 'measure-tap', className: 'primary measure-tap' });
  const last = el('p', { id: 'measure-last', className: 'measure-last' });
  last.setAttribute('aria-live', 'polite');
  const log = el('table', { id: 'measure-log', className: 'calibrate-table measure-log' });
  log.append(translated(el('caption', {}), { text: 'measure.log.caption' }), el('thead'), el('tbody'));
  log.tHead.append(el('tr'));
  log.tHead.rows[0].append(
    ...['design', 'measured', 'peak', 'predicted', 'remove'].map((k) =>
      translated(el('th', { scope: 'col' }), { text: `measure.log.${k}` }),
    ),
  );
  const chartCanvas = el('canvas', { id: 'measure-chart', className: 'measure-chart' });
  chartCanvas.setAttribute('role', 'img');
  translated(chartCanvas, { 'aria-label': 'measure.chart.label' });
  const exportLog = translated(el('button', { type: 'button', id: 'measure-export-log' }), {
    text: 'measure.log.export',
  });
  const measured = el('p', { id: 'measure-measured', className: 'muted' });
  const withExample = el('input', { type: 'checkbox', id: 'measure-with-example' });
  const toCalibrateButton = translated(el('button', { type: 'button', id: 'measure-to-calibrate' }), {
    text: 'measure.calibrate.button',
  });
  const exportFlights = translated(el('button', { type: 'button', id: 'measure-export-flights' }), {
    text: 'measure.flights.export',
  });

  const row = (...children) => {
    const div = el('div', { className: 'button-row' });
    div.append(...children);
    return div;
  };
  const launchLabel = el('label', { className: 'measure-field' });
  launchLabel.append(translated(el('span'), { text: 'measure.log.launchHeight' }), launch);
  const exampleLabel = el('label', { className: 'measure-field' });
  exampleLabel.append(withExample, translated(el('span'), { text: 'measure.calibrate.withExample' }));
  section.append(
    translated(el('h2', { id: 'measure-title' }), { text: 'measure.title' }),
    translated(el('p', { className: 'muted' }), { text: 'measure.intro' }),
    row(openVideo),
    translated(el('h3', {}), { text: 'measure.log.title' }),
    row(launchLabel, tapButton),
    last,
    log,
    chartCanvas,
    row(exportLog),
    translated(el('h3', {}), { text: 'measure.flights.title' }),
    measured,
    exampleLabel,
    row(toCalibrateButton, exportFlights),
  );
  return {
    section,
    openVideo,
    launch,
    tapButton,
    last,
    log,
    chartCanvas,
    exportLog,
    measured,
    withExample,
    toCalibrateButton,
    exportFlights,
  };
}

/// parts: { before (the element the panel goes in front of), bamboo, history, messages,
/// calibrate (its loadText), dataBase }. Returns { dialog, store, stopwatch, tap(), onFit(result), toCalibrate() }.
export function createMeasure({ before, bamboo, history, messages, calibrate, dataBase }) {
  const store = loadMeasureStore();
  const predictions = createPredictions(bamboo);
  const stopwatch = createStopwatch();
  const keep = () => {
    if (!saveMeasureStore(store)) messages.problem(t('measure.store.failed'));
  };

  const dialog = createMeasureDialog({
    design: () => history.committed,
    messages,
    onSave(flight) {
      store.measured.push({ id: newEntryId(), ...flight });
      keep();
      showMeasured();
      dialog.close();
      messages.note(t('measure.saved', { name: flight.name, count: flight.snapshots.length }));
    },
  });

  // --- the panel ------------------------------------------------------------------------------
  const controls = panelControls();
  const { section, openVideo, launch, tapButton, last, log, chartCanvas } = controls;
  const { exportLog, measured, withExample, toCalibrateButton, exportFlights } = controls;
  before.before(section);
  const chart = createLogChart(chartCanvas);

  // --- the flight log ---------------------------------------------------------------------------
  const seconds = (v) => (Number.isFinite(v) ? v.toFixed(2) : '–');

  function showLog() {
    tapButton.textContent = t(stopwatch.running ? 'measure.tap.landed' : 'measure.tap.release');
    tapButton.setAttribute('aria-pressed', String(stopwatch.running));
    const points = [];
    log.tBodies[0].replaceChildren(
      ...store.log.map((entry) => {
        const p = predictions.predict(entry);
        points.push({
          measured_s: entry.time_aloft_s,
          standard_s: p.standard.time_aloft_s,
          learned_s: p.learned?.time_aloft_s ?? null,
        });
        const peak = el('input', {
          type: 'number',
          min: '0',
          max: String(kMaxLaunch_m),
          step: '0.1',
          className: 'measure-cell',
          value: entry.peak_height_m === null ? '' : String(entry.peak_height_m),
        });
        peak.setAttribute('aria-label', t('measure.log.peakOf', { name: entry.design.name ?? '' }));
        peak.addEventListener('change', () => {
          const v = peak.value.trim() === '' ? null : Number(peak.value);
          if (v !== null && !(v >= 0 && v <= kMaxLaunch_m))
            return messages.problem(t('measure.log.badPeak', { max: kMaxLaunch_m }));
          entry.peak_height_m = v;
          keep();
          return true;
        });
        const predicted = [seconds(p.standard.time_aloft_s) + ' s'];
        if (p.learned) predicted.push(t('measure.log.learned', { time: seconds(p.learned.time_aloft_s) }));
        const peakPredicted = t('measure.log.peakPredicted', {
          height: (p.standard.peak_height_m ?? NaN).toFixed(2),
        });
        const remove = el('button', { type: 'button', className: 'link-button' }, '✕');
        remove.setAttribute('aria-label', t('measure.log.removeOf', { name: entry.design.name ?? '' }));
        remove.addEventListener('click', () => {
          store.log = store.log.filter((e) => e !== entry);
          keep();
          showLog();
        });
        const tr = el('tr');
        const cells = [
          el('th', { scope: 'row' }, entry.design.name ?? ''),
          el('td', {}, `${seconds(entry.time_aloft_s)} s`),
          el('td'),
          el('td'),
          el('td'),
        ];
        cells[2].append(peak);
        cells[3].append(
          ...predicted.map((text) => el('span', {}, text)),
          el('span', { className: 'control-hint' }, peakPredicted),
        );
        cells[4].append(remove);
        tr.append(...cells);
        return tr;
      }),
    );
    log.hidden = store.log.length === 0;
    chartCanvas.hidden = store.log.length === 0;
    chart.draw(points);
  }

  /// One stopwatch tap; the landing tap logs the flight for the design in the editor.
  function tap() {
    const aloft_s = stopwatch.tap();
    if (aloft_s !== null) {
      const height = Number(launch.value);
      const launch_height_m = height >= 0 && height <= kMaxLaunch_m ? height : kDefaultLaunch_m;
      store.log.push({
        id: newEntryId(),
        design: history.committed,
        time_aloft_s: aloft_s,
        peak_height_m: null,
        launch_height_m,
        at: new Date().toISOString(),
      });
      keep();
      last.textContent = t('measure.tap.logged', { time: seconds(aloft_s) });
    } else {
      last.textContent = t('measure.tap.timing');
    }
    showLog();
  }

  function downloadLog() {
    const flights = store.log.map((entry) => {
      const p = predictions.predict(entry);
      return {
        design_name: entry.design.name ?? '',
        time_aloft_s: entry.time_aloft_s,
        peak_height_m: entry.peak_height_m,
        launch_height_m: entry.launch_height_m,
        at: entry.at,
        predicted_time_aloft_s: p.standard.time_aloft_s ?? null,
        predicted_peak_height_m: p.standard.peak_height_m ?? null,
        design: entry.design,
      };
    });
    download(
      'flight-log.json',
      JSON.stringify({ format: 'bamboo-copter-flight-log', version: 1, flights }, null, 2) + '\n',
    );
    messages.note(t('measure.downloaded', { file: 'flight-log.json' }));
  }

  // --- the measured flights -----------------------------------------------------------------------
  function showMeasured() {
    const n = store.measured.length;
    measured.textContent = n === 0 ? t('measure.flights.none') : tCount('measure.flights.count', n);
    toCalibrateButton.disabled = n === 0;
    exportFlights.disabled = n === 0;
  }

  /// Loads the measured flights into Calibrate (with the example set when ticked).
  async function toCalibrate() {
    let file = measuredFlightsFile(store.measured);
    const exampleUrl = new URL(kExampleFile, dataBase);
    if (withExample.checked) {
      try {
        const response = await fetch(exampleUrl);
        if (!response.ok) throw new Error(`the server answered ${response.status}`);
        file = mergedWithExample(await response.json(), store.measured);
      } catch (err) {
        messages.problem(t('measure.calibrate.noExample', { reason: messageOf(err) }));
        return false;
      }
    }
    const loaded = await calibrate.loadText(t('measure.calibrate.label'), JSON.stringify(file), {
      loadDesign: async (path) => (await fetch(new URL(path, exampleUrl))).text(),
    });
    if (loaded) document.getElementById('slot-calibrate')?.scrollIntoView({ block: 'nearest' });
    return loaded;
  }

  openVideo.addEventListener('click', () => dialog.open());
  tapButton.addEventListener('click', tap);
  exportLog.addEventListener('click', downloadLog);
  toCalibrateButton.addEventListener('click', toCalibrate);
  exportFlights.addEventListener('click', () => {
    download('measured.flights.json', JSON.stringify(measuredFlightsFile(store.measured), null, 2) + '\n');
    messages.note(t('measure.downloaded', { file: 'measured.flights.json' }));
  });
  showLog();
  showMeasured();
  onLanguageChange(() => {
    showLog();
    showMeasured();
  });

  return {
    dialog,
    store,
    stopwatch,
    tap,
    toCalibrate,
    /// After a fit: the learned model's predictions join the chart.
    onFit(result) {
      try {
        predictions.setLearned(result.aero);
      } catch (err) {
        messages.problem(messageOf(err));
      }
      showLog();
    },
  };
}
