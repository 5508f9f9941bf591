// Opening and saving design files, drag-and-drop, and the examples menu.
import { el } from '../views/dom.mjs';
import { t } from '../i18n/i18n.mjs';
import '../i18n/messages/app.mjs';

/// NAME.bamboo.json from a design's name: its letters and digits in any script (竹とんぼ
/// stays 竹とんぼ), everything else a dash. NFKC turns full-width letters into plain ones.
export function fileNameFor(design) {
  const slug = String(design.name ?? '')
    .normalize('NFKC')
    .toLowerCase()
    .replace(/[^\p{L}\p{M}\p{N}]+/gu, '-')
    .replace(/^-+|-+$/g, '')
    .slice(0, 60);
  return `${slug || 'bamboo-copter'}.bamboo.json`;
}

/// Offers `text` to the user as a downloaded file.
export function download(fileName, text, type = 'application/json') {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const link = el('a', { href: url, download: fileName });
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

export function designText(design) {
  return JSON.stringify(design, null, 2) + '\n';
}

const kMaxFileBytes = 1 << 20; // the core refuses more, docs/formats.md

/// Reads a File the user picked or dropped; rejects in plain words.
export async function readDesignFile(file) {
  if (file.size > kMaxFileBytes) throw new Error(t('app.fileTooBig', { name: file.name }));
  return await file.text();
}

/// Calls `onFile(file)` for a file dropped anywhere on `target`; shows a drop hint meanwhile.
export function acceptDrops(target, onFile) {
  let depth = 0;
  const hasFiles = (event) => [...(event.dataTransfer?.types ?? [])].includes('Files');
  target.addEventListener('dragenter', (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    depth++;
    target.classList.add('dropping');
  });
  target.addEventListener('dragover', (event) => {
    if (hasFiles(event)) event.preventDefault();
  });
  target.addEventListener('dragleave', () => {
    depth = Math.max(0, depth - 1);
    if (depth === 0) target.classList.remove('dropping');
  });
  target.addEventListener('drop', (event) => {
    if (!hasFiles(event)) return;
    event.preventDefault();
    depth = 0;
    target.classList.remove('dropping');
    const file = event.dataTransfer.files[0];
    if (file) onFile(file);
  });
}

/// The examples list from data/designs/index.json: [{ file, name, group }]. Failures
/// reject with the technical detail; the caller leads with plain words.
export async function fetchExamples(baseUrl) {
  const response = await fetch(new URL('designs/index.json', baseUrl));
  if (!response.ok) throw new Error(`designs/index.json: the server answered ${response.status}`);
  const index = await response.json();
  return index.designs ?? [];
}

export async function fetchExampleText(baseUrl, file) {
  const response = await fetch(new URL(`designs/${file}`, baseUrl));
  if (!response.ok) throw new Error(`designs/${file}: the server answered ${response.status}`);
  return await response.text();
}
