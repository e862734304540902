// Building elements without innerHTML: every string a page shows goes in as a text node, so a
// student's file name, output or compiler message is shown as text and never read as markup.

// h('a', {href: '#/', class: 'x', onclick: fn}, 'text', child, [more]) -> element
export function h(tag, attrs, ...children) {
  const el = tag.includes(':')
    ? document.createElementNS('http://www.w3.org/2000/svg', tag.slice(tag.indexOf(':') + 1))
    : document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (k === 'class') el.setAttribute('class', v);
    else if (k === 'for') el.htmlFor = v;
    else if (k === 'value' || k === 'checked' || k === 'disabled' || k === 'hidden' || k === 'multiple')
      el[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  append(el, children);
  return el;
}

export function append(el, children) {
  for (const c of children.flat(Infinity)) {
    if (c === undefined || c === null || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

// Replaces the contents of `el` with `children`.
export function fill(el, ...children) {
  el.replaceChildren();
  return append(el, children);
}

// A unique id for label/for and aria-describedby pairs.
let counter = 0;
export function uid(prefix = 'f') {
  return `${prefix}-${++counter}`;
}
