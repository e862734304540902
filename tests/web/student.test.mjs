// A student's way through the pages, in a real browser against a real server: log in, find
// the assignment, read it, hand in the reference solution, watch it being graded, read the
// result; then a buggy program's lost criterion with its difference picture.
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
let ana;

before(async () => {
  srv = await server.start({ slot: 600 });
  const admin = await Api.admin(srv.url);
  ana = await admin.user('ana.pop', 'Ana Pop');
  chromium = await launch();
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

test('a student submits the reference solution, watches it progress and sees full marks and the frames', async () => {
  const { page, errors } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  const card = page.locator('.card', { hasText: 'lab02/app1' });
  await card.getByText('fără termen').waitFor();
  await card.getByText('niciuna încă').first().waitFor();
  await noViolations(page, 'assignments');
  await shot(page, 'student-assignments');

  await card.getByRole('link', { name: 'Pătratul translatat sus-jos cu săgețile' }).click();
  await page.locator('#page-title', { hasText: 'Pătratul translatat' }).waitFor();
  const statement = page.locator('.statement');
  assert.match(await statement.textContent(), /^Aplicația 1\./, 'the statement is in Romanian by default');
  const hint = await page.locator('.drop .hint').textContent();
  assert.match(hint, /Cel mult 20 fișiere, fiecare de cel mult 1 MiB, împreună cel mult 4 MiB/, 'the limits are shown before upload');

  // English, and the choice is remembered across a reload.
  await page.getByRole('button', { name: 'Read it in English' }).click();
  await page.locator('.statement', { hasText: /^Application 1\./ }).waitFor();
  await page.reload();
  await page.locator('.statement', { hasText: /^Application 1\./ }).waitFor();
  assert.equal(await page.evaluate(() => document.documentElement.lang), 'en');
  await page.getByRole('button', { name: 'Română', exact: true }).click();
  await page.locator('.statement', { hasText: /^Aplicația 1\./ }).waitFor();
  await noViolations(page, 'assignment');
  await shot(page, 'student-assignment');

  await page.getByLabel('Alegeți fișierele').setInputFiles(lab('app1_patrat.c'));
  await page.locator('.files li', { hasText: 'app1_patrat.c' }).waitFor();
  const stages = new Set();
  const watch = setInterval(async () => {
    try {
      const now = await page.locator('.steps li.now, .steps li.done[data-stage="graded"]').first().getAttribute('data-stage', { timeout: 200 });
      if (now) stages.add(now);
    } catch { /* between two renders */ }
  }, 50);
  await page.getByRole('button', { name: 'Trimite' }).click();
  await page.waitForURL(/#\/s\/\d+$/);
  const url = page.url();
  await page.locator('.steps').waitFor();
  await shot(page, 'student-progress');
  await page.locator('.score').waitFor({ timeout: 180000 });
  clearInterval(watch);
  // The steps' last state, read once the score shows: the 50 ms look may not have come round
  // between the steps turning to graded and the score (a fresh clone's second suite run saw
  // only compiling and running). A page that never marks graded fails here.
  stages.add(await page.locator('.steps li.done[data-stage="graded"]').getAttribute('data-stage', { timeout: 5000 }));
  assert.equal(page.url(), url, 'the page was not reloaded');
  // A fast grading may go from one stage to graded between two looks: at least one stage
  // before graded, and graded, on the same page.
  assert.ok(stages.size >= 2 && stages.has('graded'), `progress was seen in stages, saw ${[...stages]}`);
  assert.equal(await page.locator('.steps li.done').count(), 5, 'all five stages done');
  assert.equal((await page.locator('.score').textContent()).trim(), '10 / 10');
  assert.equal(await page.locator('.criterion.st-passed').count(), 5);
  assert.equal(await page.locator('.criterion.st-failed').count(), 0);

  // The image criterion: reference and the student's frame side by side, and the flip.
  const initial = page.locator('.criterion[data-criterion="initial"]');
  await initial.locator('figure img[src^="blob:"]').nth(1).waitFor();
  assert.deepEqual(await initial.locator('.figs figcaption').allTextContents(), ['așteptat (referința)', 'al tău'], 'the reference and the student\'s frame');
  // The reference's own program draws the reference's pixels: no difference picture, said so.
  await initial.getByText('Identic cu referința, pixel cu pixel').waitFor();
  await initial.getByRole('slider').fill('0');
  await initial.getByRole('button', { name: 'Arată doar referința' }).click();
  await initial.getByText('Se vede referința.').waitFor();

  // The frames of the run as a strip, in the order they were captured.
  const strip = page.locator('.strip[data-scenario="keys"] figure');
  await page.locator('#frames-title').scrollIntoViewIfNeeded();
  await page.locator('.strip[data-scenario="keys"][data-ordered="capture"]').waitFor();
  const names = (await strip.locator('figcaption').allTextContents()).map((c) => c.split(' ')[0]);
  assert.deepEqual(names, ['initial', 'moved_up', 'moved_down', 'moved_left']);
  await strip.locator('img[src^="blob:"]').nth(3).waitFor();
  for (const img of await strip.locator('img').all())
    assert.ok(await img.evaluate((i) => i.complete && i.naturalWidth === 300 && i.naturalHeight === 200), 'a 300x200 frame');
  await noViolations(page, 'result');
  await shot(page, 'student-result');

  // History: on the assignment's page, with this submission.
  await page.getByRole('link', { name: 'lab02/app1' }).click();
  const row = page.locator('table tbody tr').first();
  await row.waitFor();
  assert.match(await row.textContent(), /10 \/ 10/);
  assert.match(await row.textContent(), /evaluată/);
  assert.deepEqual(errors, []);
});

test('a buggy submission shows the criterion it lost and its difference picture', async () => {
  const { page, errors } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  await page.goto('/#/a/sgc/lab02/app1');
  await page.getByLabel('Alegeți fișierele').setInputFiles(lab('variants/app1/bug_moved_at_start.c'));
  await page.getByRole('button', { name: 'Trimite' }).click();
  await page.locator('.score').waitFor({ timeout: 180000 });
  const lost = page.locator('.criterion[data-criterion="initial"]');
  assert.match(await lost.textContent(), /pierdut/);
  assert.match(await lost.textContent(), /La pornire programul trebuie să afișeze pătratul din patrat.c/);
  assert.notEqual((await page.locator('.score').textContent()).trim(), '10 / 10');
  const diff = lost.locator('figure', { hasText: 'diferențe' }).locator('img');
  await diff.and(page.locator('img[src^="blob:"]')).waitFor();
  assert.ok(await diff.evaluate((i) => i.complete && i.naturalWidth > 0), 'the difference picture loaded');
  await shot(page, 'student-result-lost');

  // The same result on a phone.
  const phone = await person(chromium.browser, srv.url, PHONE);
  await login(phone.page, ana.username, ana.password);
  await phone.page.goto(page.url());
  await phone.page.locator('.criterion[data-criterion="initial"] figure img[src^="blob:"]').first().waitFor();
  await noViolations(phone.page, 'result on a phone');
  await shot(phone.page, 'student-result-phone');
  await phone.page.goto('/#/a/sgc/lab02/app1');
  await phone.page.locator('table tbody tr').nth(1).waitFor();
  await noViolations(phone.page, 'assignment on a phone');
  await shot(phone.page, 'student-assignment-phone');
  await phone.page.goto('/#/');
  await phone.page.locator('.card').first().waitFor();
  await noViolations(phone.page, 'assignments on a phone');
  assert.deepEqual(errors, []);
  assert.deepEqual(phone.errors, []);
});

test('a student hands in a file named on Windows and reads the result under their own name', async () => {
  const { page, errors } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  await page.goto('/#/a/sgc/lab02/app1');
  const name = 'lab 2 pătrat.c';
  const source = fs.readFileSync(lab('app1_patrat.c'));
  await page.getByLabel('Alegeți fișierele').setInputFiles([{ name, mimeType: 'text/x-c', buffer: source }]);
  await page.locator('.files li', { hasText: name }).waitFor();
  assert.equal(await page.locator('.files li .bad').count(), 0, 'the name is taken as it is');
  await page.getByRole('button', { name: 'Trimite' }).click();
  await page.locator('.score').waitFor({ timeout: 180000 });
  assert.equal((await page.locator('.score').textContent()).trim(), '10 / 10');
  const files = page.getByRole('button', { name: `Descarcă ${name}` });
  assert.equal((await files.textContent()).trim(), name, 'the result names the file as the student did');
  const [download] = await Promise.all([page.waitForEvent('download'), files.click()]);
  assert.equal(download.suggestedFilename(), name);
  assert.ok(fs.readFileSync(await download.path()).equals(source), 'the file comes back as it was sent');
  await shot(page, 'student-result-windows-name');

  // A compiler's message at the student's own file:line, the line itself shown on request.
  const broken = 'Tema 1 ţintă.C';
  await page.goto('/#/a/sgc/lab02/app1');
  await page.getByLabel('Alegeți fișierele').setInputFiles([{ name: broken, mimeType: 'text/x-c', buffer: Buffer.from('int main( {\n') }]);
  await page.getByRole('button', { name: 'Trimite' }).click();
  const diag = page.locator('.diag li').first();
  await diag.waitFor({ timeout: 180000 });
  assert.match(await diag.locator('.where').textContent(), /^Tema 1 ţintă\.C:1/);
  await diag.getByText('Arată linia').click();
  await diag.locator('mark').getByText('int main( {').waitFor();
  const history = page.getByRole('link', { name: 'lab02/app1' });
  await history.click();
  await page.locator('table tbody tr', { hasText: broken }).waitFor();
  await page.locator('table tbody tr', { hasText: name }).waitFor();
  assert.deepEqual(errors, []);
});
