// "How you launch it": the spin (in turns a second, with rad/s and rpm beside it), the
// height and the tilt of the launch, with two presets for a hand spin. Saved in the design
// as its optional `launch` object {spin_rad_s, height_m, tilt_deg} (docs: the design file),
// so it is undoable like any edit; without it the core flies the paper's launch.
import { setField } from '../state/design-ops.mjs';
import { el, setText } from '../views/dom.mjs';
import { formatNumber, language, t, translated } from '../i18n/i18n.mjs';
import '../i18n/messages/launch.mjs';
import { createNumberControl } from './number-control.mjs';

const kTwoPi = 2 * Math.PI;
export const kPaperLaunch = Object.freeze({ spin_rad_s: 160, height_m: 1.5, tilt_deg: 5 });
const kPresets = { gentle: 15, strong: 30 }; // turns a second of a hand spin

const launchOf = (design) => ({ ...kPaperLaunch, ...(design.launch ?? {}) });

/// `app`: committed() -> design, preview(design), commit(design). Returns { show(design) }.
export function createLaunchControl(slot, app) {
  const box = el('details', { id: 'launch', className: 'launch' });
  const summary = el('summary');
  const controls = el('div', { className: 'launch-controls' });
  const rates = el('p', { className: 'muted launch-rates', id: 'launch-rates' });
  const presets = el('div', { className: 'button-row' });
  box.append(summary, controls, rates, presets);
  slot.append(box);

  const edit = (key) => (d, v) => setField(d, ['launch'], { ...launchOf(d), [key]: v });
  const control = (key, options) =>
    createNumberControl(controls, {
      ...options,
      onPreview: (v) => app.preview(edit(key)(app.committed(), v)),
      onCommit: (v) => app.commit(edit(key)(app.committed(), v)),
    });
  const spin = control('spin_rad_s', {
    label: 'launch.spin',
    unit: 'units.turnsPerSecond',
    min: 5,
    max: 50,
    step: 0.5,
    toShown: (w) => w / kTwoPi,
    fromShown: (turns) => turns * kTwoPi,
  });
  const height = control('height_m', {
    label: 'launch.height',
    unit: 'units.m',
    min: 0.3,
    max: 3,
    step: 0.1,
  });
  const tilt = control('tilt_deg', { label: 'launch.tilt', unit: 'units.deg', min: 0, max: 30, step: 1 });
  for (const [name, turns] of Object.entries(kPresets)) {
    const button = translated(el('button', { type: 'button', id: `launch-${name}` }), {
      text: `launch.${name}`,
    });
    button.addEventListener('click', () => app.commit(edit('spin_rad_s')(app.committed(), turns * kTwoPi)));
    presets.append(button);
  }

  let shown = null; // { launch, language } of the words on screen
  return {
    show(design) {
      // an edit of anything else (each frame of a wing's drag) shares the launch object
      if (shown && shown.launch === design.launch && shown.language === language()) return;
      shown = { launch: design.launch, language: language() };
      const launch = launchOf(design);
      spin.set(launch.spin_rad_s);
      height.set(launch.height_m);
      tilt.set(launch.tilt_deg);
      const turns = launch.spin_rad_s / kTwoPi;
      setText(
        summary,
        t('launch.summary', {
          height: formatNumber(launch.height_m, 1),
          turns: formatNumber(turns, 0),
          tilt: formatNumber(launch.tilt_deg, 0),
        }),
      );
      setText(
        rates,
        t('launch.rates', {
          rad_s: formatNumber(launch.spin_rad_s, 0),
          rpm: formatNumber(turns * 60, 0),
        }),
      );
    },
  };
}
