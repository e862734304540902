// Debian's Chromium driven by playwright-core (nothing downloaded), the checks every page gets
// (axe-core's WCAG A/AA rules: labels, contrast, names; nothing wider than the screen), and
// screenshots kept as test artefacts.
import fs from 'node:fs';
import path from 'node:path';
import { createRequire } from 'node:module';
import assert from 'node:assert/strict';
import { chromium } from 'playwright-core';

const require = createRequire(import.meta.url);
const axeSource = fs.readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');

export const DESKTOP = { width: 1280, height: 900 };
export const PHONE = { width: 390, height: 844 };

// Without the background-networking flags Chromium's own connections are refused by a closed
// network and slow every start. Playwright gives each launch a fresh profile of its own
// (--user-data-dir in a temporary folder, removed on close).
const FLAGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--disable-dev-shm-usage'];

export async function launch() {
  const executablePath = process.env.GLGRADE_CHROMIUM || '/usr/bin/chromium';
  const browser = await chromium.launch({ executablePath, headless: true, args: FLAGS });
  return { browser, close: () => browser.close() };
}

// A person at a screen: a context of their own (their own tab's session), messages of the
// page's console that are errors collected for the test to check.
export async function person(browser, base, viewport = DESKTOP, options = {}) {
  const context = await browser.newContext({ viewport, baseURL: base, acceptDownloads: true,
    locale: 'ro-RO', timezoneId: 'UTC', ...options });
  const page = await context.newPage();
  const errors = [];
  // Chromium's console names no address for a failed load: the response does.
  page.on('console', (m) => {
    if (m.type() === 'error' && !m.text().startsWith('Failed to load resource')) errors.push(m.text());
  });
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`${r.status()} ${new URL(r.url()).pathname}`); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.setDefaultTimeout(30000);
  return { context, page, errors };
}

const artefacts = process.env.GLGRADE_WEB_ARTEFACTS
  || path.join(process.cwd(), 'web-artefacts');

// Pictures load as they come near the screen: a person scrolling down would see them all.
export async function settle(page) {
  await page.evaluate(async () => {
    const step = window.innerHeight;
    for (let y = 0; y < document.documentElement.scrollHeight; y += step) {
      window.scrollTo(0, y);
      await new Promise((r) => setTimeout(r, 50));
    }
    for (const box of document.querySelectorAll('[role=region]')) box.scrollIntoView();
    const until = Date.now() + 10000;
    while (document.querySelector('img.pending:not(.broken)') && Date.now() < until)
      await new Promise((r) => setTimeout(r, 50));
    window.scrollTo(0, 0);
  });
}

export async function shot(page, name) {
  fs.mkdirSync(artefacts, { recursive: true });
  await settle(page);
  const file = path.join(artefacts, `${name}.png`);
  await page.screenshot({ path: file, fullPage: true });
  return file;
}

export async function login(page, username, password) {
  try {
    // Already on it (sent there by a lapsed session): going again would only race its render.
    if (!/#\/login/.test(page.url())) await page.goto('/#/login');
    await page.getByLabel(/Nume de utilizator|User name/).fill(username);
    await page.getByLabel(/^(Parolă|Password)$/).fill(password);
    await page.getByRole('button', { name: /^(Intră|Log in)$/ }).click();
    await page.locator('#page-title').filter({ hasNotText: /Autentificare|Log in/ }).waitFor();
  } catch (e) {
    // What the page showed instead, for whoever reads the failure.
    await shot(page, `failed-login-${username}`).catch(() => {});
    const main = await page.locator('main').textContent({ timeout: 1000 }).catch(() => '?');
    e.message += `\n  at ${page.url()}, the page said: ${main.slice(0, 500)}`;
    throw e;
  }
}

// axe-core's WCAG 2 A and AA rules on what the page shows now; returns the violations.
export async function accessibility(page) {
  // Evaluated by the driver, which the pages' Content-Security-Policy does not stop (a <script>
  // tag would be).
  if (!(await page.evaluate(() => !!window.axe))) await page.evaluate(axeSource);
  return page.evaluate(async () => {
    const r = await window.axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa', 'wcag21a', 'wcag21aa'] } });
    return r.violations.map((v) => ({ id: v.id, impact: v.impact, help: v.help,
      nodes: v.nodes.slice(0, 5).map((n) => n.target.join(' ')) }));
  });
}

// Whether anything sticks out sideways (a phone would have to scroll the page, not a table).
export async function overflow(page) {
  return page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
}

// What every page must pass where it is shown: no WCAG A/AA violation, nothing sideways.
export async function noViolations(page, where) {
  const v = await accessibility(page);
  assert.deepEqual(v, [], `${where}: accessibility violations ${JSON.stringify(v, null, 1)}`);
  assert.ok((await overflow(page)) <= 0, `${where}: the page is wider than the screen`);
}
