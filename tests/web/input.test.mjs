// Bad input in the pages: files the server would refuse are refused before anything is sent,
// the server's own refusal is shown in words, and a session that lapsed goes to the log-in page
// and back to the assignment the student was on.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import * as server from './lib/server.mjs';
import { Api } from './lib/api.mjs';
import { launch, person, login, shot } from './lib/browser.mjs';

let srv;
let chromium;
let admin;
let ana;

before(async () => {
  srv = await server.start({ slot: 680, workers: 1 });
  admin = await Api.admin(srv.url);
  ana = await admin.user('ana.pop', 'Ana Pop');
  chromium = await launch();
});
after(async () => {
  await chromium?.close();
  await srv?.stop();
});

test('files the server would refuse are refused in the page, before sending', async () => {
  const { page, errors } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  await page.goto('/#/a/sgc/lab02/app1');
  const posts = [];
  page.on('request', (r) => { if (r.method() === 'POST') posts.push(r.url()); });
  const send = page.getByRole('button', { name: 'Trimite' });
  const pick = page.getByLabel('Alegeți fișierele');
  await pick.setInputFiles([
    { name: 'patrat.c', mimeType: 'text/plain', buffer: Buffer.alloc(1024 * 1024 + 1, 'a') },
    { name: 'patrat.exe', mimeType: 'application/octet-stream', buffer: Buffer.from('MZ') },
    { name: 'poza.png', mimeType: 'image/png', buffer: Buffer.from('png') },
    { name: '.ascuns.c', mimeType: 'text/plain', buffer: Buffer.from('int main(){}') },
    { name: `${'x'.repeat(254)}.c`, mimeType: 'text/plain', buffer: Buffer.from('int main(){}') }]);
  const items = page.locator('.files li');
  await items.nth(4).waitFor();
  assert.match(await items.nth(0).textContent(), /Nu poate fi trimis: are 1 MiB, mai mult decât 1 MiB/);
  assert.match(await items.nth(1).textContent(), /este un fișier compilat/);
  assert.match(await items.nth(2).textContent(), /acest tip de fișier nu este primit/);
  assert.match(await items.nth(3).textContent(), /începe cu „.” \(un fișier ascuns\); redenumiți fișierul/);
  assert.match(await items.nth(4).textContent(), /numele are 256 octeți, mai mult decât 255; redenumiți fișierul/);
  assert.ok(await send.isDisabled(), 'nothing can be sent while a refused file is chosen');
  await page.getByText('5 fișier(e) nu pot fi trimise').waitFor();
  await shot(page, 'input-refused-in-page');
  for (let i = 4; i >= 0; i--) await items.nth(i).getByRole('button').click();

  // Names from Windows are taken as they are (the runner's rules, issue 11).
  const windows = ['lab 2 pătrat.c', 'PATRAT.C', 'Tema1.CPP', '-x.h', 'patrat (1).h', 'şţ ș ț î â.h'];
  await pick.setInputFiles(windows.map((name) => ({ name, mimeType: 'text/plain', buffer: Buffer.from('int x;') })));
  await items.nth(windows.length - 1).waitFor();
  assert.deepEqual(await page.locator('.files li .name').allTextContents(), windows);
  assert.equal(await page.locator('.files li .bad').count(), 0, 'none of them is refused');
  assert.ok(await send.isEnabled());

  // Too many together: 21 small files when 20 are taken.
  for (let i = windows.length - 1; i >= 0; i--) await items.nth(i).getByRole('button').click();
  await pick.setInputFiles(Array.from({ length: 21 }, (_, i) => ({ name: `f${i}.h`, mimeType: 'text/plain', buffer: Buffer.from('//') })));
  await page.getByText('Ați ales 21 fișiere; se primesc cel mult 20.').waitFor();
  assert.ok(await send.isDisabled());
  // The same refusal, dropped on the zone instead of chosen.
  await page.reload();
  await page.locator('.drop').waitFor();
  const dt = await page.evaluateHandle(() => {
    const d = new DataTransfer();
    d.items.add(new File([new Uint8Array(5 * 1024 * 1024)], 'mare.c'));
    d.items.add(new File(['int x;'], 'patrat.c'));
    return d;
  });
  await page.dispatchEvent('.drop', 'drop', { dataTransfer: dt });
  await page.locator('.files li', { hasText: 'mare.c' }).getByText('mai mult decât 1 MiB').waitFor();
  await page.locator('.files li', { hasText: 'patrat.c' }).waitFor();
  assert.deepEqual(posts, [], 'nothing was sent');
  assert.deepEqual(errors, []);
});

test("the server's refusal is shown in words when it comes anyway", async () => {
  const { page } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  await page.goto('/#/a/sgc/lab02/app1');
  // A scene for a C lab: the page cannot know, the server says what to hand in.
  await page.getByLabel('Alegeți fișierele').setInputFiles([{ name: 'scena.wrl', mimeType: 'model/vrml', buffer: Buffer.from('#VRML V2.0 utf8\n') }]);
  await page.getByRole('button', { name: 'Trimite' }).click();
  const alert = page.getByRole('alert');
  await alert.waitFor();
  assert.match(await alert.textContent(), /Serverul a refuzat \(scena\.wrl: a VRML scene, but lab02\/app1 is a C program: hand in the \.c or \.cpp file\)/);
  assert.equal(await page.locator('table tbody tr').count(), 0, 'nothing was kept');
  await shot(page, 'input-refused-by-server');
});

test('an expired session returns to the log-in page and back to the chosen assignment', async () => {
  const { page } = await person(chromium.browser, srv.url);
  await login(page, ana.username, ana.password);
  await page.goto('/#/a/sgc/lab02/app1');
  await page.locator('#page-title', { hasText: 'Pătratul' }).waitFor();
  // The token stops working (as after 12 hours, or an admin's revocation).
  const r = await admin.req('DELETE', `/api/v1/users/${ana.username}/tokens`, { ok: false });
  assert.equal(r.status, 204);
  await page.getByLabel('Alegeți fișierele').setInputFiles([{ name: 'patrat.c', mimeType: 'text/plain', buffer: Buffer.from('int main(){return 0;}') }]);
  await page.getByRole('button', { name: 'Trimite' }).click();
  await page.waitForURL(/#\/login\?expired=1$/);
  await page.getByText('Sesiunea a expirat.').waitFor();
  await shot(page, 'input-session-expired');
  await page.getByLabel('Nume de utilizator').fill(ana.username);
  await page.getByLabel('Parolă').fill(ana.password);
  await page.getByRole('button', { name: 'Intră' }).click();
  await page.waitForURL(/#\/a\/sgc\/lab02\/app1$/);
  await page.locator('#page-title', { hasText: 'Pătratul' }).waitFor();
  // The same on a page opened afresh (a reload after the lapse).
  await admin.req('DELETE', `/api/v1/users/${ana.username}/tokens`, { ok: false });
  await page.reload();
  await page.waitForURL(/#\/login\?expired=1$/);
  await login(page, ana.username, ana.password);
  await page.waitForURL(/#\/a\/sgc\/lab02\/app1$/);
});

test('a wrong password is said in words and the person can try again', async () => {
  const { page } = await person(chromium.browser, srv.url);
  await page.goto('/#/login');
  await page.getByLabel('Nume de utilizator').fill(ana.username);
  await page.getByLabel('Parolă').fill('not-the-password');
  await page.getByRole('button', { name: 'Intră' }).click();
  await page.getByRole('alert').getByText('Nume de utilizator sau parolă greșite.').waitFor();
  await login(page, ana.username, ana.password);
});
