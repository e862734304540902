// The language of the pages (Romanian unless the person chose English; the choice is kept in
// this browser), the strings of both languages (strings.js), and times shown in the course's
// time zone.
import { S } from './strings.js';

const KEY = 'glgrade.lang';
let lang = readLang();
const listeners = [];

function readLang() {
  try {
    const v = localStorage.getItem(KEY);
    return v === 'en' ? 'en' : 'ro';
  } catch {
    return 'ro';
  }
}

export function getLang() {
  return lang;
}

export function setLang(l) {
  lang = l === 'en' ? 'en' : 'ro';
  try {
    localStorage.setItem(KEY, lang);
  } catch {
    // private mode: the choice lasts for this page only
  }
  document.documentElement.lang = lang;
  for (const f of listeners) f(lang);
}

export function onLang(f) {
  listeners.push(f);
}

// t('key', {n: 3}) -> the string in the current language with {n} replaced.
export function t(key, vars) {
  const entry = S[key];
  let s = entry ? entry[lang === 'en' ? 1 : 0] : key;
  if (vars) s = s.replace(/\{(\w+)\}/g, (m, k) => (k in vars ? String(vars[k]) : m));
  return s;
}

// {ro, en} texts of the API, in the current language (the other one when it is empty).
export function pick(text) {
  if (text === null || text === undefined) return '';
  if (typeof text === 'string') return text;
  return text[lang] || text.ro || text.en || '';
}

const locale = () => (lang === 'en' ? 'en-GB' : 'ro-RO');
let zone = 'Europe/Bucharest';
export function setTimeZone(tz) {
  try {
    new Intl.DateTimeFormat('en', { timeZone: tz });
    zone = tz;
  } catch {
    // an unknown zone: keep the default rather than fail every page
  }
}
export function timeZone() {
  return zone;
}

const formats = new Map();
function format(kind) {
  const k = `${locale()}|${zone}|${kind}`;
  if (!formats.has(k)) {
    const o = { timeZone: zone };
    if (kind === 'long') Object.assign(o, { dateStyle: 'medium', timeStyle: 'short' });
    else Object.assign(o, { day: '2-digit', month: '2-digit', hour: '2-digit', minute: '2-digit' });
    formats.set(k, new Intl.DateTimeFormat(locale(), o));
  }
  return formats.get(k);
}

// A time (ms since the epoch or ISO 8601) in the course's time zone; '' for none.
export function when(v, kind = 'long') {
  if (v === null || v === undefined || v === '') return '';
  const d = typeof v === 'number' ? new Date(v) : new Date(v);
  if (Number.isNaN(d.getTime())) return '';
  return format(kind).format(d);
}

export function num(v, digits = 2) {
  if (v === null || v === undefined) return '—';
  return new Intl.NumberFormat(locale(), { maximumFractionDigits: digits }).format(v);
}

export function bytes(n) {
  if (n < 1024) return t('unit.bytes', { n: num(n, 0) });
  if (n < 1024 * 1024) return t('unit.kib', { n: num(n / 1024, 1) });
  return t('unit.mib', { n: num(n / (1024 * 1024), 1) });
}
