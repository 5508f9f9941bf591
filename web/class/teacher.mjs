// The teacher's page: every entry with its picture, time aloft and climb, sorted (longest
// flight first by default, with ranks), hidden or removed, exported; and the class cutting
// job (cutting-panel.mjs). The teacher key comes in the link's fragment (never sent in a
// request line or a Referer) and is kept for this tab only.
import { download } from '../app/io/files.mjs';
import { el } from '../app/views/dom.mjs';
import { t } from '../app/i18n/i18n.mjs';
import '../app/i18n/messages/classroom.mjs';
import { api } from './class-api.mjs';
import { createCuttingPanel } from './cutting-panel.mjs';
import { galleryCard } from './gallery-card.mjs';

const page = document.getElementById('teacher-page');
const kKeyStore = 'bamboo-copter.teacher-key';
const fromLink = /^#key=([A-Za-z0-9_-]+)$/.exec(location.hash)?.[1];
if (fromLink) {
  sessionStorage.setItem(kKeyStore, fromLink);
  history.replaceState(null, '', location.pathname);
}
const teacherKey = sessionStorage.getItem(kKeyStore);

const sorts = {
  flight: (a, b) => b.flight_time_s - a.flight_time_s,
  climb: (a, b) => b.climb_m - a.climb_m,
  name: (a, b) => a.name.localeCompare(b.name),
  newest: (a, b) => b.updated_ms - a.updated_ms,
};
const state = { entries: [], sort: 'flight', chosen: new Set() };
const problem = el('p', { className: 'class-problem', role: 'alert', hidden: true });
const list = el('ul', { className: 'gallery-list', id: 'teacher-entries' });
const count = el('p', { id: 'entry-count' });
const teacher = (method, path, body) => api(method, path, { teacherKey, body });

function showProblem(err) {
  problem.hidden = false;
  problem.textContent = t('classroom.problem', { reason: err.message });
}

async function act(run) {
  problem.hidden = true;
  try {
    await run();
    await load();
  } catch (err) {
    showProblem(err);
  }
}

function card(entry, rank) {
  const choose = el('input', {
    type: 'checkbox',
    className: 'entry-choose',
    checked: state.chosen.has(entry.id),
  });
  choose.setAttribute('aria-label', `${t('classroom.choose')}: ${entry.name}`);
  choose.addEventListener('change', () => {
    if (choose.checked) state.chosen.add(entry.id);
    else state.chosen.delete(entry.id);
    cutting.update(state.chosen.size);
  });
  const hide = el(
    'button',
    { type: 'button', className: 'entry-hide' },
    t(entry.hidden ? 'classroom.show' : 'classroom.hide'),
  );
  hide.addEventListener('click', () =>
    act(() => teacher('POST', `teacher/entries/${entry.id}/hidden`, { hidden: !entry.hidden })),
  );
  const remove = el('button', { type: 'button', className: 'entry-remove' }, t('classroom.remove'));
  remove.addEventListener('click', () => {
    if (confirm(t('classroom.confirmRemove', { name: entry.name })))
      act(() => teacher('DELETE', `teacher/entries/${entry.id}`));
  });
  const actions = el('div', { className: 'entry-actions' });
  actions.append(hide, remove);
  const item = galleryCard(entry, [actions]);
  item.prepend(choose, el('span', { className: 'entry-rank' }, t('classroom.rank', { rank })));
  if (entry.hidden) {
    item.classList.add('hidden-entry');
    item
      .querySelector('.design-info')
      .append(el('span', { className: 'entry-note' }, t('classroom.hiddenNote')));
  }
  return item;
}

function draw() {
  const sorted = [...state.entries].sort(sorts[state.sort]);
  list.replaceChildren(...sorted.map((entry, i) => card(entry, i + 1)));
  count.textContent = t('classroom.entries', {
    count: state.entries.length,
    hidden: state.entries.filter((e) => e.hidden).length,
  });
  cutting.update(state.chosen.size);
}

async function load() {
  const { body } = await teacher('GET', 'teacher/entries');
  state.entries = body.entries;
  const ids = new Set(body.entries.map((e) => e.id));
  for (const id of state.chosen) if (!ids.has(id)) state.chosen.delete(id);
  draw();
}

const cutting = createCuttingPanel({
  chosen: () => [...state.chosen],
  run: (options) => teacher('POST', 'teacher/cutting-job', options),
  onProblem: showProblem,
});

function tools() {
  const sort = el('select', { id: 'entry-sort' });
  for (const key of Object.keys(sorts))
    sort.append(new Option(t(`classroom.sort${key[0].toUpperCase()}${key.slice(1)}`), key));
  sort.addEventListener('change', () => {
    state.sort = sort.value;
    draw();
  });
  const sortLabel = el('label', { className: 'select-label' });
  sortLabel.append(el('span', {}, t('classroom.sort')), sort);
  const exporter = el('button', { type: 'button', id: 'teacher-export' }, t('classroom.export'));
  exporter.addEventListener('click', () =>
    act(async () => {
      const { body } = await teacher('GET', 'teacher/export');
      download('class-designs.json', JSON.stringify(body, null, 1) + '\n');
    }),
  );
  const all = el('button', { type: 'button', id: 'choose-all' }, t('classroom.chooseAll'));
  all.addEventListener('click', () => {
    for (const e of state.entries) if (!e.hidden) state.chosen.add(e.id);
    draw();
  });
  const refresh = el('button', { type: 'button', id: 'teacher-refresh' }, t('classroom.refresh'));
  refresh.addEventListener('click', () => act(() => Promise.resolve()));
  const row = el('div', { className: 'teacher-tools' });
  row.append(sortLabel, refresh, exporter, all);
  return row;
}

page.append(el('h1', {}, t('classroom.teacherTitle')), problem);
if (!teacherKey) {
  problem.hidden = false;
  problem.textContent = t('classroom.noKey');
} else {
  page.append(tools(), cutting.element, count, list);
  act(() => Promise.resolve());
}
