// The Share button: a link that opens a copy of the design (share-link.mjs) and its QR code
// for a tablet to scan. The QR encoder (the qrcode package, bundled by
// scripts/vendor-qrcode.mjs) is loaded only when the dialog first opens.
import { el, svgEl } from '../views/dom.mjs';
import { designText, download, fileNameFor } from '../io/files.mjs';
import { t, translated } from '../i18n/i18n.mjs';
import '../i18n/messages/designs.mjs';
import { kMaxLinkChars, shareLink } from '../io/share-link.mjs';

const kQrcodeUrl = new URL('../../vendor/qrcode.mjs', import.meta.url).href;

/// The QR code of `text` as an <svg> (one path of dark modules, a four-module quiet zone).
export async function qrSvg(text, size_px = 220) {
  const { create } = await import(kQrcodeUrl);
  const { modules } = create(text, { errorCorrectionLevel: 'L' });
  const n = modules.size;
  let d = '';
  for (let row = 0; row < n; row++) {
    for (let col = 0; col < n; col++) if (modules.data[row * n + col]) d += `M${col + 4} ${row + 4}h1v1h-1z`;
  }
  const svg = svgEl('svg', {
    viewBox: `0 0 ${n + 8} ${n + 8}`,
    width: size_px,
    height: size_px,
    role: 'img',
    class: 'qr-code',
  });
  translated(svg, { 'aria-label': 'share.qrLabel' });
  svg.append(
    svgEl('rect', { width: n + 8, height: n + 8, fill: '#fff' }),
    svgEl('path', { d, fill: '#000' }),
  );
  return svg;
}

/// parts: { slot (element), history, messages }. Returns { show() }.
export function createShare({ slot, history, messages }) {
  const button = translated(el('button', { type: 'button', id: 'share' }), {
    text: 'share.button',
    title: 'share.buttonTitle',
  });
  const dialog = el('dialog', { id: 'share-dialog', className: 'share-dialog' });
  dialog.setAttribute('aria-labelledby', 'share-title');
  slot.append(button, dialog);
  button.addEventListener('click', () => show());

  async function show() {
    const design = history.committed;
    const link = shareLink(design, location.href);
    if (!link.fits) {
      messages.problem(t('share.tooBig', { chars: link.chars, max: kMaxLinkChars }), [
        { label: t('designs.saveFile'), run: () => download(fileNameFor(design), designText(design)) },
      ]);
      return;
    }
    const field = el('input', { type: 'text', id: 'share-link', readOnly: true, value: link.url });
    translated(field, { 'aria-label': 'share.title' });
    field.addEventListener('focus', () => field.select());
    const copy = translated(el('button', { type: 'button', id: 'share-copy', className: 'primary' }), {
      text: 'share.copy',
    });
    copy.addEventListener('click', async () => {
      try {
        await navigator.clipboard.writeText(link.url);
        messages.note(t('share.copied'));
      } catch {
        field.focus();
        messages.problem(t('share.copyFailed'));
      }
    });
    const close = translated(el('button', { type: 'button', className: 'dialog-close' }), {
      text: 'share.close',
    });
    close.addEventListener('click', () => dialog.close());
    const head = el('div', { className: 'dialog-head' });
    head.append(translated(el('h2', { id: 'share-title' }), { text: 'share.title' }), close);
    const row = el('div', { className: 'button-row' });
    row.append(field, copy);
    const qrBox = el('div', { className: 'qr-box' });
    dialog.replaceChildren(
      head,
      translated(el('p', { className: 'hint' }), { text: 'share.hint' }),
      row,
      qrBox,
    );
    if (!dialog.open) dialog.showModal();
    try {
      qrBox.append(await qrSvg(link.url));
    } catch (err) {
      qrBox.append(el('p', { className: 'hint' }, err.message));
    }
  }

  return { show };
}
