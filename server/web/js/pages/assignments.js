// The assignments of the caller's courses, with their deadline and the caller's own best and
// last submission; an instructor also gets the course's class tables, roster and rubrics.
import { h, fill } from '../dom.js';
import { call } from '../api.js';
import { t, pick, when } from '../i18n.js';
import { heading, link, score, message } from '../ui.js';
import { teaches } from '../roles.js';

export function assignmentRoute(a) {
  return `/a/${encodeURIComponent(a.course)}/${a.id}`;
}

function card(a, me) {
  const mine = a.mine || {};
  const last = mine.last;
  const staff = teaches(me, a.course);
  return h('li', { class: 'card' },
    h('h3', {}, link(assignmentRoute(a), pick(a.title))),
    h('p', { class: 'hint' }, `${a.id} · ${t('asg.points', { n: a.points })}`),
    h('dl', {},
      h('dt', {}, t('asg.deadline')),
      h('dd', {}, a.deadline_ms ? when(a.deadline_ms) : t('asg.no_deadline')),
      h('dt', {}, t('asg.best')),
      h('dd', {}, mine.best ? link(`/s/${mine.best.id}`, score(mine.best.score, a.points)) : t('asg.none')),
      h('dt', {}, t('asg.last')),
      h('dd', {}, last
        ? [link(`/s/${last.id}`, last.score !== null ? score(last.score, a.points) : t(`status.${last.status}`)),
          last.late ? [' ', h('span', { class: 'badge st-late' }, t('common.late'))] : null]
        : t('asg.none')),
      h('dt', {}, t('asg.submissions')),
      h('dd', {}, String(mine.submissions || 0))),
    staff ? h('p', {}, link(`/i/${encodeURIComponent(a.course)}/${a.id}`, t('asg.class_table'))) : null);
}

export async function assignmentsPage(ctx) {
  const list = await call('/api/v1/assignments', { signal: ctx.signal });
  const byCourse = new Map();
  for (const a of list) {
    if (!byCourse.has(a.course)) byCourse.set(a.course, []);
    byCourse.get(a.course).push(a);
  }
  const sections = [];
  for (const c of ctx.me.courses || []) {
    const items = byCourse.get(c.id) || [];
    const staff = teaches(ctx.me, c.id);
    sections.push(h('section', { 'aria-labelledby': `course-${c.id}` },
      h('h2', { id: `course-${c.id}` }, `${c.title} (${c.id})`),
      staff ? h('p', { class: 'actions' },
        link(`/i/${encodeURIComponent(c.id)}/roster`, t('asg.roster'), { class: 'button secondary' }),
        link(`/i/${encodeURIComponent(c.id)}/rubrics`, t('asg.rubrics'), { class: 'button secondary' })) : null,
      items.length
        ? h('ul', { class: 'cards' }, items.map((a) => a.error
          ? h('li', { class: 'card' }, h('h3', {}, a.id), message('error', h('p', {}, a.error)))
          : card(a, ctx.me)))
        : h('p', {}, t('asg.empty'))));
  }
  fill(ctx.main,
    heading(t('asg.title'), t('asg.tz', { tz: ctx.me.tz })),
    sections.length ? sections : h('p', {}, t('asg.no_courses')));
}
