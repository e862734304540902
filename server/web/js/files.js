// Choosing files to hand in: by the file dialog or by dropping them, several at once, each
// checked against the server's limits (GET /api/v1/me `limits`) before anything is sent, so a
// file that would be refused is refused here, in words, with nothing lost of the others.
import { h, fill, uid } from './dom.js';
import { t, bytes } from './i18n.js';

const COMPILED = ['.exe', '.obj', '.o', '.dll', '.lib', '.pdb', '.ilk', '.pch', '.class'];

function kindOf(name, extensions) {
  const lower = name.toLowerCase();
  return extensions.find((e) => lower.endsWith(e.toLowerCase())) || null;
}

// Why a file cannot go (in words), or '' when it can.
export function refusal(file, limits) {
  const name = file.name;
  // The server takes names of letters, digits, '.', '_' and '-' only (not starting with '.' or
  // '-', no '..'); say so before the upload.
  if (!/^[A-Za-z0-9_][A-Za-z0-9._-]*$/.test(name) || name.includes('..')) return t('up.bad_name');
  if (new TextEncoder().encode(name).length > 128) return t('up.long_name');
  const lower = name.toLowerCase();
  if (COMPILED.some((e) => lower.endsWith(e))) return t('up.compiled');
  if (limits.extensions && !kindOf(name, limits.extensions))
    return t('up.wrong_kind', { kinds: limits.extensions.join(' ') });
  if (file.size > limits.max_file_bytes)
    return t('up.too_big', { size: bytes(file.size), max: bytes(limits.max_file_bytes) });
  return '';
}

// The picker: returns {el, files(), ok(), clear()}; `changed` is called on every change.
export function filePicker({ limits, label, hint, multiple = true, accept, changed = () => {} }) {
  const id = uid('files');
  const hintId = uid('hint');
  const listId = uid('list');
  let chosen = []; // {file, why}
  const problems = h('div', { 'aria-live': 'polite' });
  const list = h('ul', { class: 'files', id: listId, 'aria-label': t('up.chosen') });
  const input = h('input', { type: 'file', id, multiple, accept: accept || (limits.extensions || []).join(','),
    'aria-describedby': hintId });
  const zone = h('div', { class: 'drop' },
    h('label', { for: id }, label),
    h('p', { class: 'hint', id: hintId }, hint, ' ', t('up.drop')),
    input);

  function total() {
    return chosen.filter((c) => !c.why).reduce((n, c) => n + c.file.size, 0);
  }
  function overall() {
    const good = chosen.filter((c) => !c.why);
    if (multiple && good.length > limits.max_files) return t('up.too_many', { n: good.length, max: limits.max_files });
    if (total() > limits.max_total_bytes) return t('up.too_much', { size: bytes(total()), max: bytes(limits.max_total_bytes) });
    return '';
  }
  function show() {
    fill(list, chosen.map((c, i) => h('li', {},
      h('span', { class: 'name' }, c.file.name),
      h('span', { class: 'hint' }, bytes(c.file.size)),
      c.why ? h('span', { class: 'bad' }, t('up.refused'), ' ', c.why) : null,
      h('button', { type: 'button', class: 'secondary quiet', 'aria-label': t('up.remove_named', { name: c.file.name }),
        onclick: () => { chosen.splice(i, 1); show(); } }, t('up.remove')))));
    const why = overall();
    const bad = chosen.filter((c) => c.why);
    fill(problems,
      why ? h('p', { class: 'bad', role: 'alert' }, why) : null,
      bad.length ? h('p', { class: 'bad', role: 'alert' }, t('up.some_refused', { n: bad.length })) : null,
      chosen.length && !why ? h('p', { class: 'hint' }, t('up.total', { size: bytes(total()), max: bytes(limits.max_total_bytes) })) : null);
    changed();
  }
  function add(files) {
    for (const file of files) {
      // A file of the same name replaces the one chosen before (a corrected patrat.c).
      chosen = chosen.filter((c) => c.file.name !== file.name);
      if (!multiple) chosen = [];
      chosen.push({ file, why: refusal(file, limits) });
    }
    show();
  }
  input.addEventListener('change', () => {
    add([...input.files]);
    input.value = '';
  });
  zone.addEventListener('dragover', (e) => {
    e.preventDefault();
    zone.classList.add('over');
  });
  zone.addEventListener('dragleave', () => zone.classList.remove('over'));
  zone.addEventListener('drop', (e) => {
    e.preventDefault();
    zone.classList.remove('over');
    if (e.dataTransfer && e.dataTransfer.files) add([...e.dataTransfer.files]);
  });
  return {
    el: h('div', {}, zone, list, problems),
    files: () => chosen.filter((c) => !c.why).map((c) => c.file),
    ok: () => chosen.length > 0 && chosen.every((c) => !c.why) && !overall(),
    valid: () => chosen.every((c) => !c.why) && !overall(),
    clear: () => { chosen = []; show(); },
  };
}

export function limitsText(limits, maxFiles) {
  return t('up.limits', {
    n: Math.min(maxFiles || limits.max_files, limits.max_files),
    each: bytes(limits.max_file_bytes),
    total: bytes(limits.max_total_bytes),
    kinds: (limits.extensions || []).join(' '),
  });
}
