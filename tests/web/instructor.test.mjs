// An instructor's way through the pages: import the roster, see the class table with its
// histogram and lost criteria, sort and filter it, open a student's result with the run's
// trace and GL state, re-grade one and all, download the CSV (its rows are the grades) and the
// Gradescope export, and upload a rubric with its reference solution, see the check and the
// reference's frames, then publish it.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import path from 'node:path';
import * as server from './lib/server.mjs';
import { Api } from './lib/api.mjs';
import { launch, person, login, shot, noViolations, PHONE } from './lib/browser.mjs';

const lab = (f) => path.join(server.repo, 'reference_labs/lab02', f);
let srv;
let chromium;
let prof;
let page;
const students = {};

before(async () => {
  srv = await server.start({ slot: 720 });
  const admin = await Api.admin(srv.url);
  prof = await admin.user('prof', 'Prof. Ionescu', 'instructor');
  chromium = await launch();
  ({ page } = await person(chromium.browser, srv.url));
  await login(page, prof.username, prof.password);
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

// RFC 4180 fields: quoted ones may hold commas and doubled quotes.
function csvFields(line) {
  const out = [''];
  let quoted = false;
  for (let i = 0; i < line.length; i++) {
    const c = line[i];
    if (quoted && c === '"' && line[i + 1] === '"') { out[out.length - 1] += '"'; i++; }
    else if (c === '"') quoted = !quoted;
    else if (c === ',' && !quoted) out.push('');
    else out[out.length - 1] += c;
  }
  return out;
}

function csvRows(text) {
  const [head, ...lines] = text.trim().split('\n');
  const keys = csvFields(head);
  return lines.map((l) => Object.fromEntries(csvFields(l).map((v, i) => [keys[i], v])));
}

test('an instructor imports the roster and each new account gets its password once', async () => {
  await page.goto('/#/');
  await page.getByRole('link', { name: 'Importă lista de studenți' }).click();
  await page.getByLabel('sau textul lui').fill('username,display_name\nana.pop,Ana Pop\nion.ionescu,Ion Ionescu\nmaria.popa,"Popa, Maria"\n');
  await page.getByText('3 rânduri de studenți').waitFor();
  await page.getByRole('button', { name: 'Importă' }).click();
  await page.getByText('Conturi noi: 3').waitFor();
  for (const row of await page.locator('table.passwords tbody tr').all()) {
    const [u, pw] = await row.locator('td').allTextContents();
    students[u] = pw;
  }
  assert.deepEqual(Object.keys(students).sort(), ['ana.pop', 'ion.ionescu', 'maria.popa']);
  await noViolations(page, 'roster');
  await shot(page, 'instructor-roster');
  // A bad line changes nothing, and the page says which line.
  await page.getByLabel('sau textul lui').fill('username,display_name\nnou.student,Nou\n../x,Rău\n');
  await page.getByRole('button', { name: 'Importă' }).click();
  await page.getByRole('alert').getByText(/line 3/).waitFor();
});

test('an instructor sees the class table, the histogram and the lost criteria, sorts and filters', async () => {
  const ana = await new Api(srv.url).login('ana.pop', students['ana.pop']);
  const ion = await new Api(srv.url).login('ion.ionescu', students['ion.ionescu']);
  await ana.waitGraded(await ana.submit('lab02/app1', [lab('app1_patrat.c')]));
  await ion.waitGraded(await ion.submit('lab02/app1', [lab('variants/app1/bug_moved_at_start.c')]));
  const ionLast = await ion.waitGraded(await ion.submit('lab02/app1', [lab('variants/app1/bug_up_down_swapped.c')]));

  await page.goto('/#/');
  await page.locator('.card', { hasText: 'lab02/app1' }).getByRole('link', { name: 'Tabelul clasei' }).click();
  const rows = page.locator('table.class-table tbody tr');
  await rows.nth(2).waitFor();
  assert.equal(await rows.count(), 3);
  const counted = async (u) => (await page.locator(`tr[data-user="${u}"] td[data-score]`).getAttribute('data-score'));
  assert.equal(await counted('ana.pop'), '10');
  assert.equal(await counted('maria.popa'), '');
  const ionBest = Number(await counted('ion.ionescu'));
  assert.ok(ionBest < 10 && ionBest > 0, `Ion's best ${ionBest}`);
  assert.match(await page.locator('tr[data-user="ion.ionescu"]').textContent(), /Popa|Ion Ionescu/);
  assert.match(await page.locator('tr[data-user="ion.ionescu"] td').nth(0).textContent(), /^2/, 'two submissions');
  assert.equal(Number(await page.locator('tr[data-user="ion.ionescu"] td').nth(2).textContent().then((x) => x.split(' ')[0].replace(',', '.'))), ionLast.score);

  // The histogram counts the two students with a score, at their scores.
  const bars = await page.locator('.histogram rect').evaluateAll((rs) => rs.map((r) => Number(r.dataset.count)));
  assert.equal(bars.reduce((a, b) => a + b, 0), 2);
  assert.equal(bars[bars.length - 1], 1, 'one at full marks');
  // Per criterion how many lost it: Ion's best lost the initial square.
  assert.match(await page.locator('.bars li[data-criterion="initial"]').textContent(), /1 din 2/);
  assert.match(await page.locator('.bars li[data-criterion="runs"]').textContent(), /0 din 2/);
  await noViolations(page, 'class table');
  await shot(page, 'instructor-class-table');

  // Sorting by the counted score, both ways; filtering by name and by state.
  const order = async () => rows.evaluateAll((rs) => rs.map((r) => r.dataset.user));
  await page.getByRole('button', { name: 'Se ia în calcul' }).click();
  assert.deepEqual(await order(), ['maria.popa', 'ion.ionescu', 'ana.pop']);
  assert.equal(await page.locator('th[data-col="counted"]').getAttribute('aria-sort'), 'ascending');
  await page.getByRole('button', { name: 'Se ia în calcul' }).click();
  assert.deepEqual(await order(), ['ana.pop', 'ion.ionescu', 'maria.popa']);
  await page.getByLabel('Caută un student').fill('ion');
  assert.deepEqual(await order(), ['ion.ionescu']);
  await page.getByLabel('Caută un student').fill('');
  await page.getByLabel('Arată').selectOption('missing');
  assert.deepEqual(await order(), ['maria.popa']);
  await page.getByText('Se văd 1 din 3 studenți.').waitFor();
  await page.getByLabel('Arată').selectOption('all');

  // The phone sees the same table, scrolling inside its box.
  const phone = await person(chromium.browser, srv.url, PHONE);
  await login(phone.page, prof.username, prof.password);
  await phone.page.goto(page.url());
  await phone.page.locator('table.class-table tbody tr').nth(2).waitFor();
  await noViolations(phone.page, 'class table on a phone');
  await shot(phone.page, 'instructor-class-table-phone');
  await phone.context.close();
});

test("an instructor opens a student's result with the run's trace and GL state, and re-grades it", async () => {
  await page.locator('tr[data-user="ion.ionescu"] td[data-score] a').click();
  await page.locator('.score').waitFor();
  await page.getByText('Ion Ionescu (ion.ionescu)').waitFor();
  assert.equal(await page.locator('.criterion[data-criterion="initial"]').getAttribute('class'), 'criterion st-failed');
  const before = (await page.locator('.score').textContent()).trim();
  await page.getByRole('button', { name: 'Reevaluează' }).click();
  await page.getByText('1 evaluări puse în așteptare.').waitFor();
  await page.locator('.steps').waitFor();
  await page.locator('.steps li.done[data-stage="graded"]').waitFor({ timeout: 180000 });
  assert.equal((await page.locator('.score').textContent()).trim(), before, 'the same program, the same score');
  await shot(page, 'instructor-result');

  await page.getByRole('link', { name: 'keys' }).click();
  await page.locator('#page-title', { hasText: 'keys' }).waitFor();
  const calls = await page.locator('table tbody tr').first().textContent();
  assert.match(calls, /gl[A-Z]\w+\d*/, 'the GL calls the program made');
  await page.getByText('Starea GL').first().click();
  assert.ok((await page.locator('.capture').first().locator('dl dt').count()) > 3, 'GL state at the capture');
  assert.equal(await page.locator('.capture').count(), 4);
  await noViolations(page, 'run record');
  await shot(page, 'instructor-run');
});

test('an instructor re-grades all and downloads a CSV whose rows are the grades, and the Gradescope export', async () => {
  await page.goto('/#/i/sgc/lab02/app1');
  await page.locator('table.class-table tbody tr').nth(2).waitFor();
  await page.getByRole('button', { name: 'Reevaluează tot' }).click();
  await page.getByRole('button', { name: 'Da, reevaluează toate trimiterile' }).click();
  await page.getByText('3 evaluări puse în așteptare.').waitFor();
  // The table follows the re-grade until nothing is pending.
  const admin = await Api.admin(srv.url);
  const until = Date.now() + 180000;
  while ((await admin.get('/api/v1/courses/sgc/assignments/lab02/app1/table')).rows.some((r) => r.pending) && Date.now() < until)
    await new Promise((r) => setTimeout(r, 500));
  await page.waitForFunction(() => !document.querySelector('.class-table td .hint'), null, { timeout: 30000 });

  const [csv] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Descarcă CSV' }).click()]);
  assert.equal(csv.suggestedFilename(), 'sgc-lab02-app1.csv');
  const rows = csvRows(fs.readFileSync(await csv.path(), 'utf8'));
  const table = await admin.get('/api/v1/courses/sgc/assignments/lab02/app1/table');
  assert.equal(rows.length, 3);
  assert.equal(rows.find((r) => r.username === 'maria.popa').display_name, 'Popa, Maria');
  for (const r of rows) {
    const shown = await page.locator(`tr[data-user="${r.username}"] td[data-score]`).getAttribute('data-score');
    assert.equal(r.score, shown, `${r.username}: the CSV's score is the table's`);
    const row = table.rows.find((x) => x.username === r.username);
    if (row.counted) {
      const s = await admin.get(`/api/v1/submissions/${row.counted.id}`);
      assert.equal(Number(r.score), s.score, `${r.username}: the CSV's score is the submission's grade`);
      assert.equal(Number(r.submission), s.id);
      assert.equal(r.status, 'graded');
    } else {
      assert.equal(r.status, 'missing');
    }
  }
  const [gs] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Descarcă pentru Gradescope' }).click()]);
  const gj = JSON.parse(fs.readFileSync(await gs.path(), 'utf8'));
  assert.equal(gj.students.length, 2);
  assert.equal(gj.students.find((s) => s.username === 'ana.pop').results.score, 10);
});

test('an instructor uploads a rubric with its reference, sees the check and the frames, then publishes it', async () => {
  const text = fs.readFileSync(path.join(server.repo, 'rubrics/lab02/app1.json'), 'utf8')
    .split('\n').filter((l) => !l.trim().startsWith('//')).join('\n');
  const rubric = JSON.parse(text);
  rubric.id = 'lab02/app1_ro';
  rubric.title = { ro: 'Pătratul, varianta cursului', en: 'The square, the course\'s variant' };
  rubric.reference = 'app1_patrat.c';
  rubric.variants = [{ files: 'bug_moved_at_start.c', loses: ['initial'], note: 'starts moved' }];
  await page.goto('/#/i/sgc/rubrics');
  await page.getByLabel('Baremul (fișier .json)').setInputFiles({ name: 'app1_ro.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(rubric)) });
  await page.getByLabel('Fișierele numite de barem').setInputFiles([lab('app1_patrat.c'), lab('variants/app1/bug_moved_at_start.c')]);
  await page.getByRole('button', { name: 'Încarcă și verifică' }).click();
  await page.getByText('Se verifică').waitFor();
  await page.locator('.draft').waitFor({ timeout: 180000 });
  assert.match(await page.locator('.draft').textContent(), /Verificareatrecută/);
  assert.match(await page.locator('.draft').textContent(), /Variante verificate1/);
  const frames = page.locator('.draft .strip img');
  assert.equal(await frames.count(), 4);
  await page.locator('.draft .strip img[src^="blob:"]').nth(3).waitFor();
  assert.match(page.url(), /#\/i\/sgc\/drafts\/[0-9a-f]{64}$/);
  await noViolations(page, 'rubric draft');
  await shot(page, 'instructor-rubric-draft');
  // Not live before publishing.
  const admin = await Api.admin(srv.url);
  assert.ok(!(await admin.get('/api/v1/assignments')).some((a) => a.id === 'lab02/app1_ro'));
  await page.getByRole('button', { name: 'Publică' }).click();
  await page.getByText('lab02/app1_ro se evaluează de acum cu acest barem.').waitFor();
  assert.ok((await admin.get('/api/v1/assignments')).some((a) => a.id === 'lab02/app1_ro'));

  // A rubric that fails its check: the problems in words, nothing kept.
  const wrong = { ...rubric, id: 'lab02/app1_bad', variants: [{ files: 'bug_moved_at_start.c', loses: ['runs'] }] };
  await page.goto('/#/i/sgc/rubrics');
  await page.locator('.draft').waitFor({ state: 'detached' });
  await page.getByLabel('Baremul (fișier .json)').setInputFiles({ name: 'app1_bad.json', mimeType: 'application/json', buffer: Buffer.from(JSON.stringify(wrong)) });
  await page.getByLabel('Fișierele numite de barem').setInputFiles([lab('app1_patrat.c'), lab('variants/app1/bug_moved_at_start.c')]);
  await page.getByRole('button', { name: 'Încarcă și verifică' }).click();
  const alert = page.getByRole('alert');
  await alert.waitFor({ timeout: 180000 });
  assert.match(await alert.textContent(), /fails its check/);
  assert.ok(await alert.locator('.problems li').count() >= 1);
  await shot(page, 'instructor-rubric-refused');
});
