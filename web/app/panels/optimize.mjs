// The Optimize button (paper 3, "Automatic Optimization of the Current Design"): runs the
// whole workflow of paper 6 in a module worker (web/worker/optimize-worker.mjs) so the page
// stays responsive. The goal is the simulated flight (longer and higher, the slider sets
// which matters more); the paper's eq. 11-15 is in Advanced. Progress shows the stage and the
// best flight so far; Cancel keeps the best design so far where the page can share a cancel
// flag with the worker (cross-origin isolated, as `npm start` serves it), and elsewhere stops
// the worker and keeps the design as it was. A worker that fails or dies is thrown away and a
// fresh one serves the next run (web/app/sim/worker-lifecycle.mjs). The result is one undoable
// edit: a line beside the button says what changed and what it gained, the changed sliders
// light up for a moment, and the graph draws the flight from before beside the new one.
import { el } from '../views/dom.mjs';
import { messageOf } from '../sim/engine.mjs';
import { t, translated } from '../i18n/i18n.mjs';
import '../i18n/messages/optimize.mjs';
import { describeChanges, describeGain, changedFields } from './optimize-report.mjs';
import { createWorkerLifecycle } from '../sim/worker-lifecycle.mjs';

const kBeforeColor = '#8a96a3';
const kHighlight_ms = 2500;

// the button, its settings under a small ▾, the progress and the result line
function optimizeControls() {
  // the static words are marked with translated() so that a language switch re-fills them
  const button = translated(el('button', { type: 'button', id: 'optimize', className: 'primary' }), {
    text: 'optimize.button',
    title: 'optimize.button_title',
  });

  // its settings fold under a small ▾ beside it, so the toolbar stays one row on a laptop:
  // higher <-> longer (the weight of climb against time aloft, 0.5 in the middle) and the goal
  const prefer = translated(
    el('input', { type: 'range', id: 'optimize-prefer', min: 0, max: 1, step: 0.05, value: 0.5 }),
    { 'aria-label': 'optimize.prefer_label' },
  );
  const preferBox = el('label', { className: 'optimize-prefer' });
  preferBox.append(
    translated(el('span'), { text: 'optimize.longer' }),
    prefer,
    translated(el('span'), { text: 'optimize.higher' }),
  );

  const goal = el('select', { id: 'optimize-goal' });
  goal.append(
    translated(new Option('', 'flight'), { text: 'optimize.goal_flight' }),
    translated(new Option('', 'paper'), { text: 'optimize.goal_paper' }),
  );
  const goalLabel = el('label', { className: 'select-label' });
  goalLabel.append(translated(el('span'), { text: 'optimize.goal_label' }), goal);
  const advanced = el('details', { className: 'optimize-advanced', id: 'optimize-advanced' });
  const settings = el('div', { className: 'optimize-settings' });
  settings.append(
    translated(el('p', { className: 'optimize-prefer-title' }), { text: 'optimize.prefer_label' }),
    preferBox,
    goalLabel,
  );
  advanced.append(
    translated(el('summary', {}, '▾'), { 'aria-label': 'optimize.advanced', title: 'optimize.advanced' }),
    settings,
  );
  goal.addEventListener('change', () => {
    prefer.disabled = goal.value !== 'flight';
  });

  const box = el('div', { className: 'optimize-progress', id: 'optimize-status', hidden: true });
  const bar = translated(el('progress', { id: 'optimize-progress', max: 1, value: 0 }), {
    'aria-label': 'optimize.progress_label',
  });
  const label = el('span', { id: 'optimize-stage', className: 'optimize-stage' });
  label.setAttribute('aria-live', 'polite');
  const cancelButton = translated(el('button', { type: 'button', id: 'optimize-cancel' }), {
    text: 'optimize.cancel',
  });
  box.append(bar, label, cancelButton);

  // the result line sits beside the button in the toolbar: it covers neither the graph's
  // legend nor the graph (which keeps its height)
  const resultBox = el('div', { className: 'optimize-result', id: 'optimize-result', hidden: true });
  resultBox.setAttribute('role', 'status');
  const resultText = el('span', { id: 'optimize-result-text' });
  const resultUndo = translated(el('button', { type: 'button', id: 'optimize-result-undo' }, '↶'), {
    'aria-label': 'optimize.undo_hint',
    title: 'optimize.undo_hint',
  });
  resultBox.append(resultText, resultUndo);
  return { button, prefer, goal, advanced, box, bar, label, cancelButton, resultBox, resultText, resultUndo };
}

