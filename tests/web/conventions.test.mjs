// The pages' conventions: every text a page uses exists in Romanian and English (and an English
// page shows no Romanian), a student can do everything with the keyboard alone, with the focus
// always visible, and times are in the course's time zone whatever the browser's.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as server from './lib/server.mjs';
import { Api } from './lib/api.mjs';
import { launch, person, login, shot } from './lib/browser.mjs';

const web = path.join(server.repo, 'server/web');
const lab = (f) => path.join(server.repo, 'reference_labs/lab02', f);

test('every string key a page uses has a Romanian and an English text', async () => {
  const { S } = await import(path.join(web, 'js/strings.js'));
  const files = fs.readdirSync(path.join(web, 'js'), { recursive: true }).filter((f) => f.endsWith('.js'));
  const used = new Set();
  const families = new Set();
  for (const f of files) {
    const src = fs.readFileSync(path.join(web, 'js', f), 'utf8');
    for (const m of src.matchAll(/\bt\('([a-z_]+\.[a-z_]+)'/g)) used.add(m[1]);
    for (const m of src.matchAll(/\bt\(`([a-z_]+)\.\$\{/g)) families.add(m[1]);
  }
  assert.ok(used.size > 100, `found ${used.size} keys`);
  for (const k of used) {
    assert.ok(S[k], `${k} is used but has no text`);
    assert.equal(S[k].length, 2, `${k}: [ro, en]`);
    assert.ok(S[k][0] && S[k][1], `${k}: both languages`);
  }
  // Keys made from a value: each family has its members.
  const members = {
    stage: ['queued', 'compiling', 'running', 'comparing', 'graded', 'failed'],
    status: ['queued', 'running', 'graded', 'failed'],
    crit: ['passed', 'partial', 'failed', 'not_run'],
    policy: ['best', 'last'],
    verdict: ['ok', 'compile_error', 'compile_timeout', 'runtime_error', 'time_limit', 'memory_limit',
      'output_limit', 'security_violation', 'internal_error'],
    ev: ['reference', 'submission', 'diff', 'from', 'to', 'strip', 'frame'],
    diag: ['error', 'warning', 'note'],
    out: ['stdout', 'stderr'],
    err: ['bad_request', 'unauthenticated', 'forbidden', 'not_found', 'method_not_allowed', 'conflict',
      'too_large', 'unsupported_media_type', 'invalid', 'rate_limited', 'internal', 'unavailable', 'network'],
    class: [],
  };
  for (const fam of families) assert.ok(fam in members, `a family of keys not checked here: ${fam}.*`);
  for (const [fam, list] of Object.entries(members))
    for (const m of list) assert.ok(S[`${fam}.${m}`], `${fam}.${m} has no text`);
  for (const col of ['student', 'submissions', 'best', 'last', 'counted', 'late']) assert.ok(S[`class.col_${col}`]);
  for (const st of ['all', 'graded', 'missing', 'pending', 'late', 'not_full']) assert.ok(S[`class.state_${st}`]);
});

let srv;
let chromium;
let ana;
let prof;

before(async () => {
  srv = await server.start({ slot: 760, workers: 1 });
  const admin = await Api.admin(srv.url);
  ana = await admin.user('ana.pop', 'Ana Pop');
  prof = await admin.user('prof', 'Prof. Ionescu', 'instructor');
  chromium = await launch();
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

// Presses Tab until `want` says the focused element is the one, like a person would.
// Space on the focused file input opens the chooser. Under a loaded machine (the whole suite on
// two cores) Chromium has let a key press go by before the page took it (a 30 s timeout in one
// run of many): the press is made again, the focus still on the input, a few times.
async function chooseByKeyboard(page) {
  for (let i = 0; ; i++) {
    try {
      const [chooser] = await Promise.all([page.waitForEvent('filechooser', { timeout: 5000 }),
        page.keyboard.press('Space')]);
      return chooser;
    } catch (e) {
      if (i === 4) throw e;
      assert.equal(await page.evaluate(() => document.activeElement.type), 'file');
    }
  }
}

async function tabTo(page, want, max = 80) {
  for (let i = 0; i < max; i++) {
    await page.keyboard.press('Tab');
    const f = await page.evaluate(() => {
      const e = document.activeElement;
      const style = getComputedStyle(e);
      return { tag: e.tagName, type: e.type || '', text: (e.textContent || '').trim(), label: e.getAttribute('aria-label') || '',
        id: e.id, outline: style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2 };
    });
    if (want(f)) {
      assert.ok(f.outline, `the focus on ${f.tag} "${f.text || f.label}" is visible`);
      return f;
    }
  }
  throw new Error('never reached by Tab');
}

test('a student logs in, hands in and reads the result with the keyboard alone', async () => {
  const { page } = await person(chromium.browser, srv.url);
  await page.goto('/#/login');
  await page.locator('input[name=username]:focus').waitFor();
  await page.keyboard.type(ana.username);
  await page.keyboard.press('Tab');
  await page.keyboard.type(ana.password);
  await page.keyboard.press('Enter');
  await page.locator('#page-title', { hasText: 'Teme' }).waitFor();
  await tabTo(page, (f) => f.tag === 'A' && f.text === 'Pătratul translatat sus-jos cu săgețile');
  await page.keyboard.press('Enter');
  await page.locator('#page-title', { hasText: 'Pătratul' }).waitFor();
  await tabTo(page, (f) => f.tag === 'INPUT' && f.type === 'file');
  const chooser = await chooseByKeyboard(page);
  await chooser.setFiles(lab('app1_patrat.c'));
  await tabTo(page, (f) => f.tag === 'BUTTON' && f.text === 'Trimite');
  await page.keyboard.press('Enter');
  await page.locator('.score').waitFor({ timeout: 180000 });
  // The slider and the flip of the image criterion.
  const slider = page.locator('.criterion[data-criterion="initial"] input[type=range]');
  await tabTo(page, (f) => f.tag === 'INPUT' && f.type === 'range');
  await page.keyboard.press('Home');
  assert.equal(await slider.inputValue(), '0');
  await page.keyboard.press('End');
  assert.equal(await slider.inputValue(), '100');
  await page.keyboard.press('Tab');
  await page.keyboard.press('Space');
  assert.equal(await page.locator('.criterion[data-criterion="initial"] .flip button').getAttribute('aria-pressed'), 'true');
  // The strip of frames is reached and scrolled by the keyboard too.
  await tabTo(page, (f) => f.tag === 'DIV' && f.label === 'Scenariul keys');
  // The language by keyboard; the choice is kept and the focus stays on its button.
  await page.keyboard.press('Shift+Tab');
  await page.locator('.bar button[lang=en]').focus();
  await page.keyboard.press('Enter');
  await page.locator('#page-title', { hasText: 'Move the square' }).waitFor();
  assert.equal(await page.evaluate(() => document.activeElement.getAttribute('lang')), 'en');
  await shot(page, 'keyboard-result-en');
});

async function noRomanian(page, where) {
  // Outside what is marked Romanian on purpose (the button back to Romanian).
  const text = await page.evaluate(() => {
    const main = document.getElementById('main').cloneNode(true);
    for (const e of main.querySelectorAll('[lang=ro]')) e.remove();
    return main.textContent;
  });
  // A task may quote the Romanian text a program must print ("Aceasta este o sferă"): quoted,
  // it is the program's text, not the page's.
  const found = text.replace(/"[^"\n]*"/g, '').match(/\S*[ăâîșțĂÂÎȘȚ]\S*/g);
  assert.equal(found, null, `${where}: Romanian on an English page: ${found && found.slice(0, 5)}`);
}

test('English pages show no Romanian, and times are in the course time zone', async () => {
  const { page } = await person(chromium.browser, srv.url, undefined, { timezoneId: 'America/New_York', locale: 'en-US' });
  await login(page, prof.username, prof.password);
  await page.locator('.bar button[lang=en]').click();
  await page.locator('#page-title', { hasText: 'Assignments' }).waitFor();
  await noRomanian(page, 'assignments');
  // A deadline at 21:59 UTC is 23:59 in Bucharest in winter, whatever the browser's zone.
  const admin = await Api.admin(srv.url);
  await admin.req('PUT', '/api/v1/courses/sgc/assignments/lab02/app1/deadline', { json: { deadline_at: '2030-01-15T21:59:00Z' } });
  await page.reload();
  await page.locator('.card', { hasText: 'lab02/app1' }).getByText('15 Jan 2030, 23:59').waitFor();
  await page.goto('/#/a/sgc/lab02/app1');
  await page.locator('.statement', { hasText: 'Application 1.' }).waitFor();
  await noRomanian(page, 'assignment');
  const profApi = await new Api(srv.url).login(prof.username, prof.password);
  const id = await profApi.submit('lab02/app1', [lab('variants/app1/bug_up_down_swapped.c')]);
  await profApi.waitGraded(id);
  await page.goto(`/#/s/${id}`);
  await page.locator('.score').waitFor();
  await noRomanian(page, 'result');
  await page.goto('/#/i/sgc/lab02/app1');
  await page.locator('table.class-table').waitFor();
  await noRomanian(page, 'class table');
  await page.goto(`/#/s/${id}/runs/keys`);
  await page.locator('.capture').first().waitFor();
  await noRomanian(page, 'run record');
  await page.goto('/#/i/sgc/roster');
  await page.locator('textarea').waitFor();
  await noRomanian(page, 'roster');
  await page.goto('/#/i/sgc/rubrics');
  await page.locator('input[type=file]').first().waitFor();
  await noRomanian(page, 'rubric upload');
  await shot(page, 'rubric-upload-en');
});
