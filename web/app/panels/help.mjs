// Help that a finger can open (hover titles never show on a touch screen): a Help button in
// the toolbar opens a dialog that says in a few words what each part does, and it can start
// the guided first copter again (web/app/panels/guide.mjs).
import { el } from '../views/dom.mjs';
import { translated } from '../i18n/i18n.mjs';
import '../i18n/messages/help.mjs';

const kTopics = ['draw', 'turn', 'make', 'size', 'optimize', 'export', 'fly', 'language'];

/** Puts the Help button into `slot`; `onGuide()` starts the guided first copter again. */
export function createHelp(slot, { onGuide }) {
  const button = translated(el('button', { type: 'button', id: 'help' }), { text: 'help.button' });
  button.setAttribute('aria-haspopup', 'dialog');
  const dialog = el('dialog', { id: 'help-dialog', className: 'help-dialog' });
  dialog.setAttribute('aria-labelledby', 'help-title');
  const title = translated(el('h2', { id: 'help-title' }), { text: 'help.title' });
  const list = el('dl', { className: 'help-list' });
  for (const topic of kTopics) {
    list.append(
      translated(el('dt'), { text: `help.${topic}` }),
      translated(el('dd'), { text: `help.${topic}Text` }),
    );
  }
  const guide = translated(el('button', { type: 'button', id: 'help-guide', className: 'primary' }), {
    text: 'help.guide',
  });
  const close = translated(el('button', { type: 'button', id: 'help-close' }), { text: 'help.close' });
  const row = el('div', { className: 'button-row' });
  row.append(guide, close);
  dialog.append(title, list, row);
  document.body.append(dialog);
  slot.append(button);

  button.addEventListener('click', () => dialog.showModal());
  close.addEventListener('click', () => dialog.close());
  guide.addEventListener('click', () => {
    dialog.close();
    onGuide();
  });
  return { open: () => dialog.showModal(), close: () => dialog.close() };
}
