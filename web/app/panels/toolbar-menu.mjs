// On a phone the toolbar's groups fold behind one Menu button (web/devices.css shows it
// below 600 px); pressing it opens or closes them. Elsewhere the button stays hidden.
import { el } from '../views/dom.mjs';
import { translated } from '../i18n/i18n.mjs';
import '../i18n/messages/app.mjs';

/** Adds the Menu button to `toolbar` (after its title). */
export function createToolbarMenu(toolbar) {
  const button = translated(el('button', { type: 'button', id: 'toolbar-menu', className: 'toolbar-menu' }), {
    text: 'app.menu',
  });
  button.setAttribute('aria-expanded', 'false');
  const setOpen = (open) => {
    toolbar.classList.toggle('menu-open', open);
    button.setAttribute('aria-expanded', String(open));
  };
  button.addEventListener('click', () => setOpen(!toolbar.classList.contains('menu-open')));
  toolbar.addEventListener('keydown', (event) => {
    if (event.key === 'Escape' && toolbar.classList.contains('menu-open')) {
      setOpen(false);
      button.focus();
    }
  });
  // a chosen example is what the child wants to see: the menu folds away
  toolbar.addEventListener('change', (event) => {
    if (event.target.id === 'examples') setOpen(false);
  });
  toolbar.querySelector('h1').after(button);
  return { setOpen };
}
