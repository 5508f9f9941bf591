// Keeps every view in step with the design without ever making the page wait for the
// simulator. On each change (at most once per animation frame) the top view, the 3D view and
// the panel follow at once; the flight is asked of two workers (web/app/sim/live-lane.mjs): a
// coarse one (web/app/sim/coarse-flight.mjs) answers first, and once the design has stayed put
// for kRefineDelay_ms the full flight replaces it. Every edit gets a sequence number and an
// answer is shown only if it is newer than what is on the graph (a full answer beats the
// coarse one of the same edit), so nothing appears out of order. While a gesture is under
// way the flight of the design before it stays on the graph as a pale "before" line.
import { kCoarseOptions, coarseDesign } from './coarse-flight.mjs';
import { roughFrom_s } from './flight-validity.mjs';
import { t } from '../i18n/i18n.mjs';
import { createLane } from './live-lane.mjs';
import '../i18n/messages/flight.mjs';
import '../i18n/messages/live.mjs';
import { designToTop } from '../geometry/top-view.mjs';
import { setText } from '../views/dom.mjs';

const kTimingWindow = 400;
const kTraceWindow = 4000;
const kRefineDelay_ms = 120; // a drag that rests this long gets its full flight
const kRank = { coarse: 0, full: 1 };

// what the flight's end means, in words a child understands
function endingText(result, time) {
  if (result.end_reason === 'landed') return t('flight.endLanded', { time });
  return t('flight.endStillFlying', { time });
}

function summaryText(design, result) {
  if (!result) return '';
  if (design.wings.length === 0) return t('flight.bareStick');
  const time = t('flight.seconds', { t_s: result.flight_time_s, digits: 2 });
  const tipping = result.failed
    ? t('flight.tipsOver', { time: t('flight.seconds', { t_s: result.failure_time_s, digits: 2 }) })
    : t('flight.upright');
  const rough = roughFrom_s(result);
  const roughNote =
    rough === null
      ? ''
      : ` ${t(`live.roughNote.${result.model_limit}`, { time: t('flight.seconds', { t_s: rough, digits: 2 }) })}`;
  return (
    t('flight.summary', {
      tipping,
      ending: endingText(result, time),
      height_m: result.max_height_m,
      digits: 2,
    }) + roughNote
  );
}

// one worker lane for the coarse flights while editing and one for the full ones
function createLanes(handlers) {
  return { coarse: createLane(handlers), full: createLane(handlers) };
}