/// parts: { slot (element), bamboo (may be null), history, commit(design) -> bool, messages,
/// inflow() -> false for the paper's still air (Materials) }.
/// Returns { graph(inner) -> a graph that adds the flight from before, running(), start(), cancel(),
/// worker (its lifecycle, for tests) }.
export function createOptimize({ slot, bamboo, history, commit, messages, inflow = () => true }) {
  const controls = optimizeControls();
  const { button, goal, prefer, box, bar, label, cancelButton, resultBox, resultText } = controls;
  slot.append(button, controls.advanced, box, resultBox);
  controls.resultUndo.addEventListener('click', () => history.undo());

  let run = null; // { start: design object } while a run is under way
  let compare = null; // { design, before: flight } of the last applied result

  function showRunning(on) {
    button.disabled = on;
    cancelButton.disabled = false;
    box.hidden = !on;
    if (!on) {
      bar.value = 0;
      label.textContent = '';
    }
  }

  function finish() {
    run = null;
    showRunning(false);
  }

  function fail(text) {
    finish();
    messages.problem(t('optimize.failed', { reason: text }));
  }

  // the changed sliders light up for a moment
  function highlight(fields) {
    const nodes = [...fields].flatMap((f) => [...document.querySelectorAll(`[data-field="${f}"]`)]);
    for (const node of nodes) node.classList.add('changed-by-optimize');
    setTimeout(() => {
      for (const node of nodes) node.classList.remove('changed-by-optimize');
    }, kHighlight_ms);
  }

  function apply(reply) {
    const start = run.start;
    finish();
    if (history.committed !== start) {
      messages.note(t('optimize.design_changed'));
      return;
    }
    const changes = describeChanges(start, reply.design);
    if (!changes) {
      messages.note(reply.cancelled ? t('optimize.cancelled') : t('optimize.nothing_changed'));
      return;
    }
    if (!commit(reply.design)) return; // commit says why
    const design = history.committed;
    let before;
    try {
      before = bamboo ? bamboo.simulate(start) : null;
    } catch {
      before = null; // the old flight is only a comparison
    }
    compare = { design, before }; // the redraw the commit asked for comes on the next frame
    const stopped = reply.cancelled ? `${t('optimize.cancelled_kept')} ` : '';
    resultText.textContent =
      stopped +
      t('optimize.result', { changes, gain: describeGain(reply.before.flight, reply.after.flight) });
    resultBox.hidden = false;
    highlight(changedFields(start, reply.design));
  }

  function showProgress(reply) {
    bar.value = reply.fraction;
    if (jobs.stopping) return; // "stopping" stays until the best design so far arrives
    const stage = t(`optimize.stage.${reply.stage}`);
    label.textContent =
      reply.time_aloft_s !== undefined
        ? t('optimize.progress_best', {
            stage,
            time: reply.time_aloft_s,
            height: reply.max_height_m,
            digits: 2,
          })
        : t('optimize.progress_cost', { stage, cost: reply.cost, digits: 3 });
  }

  const jobs = createWorkerLifecycle({
    url: new URL('../../worker/optimize-worker.mjs', import.meta.url),
    onProgress: showProgress,
    onDone: apply,
    onFail: fail,
  });

  function start() {
    if (run) return;
    const design = history.committed;
    if (!design.wings.length) {
      messages.problem(t('optimize.nothing_to_optimize'));
      return;
    }
    run = { start: design };
    showRunning(true);
    label.textContent = t('optimize.starting');
    let aero;
    try {
      // the session's air model, so a learned one (Calibrate) is what the optimiser flies
      aero = bamboo ? bamboo.aeroInfo().json : undefined;
    } catch (err) {
      fail(messageOf(err));
      return;
    }
    jobs.start({
      type: 'optimize',
      design,
      aero,
      goal: goal.value,
      prefer_height: Number(prefer.value),
      inflow: inflow(),
    });
  }

  function cancel() {
    if (!run) return;
    if (jobs.cancel()) {
      // the core stops at its next report and sends the best design so far
      cancelButton.disabled = true;
      label.textContent = t('optimize.stopping');
      return;
    }
    finish();
    messages.note(t('optimize.cancelled'));
  }

  function comparing() {
    return Boolean(compare && history.current === compare.design && compare.before);
  }

  button.addEventListener('click', start);
  cancelButton.addEventListener('click', cancel);

  return {
    start,
    cancel,
    running: () => run !== null,
    worker: jobs,
    /// Whether the graph shows the flight from before (the optimized design is on screen).
    comparing,
    /// Wraps the flight graph: while the optimized design is shown, its old flight is drawn too.
    graph(inner) {
      return {
        ...inner,
        draw(flights, options) {
          const showing = comparing();
          resultBox.hidden = !(compare && history.current === compare.design);
          const withBefore =
            showing && flights.length
              ? [
                  {
                    label: t('optimize.before_flight'),
                    color: kBeforeColor,
                    dashed: true,
                    result: compare.before,
                  },
                  ...flights,
                ]
              : flights;
          inner.draw(withBefore, options);
        },
      };
    },
  };
}
