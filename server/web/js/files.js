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

// Why a name cannot be taken, as the runner and the server decide (common/file_names.h
// why_not_a_student_name): names from Windows are taken as they are (spaces, ă â î ș ț,
// PATRAT.C); only what is dangerous is refused, saying what to rename. '' when it can.
export function nameRefusal(name, maxBytes = 255) {
  if (!name) return t('up.name_empty');
  // A lone surrogate is what a name that is not valid UTF-8 becomes in the browser.
  if (/[\uD800-\uDBFF](?![\uDC00-\uDFFF])|(?:[^\uD800-\uDBFF]|^)[\uDC00-\uDFFF]/.test(name)) return t('up.name_utf8');
  const size = new TextEncoder().encode(name).length;
  if (size > maxBytes) return t('up.long_name', { n: size, max: maxBytes });
  if (name === '.' || name === '..') return t('up.name_dots', { name });
  if (name.startsWith('.')) return t('up.name_hidden');
  const sep = name.match(/[/\\]/);
  if (sep) return t('up.name_separator', { c: sep[0] });
  const control = name.match(/[\u0000-\u001f\u007f-\u009f]/);
  if (control) return t('up.name_control', { code: control[0].charCodeAt(0) });
  return '';
}

// Why a file cannot go (in words), or '' when it can.
export function refusal(file, limits) {
  const name = file.name;
  const bad = nameRefusal(name, limits.max_name_bytes || 255);
  if (bad) return bad;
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
