// The air the flights fly in (Materials): the rotor's wake (our model, the default) or the
// paper's still air (eqs. 2-4 without the downwash), so that the paper can be reproduced.
// A setting of this browser, not of the design: remembered in localStorage.
import { el } from '../views/dom.mjs';
import { translated } from '../i18n/i18n.mjs';
import '../i18n/messages/panel.mjs';

const kKey = 'bamboo-copter.paper-air.v1';

function remembered() {
  try {
    return localStorage.getItem(kKey) === '1';
  } catch {
    return false; // storage refused (private mode): the default air
  }
}

/// A checkbox in `parent`; `onChange(inflow)` after the user flips it. Returns { inflow() }:
/// false while the paper's still air is chosen.
export function createAirChoice(parent, onChange) {
  const box = el('input', { type: 'checkbox', id: 'paper-air', checked: remembered() });
  const label = el('label', { className: 'check-field' });
  label.append(box, translated(el('span'), { text: 'panel.paperAir' }));
  const hint = translated(el('p', { className: 'control-hint' }), { text: 'panel.paperAirHint' });
  parent.append(label, hint);
  box.addEventListener('change', () => {
    try {
      localStorage.setItem(kKey, box.checked ? '1' : '0');
    } catch {
      // not kept for next time; it still holds for this visit
    }
    onChange(!box.checked);
  });
  return { inflow: () => !box.checked };
}
