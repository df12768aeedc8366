// Opens a local HTML report in Debian's chromium, headless, through
// playwright-core (pinned in node/package.json, installed by
// scripts/setup-node.sh; it downloads no browser). Shared by the report
// checks (check_report.js here; scripts/sweep's report.html check):
//   const { openPage } = require('./browser');
//   const { browser, page, problems } = await openPage('/path/index.html');
//   ... checks on page ...; problems: console errors, page errors, failed
//   requests (each a line); await browser.close();
// openPage(path, { warnings: true }) counts console warnings as problems too.
// CHROMIUM overrides the browser's path (default /usr/bin/chromium).
'use strict';
const fs = require('fs');
const path = require('path');
const { pathToFileURL } = require('url');

const chromiumPath = process.env.CHROMIUM || '/usr/bin/chromium';

/// Why the browser check cannot run here, or null: chromium or playwright-core missing.
function missingTool() {
  if (!fs.existsSync(chromiumPath)) return `no chromium at ${chromiumPath} (scripts/setup.sh installs it)`;
  try {
    require.resolve('playwright-core', { paths: [path.join(__dirname, 'node')] });
  } catch (e) {
    return 'playwright-core is not installed (run scripts/setup-node.sh)';
  }
  return null;
}

function playwright() {
  return require(require.resolve('playwright-core', { paths: [path.join(__dirname, 'node')] }));
}

/// Launches chromium and loads `file` (a path) as file://; waits for the load
/// event and for the network to be idle. Every console error, uncaught page
/// error and failed or refused request is collected in `problems`.
async function openPage(file, { width = 1366, height = 768, warnings = false } = {}) {
  const { chromium } = playwright();
  const browser = await chromium.launch({
    executablePath: chromiumPath,
    headless: true,
    // As root chromium refuses to start without --no-sandbox.
    args: ['--no-sandbox', '--disable-gpu', '--disable-dev-shm-usage'],
  });
  const page = await browser.newPage({ viewport: { width, height } });
  const problems = [];
  page.on('console', (message) => {
    const type = message.type();
    if (type === 'error' || (warnings && type === 'warning')) problems.push(`console ${type}: ${message.text()}`);
  });
  page.on('pageerror', (error) => problems.push(`page error: ${error.message}`));
  page.on('requestfailed', (request) =>
    problems.push(`failed request: ${request.url()} (${request.failure() ? request.failure().errorText : '?'})`));
  page.on('request', (request) => {
    const url = request.url();
    if (!url.startsWith('file:') && !url.startsWith('data:')) problems.push(`network request: ${url}`);
  });
  const started = Date.now();
  await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: 'load' });
  const loadMs = Date.now() - started;
  return { browser, page, problems, loadMs };
}

module.exports = { openPage, missingTool, chromiumPath };
