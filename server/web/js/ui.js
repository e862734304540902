// Pieces every page uses: headings, messages, status badges, pictures loaded when they come
// into view.
import { h } from './dom.js';
import { image } from './api.js';
import { t, num } from './i18n.js';

export function heading(text, sub) {
  document.title = `${text} — glgrade`;
  return h('header', { class: 'page-head' },
    h('h1', { tabindex: '-1', id: 'page-title' }, text),
    sub ? h('p', { class: 'sub' }, sub) : null);
}

// A message box: role=alert for errors (read out at once), role=status for the rest.
export function message(kind, ...content) {
  return h('div', { class: `msg msg-${kind}`, role: kind === 'error' ? 'alert' : 'status' }, ...content);
}

export function errorBox(e) {
  const words = e && e.words ? e.words() : String(e && e.message ? e.message : e);
  const problems = e && e.problems && e.problems.length
    ? h('ul', { class: 'problems' }, e.problems.map((p) => h('li', {}, p)))
    : null;
  return message('error', h('p', {}, words), problems);
}

export function loading() {
  return h('p', { class: 'loading', role: 'status' }, t('common.loading'));
}

// Status by word and sign, not by colour alone.
const SIGNS = { passed: '✓', partial: '◐', failed: '✗', not_run: '–' };
export function criterionStatus(status) {
  return h('span', { class: `badge st-${status}` },
    h('span', { 'aria-hidden': 'true' }, SIGNS[status] || '•'), ' ', t(`crit.${status}`));
}

export function score(s, max) {
  if (s === null || s === undefined) return '—';
  return `${num(s)} / ${num(max)}`;
}

// A picture of the API, fetched with the token when it comes near the screen.
const observer = 'IntersectionObserver' in window
  ? new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      observer.unobserve(e.target);
      load(e.target);
    }
  }, { rootMargin: '400px' })
  : null;

function load(img) {
  const path = img.dataset.src;
  if (img.dataset.loading) return;
  img.dataset.loading = '1';
  image(path).then((url) => {
    img.src = url;
    img.classList.remove('pending');
  }).catch(() => {
    img.alt = `${img.alt} — ${t('img.failed')}`;
    img.classList.add('broken');
  });
}

export function picture(path, alt, attrs = {}) {
  const img = h('img', { alt, class: `shot pending ${attrs.class || ''}`, 'data-src': path,
    width: attrs.width, height: attrs.height, decoding: 'async' });
  if (observer) observer.observe(img);
  else load(img);
  return img;
}

// The pictures inside a box that scrolls sideways are clipped by it and would wait until
// scrolled to: they load together, once the box itself comes near the screen.
const groups = 'IntersectionObserver' in window
  ? new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      loadWithin(e.target);
    }
  }, { rootMargin: '400px' })
  : null;

export function loadWithin(box) {
  for (const img of box.querySelectorAll('img.pending[data-src]')) {
    if (observer) observer.unobserve(img);
    load(img);
  }
}

export function figure(path, caption, attrs) {
  return h('figure', { class: 'fig' }, picture(path, caption, attrs), h('figcaption', {}, caption));
}

export function link(href, text, attrs = {}) {
  return h('a', { href: `#${href}`, ...attrs }, text);
}

// A box that scrolls sideways (a wide table, a strip of frames): reachable by the keyboard,
// named for a screen reader.
export function scroller(cls, label, attrs, ...children) {
  const box = h('div', { class: cls, tabindex: '0', role: 'region', 'aria-label': label, ...attrs }, ...children);
  if (groups) groups.observe(box);
  return box;
}
