// The compiler's messages, each at the student's file:line, with the line itself from the
// submitted file on request. Everything here is the student's or the compiler's text: shown
// as text, never as markup.
import { h, fill } from './dom.js';
import { call, paths } from './api.js';
import { t } from './i18n.js';

// gcc's and tcc's "file:line[:col]: severity: message" (tcc writes "file:line: error: ...").
const LINE = /^(.+?):(\d+)(?::(\d+))?:\s*(fatal error|error|warning|note)?:?\s*(.*)$/;

export function parseDiagnostics(text) {
  const items = [];
  for (const raw of text.split('\n')) {
    const line = raw.replace(/\r$/, '');
    if (!line.trim()) continue;
    const m = line.match(LINE);
    if (m && !/^\s/.test(line) && !/^In file included/.test(line)) {
      items.push({ file: m[1], line: Number(m[2]), col: m[3] ? Number(m[3]) : null,
        severity: (m[4] || 'error').replace('fatal error', 'error'), message: m[5], context: [] });
    } else if (items.length) {
      items[items.length - 1].context.push(line);
    } else {
      items.push({ file: null, line: null, col: null, severity: null, message: line, context: [] });
    }
  }
  return items;
}

const sources = new Map();
function source(sub, name) {
  const key = `${sub.id}/${name}`;
  if (!sources.has(key)) {
    const p = call(`${paths.submission(sub.id)}/source/${encodeURIComponent(name)}`, { as: 'text' });
    p.catch(() => sources.delete(key));
    sources.set(key, p);
  }
  return sources.get(key);
}

// The lines around `line` of a submitted file, the line itself marked.
function excerpt(text, line) {
  const lines = text.split('\n');
  const from = Math.max(1, line - 2);
  const to = Math.min(lines.length, line + 2);
  const pre = h('pre', {});
  for (let n = from; n <= to; n++) {
    const row = `${String(n).padStart(4)} | ${lines[n - 1] ?? ''}\n`;
    pre.append(n === line ? h('mark', {}, row) : document.createTextNode(row));
  }
  return pre;
}

export function diagnosticsList(text, sub) {
  const items = parseDiagnostics(text);
  const names = new Set((sub.files || []).map((f) => f.name));
  return h('ul', { class: 'diag' }, items.map((d) => {
    const where = d.file ? `${d.file}:${d.line}${d.col ? `:${d.col}` : ''}` : null;
    const own = d.file && names.has(d.file);
    let details = null;
    if (own) {
      const slot = h('div', {});
      details = h('details', {}, h('summary', {}, t('diag.show_line')), slot);
      details.addEventListener('toggle', () => {
        if (!details.open || slot.childNodes.length) return;
        source(sub, d.file).then((txt) => fill(slot, excerpt(txt, d.line)))
          .catch((e) => fill(slot, h('p', {}, e.words ? e.words() : String(e))));
      });
    }
    return h('li', { 'data-file': d.file || '', 'data-line': d.line || '' },
      where ? h('span', { class: 'where' }, where) : null, where ? ' ' : null,
      d.severity ? h('span', { class: `sev-${d.severity}` }, t(`diag.${d.severity}`)) : null,
      d.severity ? ': ' : null,
      h('span', { class: 'text' }, d.message),
      d.context.length ? h('pre', {}, d.context.join('\n')) : null,
      details);
  }));
}