/// `parts`: { bamboo, graph, view3d, editor, panel, summary (element), verdict (optional),
/// inflow() -> false for the paper's still air (optional), state() -> { current, committed,
/// selected } }. Returns { request(), updateNow(), setView3D(v), refresh(), last,
/// shown, settled(), retell(), graphRenders(), graphAxesRenders(), timings, trace, updates }.
export function createLive(parts) {
  const { bamboo, graph, editor, panel, summary } = parts;
  let { view3d } = parts;
  let answers = new WeakMap(); // design -> { coarse, full }: { mass, result, problem }
  // for the benchmark: main-thread ms of each edit and answer shown, each view's share of it
  // (parts: { view3d, topView, panel, graph, verdict }) and an answer's ms from its edit
  const timings = []; // { kind: 'edit' | 'answer', seq, main_ms, parts, quality?, latency_ms?, samples? }
  const trace = []; // { kind: 'edit' | 'send' | 'drop' | 'show' | 'late', seq, quality }
  let frame = 0;
  let refineTimer = 0;
  let seq = 0;
  let editDesign = null; // the design of the latest edit
  let editStarted_ms = 0;
  let shownRank = { seq: -1, rank: -1 };
  let problem = '';
  // the default air model's text: a session whose model equals it is sent null instead
  const defaultAero = bamboo ? bamboo.aeroInfo().json : null;
  const live = {
    last: null, // the latest full flight shown: { design, mass, result, problem }
    shown: null, // what the graph shows: { design, quality, seq, mass, result, problem }
    timings,
    trace,
    updates: 0,
  };

  const record = (kind, seqOf, quality) => {
    trace.push({ kind, seq: seqOf, quality });
    if (trace.length > kTraceWindow) trace.shift();
  };
  const time = (entry) => {
    timings.push(entry);
    if (timings.length > kTimingWindow) timings.shift();
  };
  const lanes = createLanes({
    onReply: (reply, job) => arrived(reply, job),
    onProblem: (message) => {
      problem = t('live.stopped', { problem: message });
      summary.textContent = problem;
    },
    trace: (kind, job) => record(kind, job.seq, job.quality),
  });

  // the best answer known for `design`: the full one, else the coarse one
  const best = (design) => {
    const a = answers.get(design);
    return a?.full ? { ...a.full, quality: 'full' } : a?.coarse ? { ...a.coarse, quality: 'coarse' } : null;
  };

  function drawGraph() {
    timed('graph', drawGraphNow);
  }

  function drawGraphNow() {
    const { current, committed } = parts.state();
    const shown = live.shown;
    const flights = [];
    if (current !== committed) {
      const before = best(committed);
      if (before?.result)
        flights.push({ label: t('flight.before'), color: '#8a96a3', dashed: true, result: before.result });
    }
    // a bare stick has no flight worth a graph: the graph asks for a wing instead
    const pending = !shown || shown.design !== current || shown.quality !== 'full';
    if (shown?.result && shown.design.wings.length) {
      flights.push({ label: t('flight.thisDesign'), result: shown.result, pending });
    }
    const cannotFly = shown?.problem && shown.design === current;
    graph.draw(flights, {
      emptyMessage: t(cannotFly ? 'flight.cannotFly' : 'flight.drawAWing'),
      refining: pending && Boolean(bamboo) && current.wings.length > 0 ? t('live.refining') : '',
    });
  }

  let panelShown = {};
  const samePanel = (a, b) => a.design === b.design && a.selected === b.selected && a.mass_kg === b.mass_kg;

  // for the benchmark: the main thread's ms of each view in the entry being timed
  let partsOf = {};
  const timed = (part, draw) => {
    const started = performance.now();
    draw();
    partsOf[part] = (partsOf[part] ?? 0) + performance.now() - started;
  };

  // the views that follow the design itself, drawn at once; the mass may be a step behind
  function showDesign(current, selected) {
    const mass = best(current)?.mass ?? live.shown?.mass ?? null;
    if (mass) timed('view3d', () => view3d.setDesign(current, mass));
    const com = mass ? designToTop(mass.center_of_mass_m) : null;
    timed('topView', () => editor.show({ design: current, selected, com }));
    // the panel shows the design, the chosen wing and the mass: an answer that brings the mass
    // it already shows (the full flight after the coarse one) leaves it as it is
    const panelNext = { design: current, selected, mass_kg: mass?.mass_kg };
    if (!samePanel(panelShown, panelNext)) timed('panel', () => panel.show(current, mass));
    panelShown = panelNext;
  }

  function show(design, answer, quality, seqOf) {
    live.shown = { design, quality, seq: seqOf, ...answer };
    shownRank = { seq: seqOf, rank: kRank[quality] };
    if (quality === 'full') live.last = { design, ...answer };
    record('show', seqOf, quality);
    const { current, selected } = parts.state();
    drawGraph();
    if (design === current) {
      showDesign(current, selected);
      timed('verdict', () => {
        setText(
          summary,
          answer.problem
            ? t('flight.cannotFlyBecause', { problem: answer.problem })
            : problem || summaryText(design, answer.result),
        );
        parts.verdict?.show(design, answer.result, answer.mass);
      });
    }
    live.updates++;
  }

  function arrived(reply, job) {
    const started = performance.now();
    const answer = { mass: reply.mass, result: reply.result, problem: reply.problem };
    const slot = answers.get(job.target) ?? {};
    slot[job.quality] = answer;
    answers.set(job.target, slot);
    problem = '';
    const newer =
      job.seq > shownRank.seq || (job.seq === shownRank.seq && kRank[job.quality] > shownRank.rank);
    if (!newer) {
      record('late', job.seq, job.quality);
      return;
    }
    partsOf = {};
    show(job.target, answer, job.quality, job.seq);
    time({
      parts: partsOf,
      kind: 'answer',
      seq: job.seq,
      quality: job.quality,
      main_ms: performance.now() - started,
      latency_ms: performance.now() - job.requested_ms,
      simulate_ms: reply.simulate_ms,
      samples: reply.result?.t.length ?? 0,
    });
  }

  function ask(quality, design, seqOf) {
    const target = quality === 'coarse' ? coarseDesign(design) : design;
    // the paper's still air (Materials) flies without the wake
    const air = parts.inflow?.() === false ? { inflow: false } : {};
    const options = { ...(quality === 'coarse' ? kCoarseOptions : {}), ...air };
    lanes[quality].request({
      seq: seqOf,
      quality,
      target: design,
      design: JSON.stringify(target),
      options,
      requested_ms: editStarted_ms,
    });
  }

  function refineLater(design, seqOf) {
    clearTimeout(refineTimer);
    refineTimer = setTimeout(() => {
      refineTimer = 0;
      if (parts.state().current === design && !answers.get(design)?.full) ask('full', design, seqOf);
    }, kRefineDelay_ms);
  }

  function updateNow() {
    cancelAnimationFrame(frame);
    frame = 0;
    const started = performance.now();
    partsOf = {};
    const { current, selected } = parts.state();
    if (current !== editDesign) {
      editDesign = current;
      editStarted_ms = started;
      seq++;
      record('edit', seq, '');
      const known = best(current);
      if (known) show(current, known, known.quality, seq);
      if (bamboo && known?.quality !== 'full') {
        if (!known) ask('coarse', current, seq);
        refineLater(current, seq);
      }
    }
    showDesign(current, selected);
    // the graph redraws only if what it shows changed: the "before" line after a gesture,
    // or the mark that says the flight on it is being refined
    drawGraph();
    time({ kind: 'edit', seq, main_ms: performance.now() - started, parts: partsOf });
  }

  live.request = () => {
    if (!frame) frame = requestAnimationFrame(updateNow);
  };
  /// True when the graph shows the full flight of the design being edited.
  live.settled = () => live.shown?.design === parts.state().current && live.shown.quality === 'full';
  /// Swaps in the 3D view once it has loaded.
  live.setView3D = (next) => {
    view3d = next;
    if (live.last?.mass) view3d.setDesign(live.last.design, live.last.mass);
  };
  live.updateNow = updateNow;
  /// Tells the flight on the graph again (after a language switch).
  live.retell = () => {
    panelShown = {}; // its words too
    if (live.shown) show(live.shown.design, live.shown, live.shown.quality, live.shown.seq);
  };
  /// How often the graph really drew (for the tests of "redraw only what changed").
  live.graphRenders = () => graph.renderCount?.() ?? 0;
  /// How often the graph drew its axes again (they are kept while only the flights change).
  live.graphAxesRenders = () => graph.axesRenderCount?.() ?? 0;
  /// Forgets every flight and flies again: the air (the coefficient model, or the wake on or
  /// off) has changed.
  live.refresh = () => {
    const json = bamboo.aeroInfo().json;
    for (const lane of Object.values(lanes)) lane.setAero(json === defaultAero ? null : json);
    answers = new WeakMap();
    editDesign = null;
    live.last = null; // flown in the old air: not the flight of this design any more
    live.request();
  };
  return live;
}
