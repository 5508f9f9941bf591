// The teacher's cutting job: the sheet size (A4, A3, Letter or a custom laser bed), the
// paper of the build sheets, a preview of the packed sheets and the zip of everything.
import { download } from '../app/io/files.mjs';
import { el } from '../app/views/dom.mjs';
import { t } from '../app/i18n/i18n.mjs';
import '../app/i18n/messages/classroom.mjs';

/// parts: { chosen() -> [entry id], run(options) -> Promise<{ body }>, onProblem(err) }.
/// Returns { element, update(count) }.
export function createCuttingPanel({ chosen, run, onProblem }) {
  const sheet = el('select', { id: 'cut-sheet' });
  for (const [value, label] of [
    ['a4', 'A4 (210 × 297 mm)'],
    ['a3', 'A3 (297 × 420 mm)'],
    ['letter', 'Letter (8.5 × 11 in)'],
    ['custom', t('classroom.sheetCustom')],
  ])
    sheet.append(new Option(label, value));
  const width = el('input', { type: 'number', id: 'cut-width', min: 50, max: 3000, value: 600 });
  const height = el('input', { type: 'number', id: 'cut-height', min: 50, max: 3000, value: 400 });
  const paper = el('select', { id: 'cut-paper' });
  paper.append(new Option('A4', 'a4'), new Option('Letter', 'letter'));
  const labelled = (text, input) => {
    const label = el('label', { className: 'select-label' });
    label.append(el('span', {}, text), input);
    return label;
  };
  const bed = el('span', { className: 'cut-bed', hidden: true });
  bed.append(labelled(t('classroom.width'), width), labelled(t('classroom.height'), height));
  sheet.addEventListener('change', () => {
    bed.hidden = sheet.value !== 'custom';
  });
  const preview = el('button', { type: 'button', id: 'cut-preview' }, t('classroom.cutPreview'));
  const make = el('button', { type: 'button', id: 'cut-run', className: 'primary' });
  const report = el('p', { className: 'cut-report', id: 'cut-report', hidden: true });
  const sheets = el('div', { className: 'cut-sheets', id: 'cut-sheets' });
  const fields = el('fieldset');
  fields.append(
    el('legend', {}, t('classroom.cutTitle')),
    labelled(t('classroom.sheet'), sheet),
    bed,
    labelled(t('classroom.paper'), paper),
    preview,
    make,
  );
  const element = el('section', { className: 'teacher-tools', id: 'cutting-panel' });
  element.append(el('p', { className: 'hint' }, t('classroom.cutHint')), fields, report, sheets);

  const options = (format) => ({
    ids: chosen(),
    sheet: sheet.value,
    width_mm: Number(width.value),
    height_mm: Number(height.value),
    paper: paper.value,
    format,
  });

  function showReport(r) {
    report.hidden = false;
    let text = t('classroom.cutReport', {
      pieces: r.pieces,
      entries: r.entries,
      sheets: r.sheet_count,
      use: (100 * r.material_use).toFixed(0),
      seconds: (r.time_ms / 1000).toFixed(1),
      gap: r.gap_mm,
    });
    if (r.problems?.length) text += ` ${t('classroom.cutProblems', { list: r.problems.join('; ') })}`;
    report.textContent = text;
  }

  async function go(format) {
    if (chosen().length === 0) return onProblem(new Error(t('classroom.cutNone')));
    preview.disabled = make.disabled = true;
    try {
      const { body } = await run(options(format));
      if (format === 'json') {
        showReport(body);
        // the sheets as images: an SVG in an <img> runs no script
        for (const img of sheets.querySelectorAll('img')) URL.revokeObjectURL(img.src);
        // a hairline vanishes at preview size: the preview draws the cut lines wider
        const visible = (svg) => svg.replace('stroke-width="0.01"', 'stroke-width="0.6"');
        sheets.replaceChildren(
          ...body.sheets.map((svg, i) =>
            el('img', {
              src: URL.createObjectURL(new Blob([visible(svg)], { type: 'image/svg+xml' })),
              alt: t('classroom.sheetAlt', { n: i + 1, total: body.sheets.length }),
              className: 'cut-sheet',
            }),
          ),
        );
      } else {
        download('class-cutting-job.zip', body, 'application/zip');
        report.hidden = false;
        report.textContent = t('classroom.cutSaved');
      }
    } catch (err) {
      onProblem(err);
    } finally {
      preview.disabled = make.disabled = false;
    }
  }
  preview.addEventListener('click', () => go('json'));
  make.addEventListener('click', () => go('zip'));

  return {
    element,
    update(count) {
      make.textContent = t('classroom.cutRun', { count });
    },
  };
}
