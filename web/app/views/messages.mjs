// The visible message area (role=alert): problems stay until dismissed or replaced,
// short notes fade on their own. A message leads with plain words; the precise detail (the
// core's own text) sits under a "Details" line for whoever needs it.
import { el } from './dom.mjs';
import { t } from '../i18n/i18n.mjs';
import '../i18n/messages/app.mjs';

export function createMessages(element) {
  let timer = 0;

  function show(kind, text, actions = [], details = '') {
    clearTimeout(timer);
    element.replaceChildren();
    element.dataset.kind = kind;
    element.hidden = false;
    const body = el('div', { className: 'message-body' });
    // several sentences (an array) stay separate nodes, each one message of the catalogue
    const words = el('span', { className: 'message-text' });
    for (const sentence of [text].flat()) {
      if (words.childNodes.length) words.append(' ');
      words.append(el('span', {}, sentence));
    }
    body.append(words);
    if (details) {
      const more = el('details', { className: 'message-details' });
      more.append(el('summary', {}, t('app.details')), el('code', {}, details));
      body.append(more);
    }
    element.append(body);
    for (const { label, run } of actions) {
      const button = el('button', { type: 'button' }, label);
      button.addEventListener('click', run);
      element.append(button);
    }
    const close = el('button', { type: 'button', className: 'message-close' }, t('app.close'));
    close.setAttribute('aria-label', t('app.closeLabel'));
    close.addEventListener('click', clear);
    element.append(close);
    if (kind === 'note') timer = setTimeout(clear, 5000);
  }

  function clear() {
    clearTimeout(timer);
    element.hidden = true;
    element.replaceChildren();
    delete element.dataset.kind;
  }

  return {
    /// A problem that stays: `text` (a sentence, or an array of them) in plain words,
    /// `details` the precise (technical) text.
    problem: (text, actions, details) => show('problem', text, actions, details),
    note: (text, actions) => show('note', text, actions),
    clear,
    get text() {
      return element.hidden ? '' : (element.querySelector('.message-text')?.textContent ?? '');
    },
    get details() {
      return element.hidden ? '' : (element.querySelector('.message-details code')?.textContent ?? '');
    },
    get kind() {
      return element.hidden ? '' : element.dataset.kind;
    },
  };
}
