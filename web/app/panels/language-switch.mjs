// The toolbar's language switch: a menu of the languages the app speaks, each in its own
// words. The choice is remembered in this browser (i18n.setLanguage).
import { el } from '../views/dom.mjs';
import { kLanguages, language, setLanguage, translated } from '../i18n/i18n.mjs';
import '../i18n/messages/app.mjs';

/** Puts the switch into `slot`; choosing a language calls i18n.setLanguage. */
export function createLanguageSwitch(slot) {
  const select = el('select', { id: 'language' });
  translated(select, { 'aria-label': 'app.language', title: 'app.language' });
  for (const { lang, name } of kLanguages) {
    const option = new Option(name, lang, false, lang === language());
    option.lang = lang; // a screen reader reads 日本語 in Japanese
    select.append(option);
  }
  select.addEventListener('change', () => setLanguage(select.value));
  slot.append(select);
  return select;
}
