// The class cutting job, for the teacher's chosen entries: one zip with the laser sheets
// (every child's wings nested by the core, bamboo.classCutting), one build sheet per child
// (one file per page when a child's wings need several)
// and one joint STL per child (the core's joint plan through manifold-3d, web/lib/joint.mjs).
// File names inside the zip come from the entry id and a slug of the name; nothing from a
// request names a file on disk.
import { zipSync } from 'fflate';

import { jointMesh, loadManifold, toBinaryStl } from '../../web/lib/joint.mjs';
import { HttpError } from './http-json.mjs';

/// Sheet sizes the teacher can pick (mm, portrait), and the limits of a custom laser bed.
export const kSheets = { a4: [210, 297], a3: [297, 420], letter: [215.9, 279.4] };
const kBed_mm = [50, 3000];

function slug(text) {
  return (
    String(text)
      .normalize('NFKD')
      .toLowerCase()
      .replace(/[^a-z0-9]+/g, '-')
      .replace(/^-+|-+$/g, '')
      .slice(0, 40) || 'child'
  );
}

function sheetSize({ sheet = 'a4', width_mm, height_mm }) {
  if (sheet === 'custom') {
    for (const [field, value] of [
      ['width_mm', width_mm],
      ['height_mm', height_mm],
    ]) {
      if (!Number.isFinite(value) || value < kBed_mm[0] || value > kBed_mm[1]) {
        throw new HttpError(400, `${field}: a laser bed from ${kBed_mm[0]} to ${kBed_mm[1]} mm`);
      }
    }
    return [width_mm, height_mm];
  }
  if (!kSheets[sheet]) throw new HttpError(400, `sheet: one of ${Object.keys(kSheets).join(', ')} or custom`);
  return kSheets[sheet];
}

/// (bamboo) -> (entries, options) -> { body: zip Buffer, headers } for scripts/classroom/api.mjs,
/// or with options.format 'json' the report with the sheets' SVG text (the teacher's preview).
export function createCuttingJob(bamboo) {
  let manifold = null;
  return async (entries, options) => {
    const started = performance.now();
    const [width, height] = sheetSize(options);
    // build sheets on the teacher's sheet where it is paper a printer takes, else A4
    const paper = options.sheet === 'letter' ? 'letter' : 'a4';
    let job;
    try {
      job = bamboo.classCutting(
        entries.map((e) => ({ name: e.name, design: e.design })),
        { sheet_width_mm: width, sheet_height_mm: height },
      );
    } catch (err) {
      throw new HttpError(400, err.message);
    }
    const summary = {
      entries: entries.length,
      pieces: job.pieces.length,
      sheet_count: job.sheet_count,
      sheet_mm: [width, height],
      gap_mm: job.gap_mm,
      margin_mm: job.margin_mm,
      material_use: job.material_use,
    };
    // the preview: the laser sheets only
    if (options.format === 'json') {
      return {
        ...summary,
        problems: [],
        time_ms: Math.round(performance.now() - started),
        sheets: job.sheets,
        placed: job.pieces,
      };
    }
    manifold ??= loadManifold();
    const wasm = await manifold;
    const files = {};
    job.sheets.forEach((svg, i) => {
      files[`laser/sheet-${i + 1}-of-${job.sheet_count}.svg`] = new TextEncoder().encode(svg);
    });
    const problems = [];
    for (const e of entries) {
      const base = `${String(e.id).padStart(3, '0')}-${slug(e.name)}`;
      try {
        const { pages } = bamboo.buildSheet(e.design, { paper });
        pages.forEach((svg, i) => {
          const page = pages.length === 1 ? '' : `-page-${i + 1}-of-${pages.length}`;
          files[`build-sheets/${base}${page}.svg`] = new TextEncoder().encode(svg);
        });
        files[`joints/${base}-joint.stl`] = toBinaryStl(
          jointMesh(wasm, bamboo.jointPlan(e.design)),
          `${e.name} joint`,
        );
      } catch (err) {
        problems.push(`${e.name}: ${err.message}`);
      }
    }
    const report = {
      ...summary,
      problems,
      time_ms: Math.round(performance.now() - started),
      placed: job.pieces.map(({ label, sheet, rotation_deg }) => ({ label, sheet: sheet + 1, rotation_deg })),
    };
    files['report.json'] = new TextEncoder().encode(JSON.stringify(report, null, 1) + '\n');
    return {
      body: Buffer.from(zipSync(files, { level: 6 })),
      headers: {
        'Content-Type': 'application/zip',
        'Content-Disposition': 'attachment; filename="class-cutting-job.zip"',
        'X-Cutting-Report': encodeURIComponent(
          JSON.stringify({
            sheet_count: job.sheet_count,
            material_use: job.material_use,
            pieces: job.pieces.length,
            problems: problems.length,
            time_ms: report.time_ms,
          }),
        ),
      },
    };
  };
}
