#!/usr/bin/env node
// Opens a scripts/sweep report.html in headless chromium and checks it as a
// reader would use it: it loads with no console error, no page error and no
// failed request; it has one row a variant; clicking a header sorts the rows
// by that column (ascending, then descending, blanks last, ties in id order);
// every thumbnail loads and links to a frame that exists; every plot loads.
// Saves a full-page screenshot and prints the load time.
//   check_sweep_report.js REPORT.html --rows N --plots N --screenshot PNG
//                         [--sort COLUMN]... [--expect COLUMN:asc|desc=ID,ID,...]...
// --sort clicks a column's header twice and checks each order is sorted;
// --expect also names the ids' order after the first (asc) or second (desc)
// click.
// Opens the page with browser.js (Debian's chromium through the pinned
// playwright-core; CHROMIUM overrides the browser's path), which collects
// console errors, page errors and failed or off-folder requests; console
// warnings fail this check too.
// Exit 0 pass, 1 fail, 77 skipped (no chromium or no playwright-core).
'use strict';
const fs = require('fs');
const path = require('path');
const { openPage, missingTool } = require('./browser');

function usage(message) {
  console.error(`check_sweep_report: ${message}`);
  console.error(
      'usage: check_sweep_report.js REPORT.html --rows N --plots N --screenshot PNG [--sort COLUMN]...');
  process.exit(2);
}

function parseArgs(argv) {
  const a = {sort: [], expect: {}};
  for (let i = 0; i < argv.length; i++) {
    const arg = argv[i];
    const next = () => {
      if (i + 1 >= argv.length) usage(`${arg} needs a value`);
      return argv[++i];
    };
    if (arg === '--rows')
      a.rows = Number(next());
    else if (arg === '--plots')
      a.plots = Number(next());
    else if (arg === '--screenshot')
      a.screenshot = next();
    else if (arg === '--sort')
      a.sort.push(next());
    else if (arg === '--expect') {
      const m = /^(.+):(asc|desc)=(.+)$/.exec(next());
      if (!m) usage('--expect takes COLUMN:asc|desc=ID,ID,...');
      a.expect[`${m[1]}:${m[2]}`] = m[3].split(',').join(' ');
      if (!a.sort.includes(m[1])) a.sort.push(m[1]);
    } else if (!a.report && !arg.startsWith('--'))
      a.report = arg;
    else
      usage(`unknown argument ${arg}`);
  }
  if (!a.report || !Number.isInteger(a.rows) || !Number.isInteger(a.plots) || !a.screenshot)
    usage('missing arguments');
  return a;
}

// What the page's table holds: header labels and, for each row in shown order, the id and cell texts.
function readTable() {
  const table = document.getElementById('variants');
  const headers =
      Array.from(table.tHead.rows[0].cells).map((c) => c.textContent.replace(/[\u25B2\u25BC]/g, '').trim());
  const rows = Array.from(table.tBodies[0].rows)
                   .map((r) => ({
                          id: r.getAttribute('data-variant'),
                          order: Number(r.getAttribute('data-order')),
                          cells: Array.from(r.cells).map((c) => c.textContent),
                          keys: Array.from(r.cells).map(
                              (c) => (c.hasAttribute('data-k') ? c.getAttribute('data-k') : c.textContent)),
                        }));
  return {headers, rows};
}

// Every image scrolled into view (lazy ones load then) and waited for.
async function loadImages() {
  const images = Array.from(document.images);
  for (const img of images) {
    img.scrollIntoView();
    if (!img.complete) {
      await new Promise((resolve) => {
        img.addEventListener('load', resolve, {once: true});
        img.addEventListener('error', resolve, {once: true});
        setTimeout(resolve, 5000);
      });
    }
  }
  window.scrollTo(0, 0);
  return images.map((img) => ({
                      src: img.getAttribute('src'),
                      href: img.parentElement && img.parentElement.tagName === 'A' ?
                          img.parentElement.getAttribute('href') :
                          null,
                      plot: img.classList.contains('plot'),
                      loading: img.getAttribute('loading'),
                      width: img.naturalWidth,
                    }));
}

function compareKeys(a, b) {
  const x = Number(a);
  const y = Number(b);
  if (!Number.isNaN(x) && !Number.isNaN(y)) return x - y;
  return a < b ? -1 : a > b ? 1 : 0;
}

// The rows' order is sorted by column: non-blank keys first in the direction, ties in id order, blanks last
// in id order.
function checkSorted(rows, column, descending) {
  const problems = [];
  for (let i = 1; i < rows.length; i++) {
    const a = rows[i - 1];
    const b = rows[i];
    const ka = a.keys[column];
    const kb = b.keys[column];
    let bad = false;
    if (ka === '' && kb !== '')
      bad = true;
    else if (ka !== '' && kb !== '') {
      const c = descending ? -compareKeys(ka, kb) : compareKeys(ka, kb);
      bad = c > 0 || (c === 0 && a.order > b.order);
    } else if (ka === '' && kb === '')
      bad = a.order > b.order;
    if (bad) problems.push(`${a.id} (${ka}) before ${b.id} (${kb})`);
  }
  return problems;
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const why = missingTool();
  if (why) {
    console.log(`skipped: ${why}`);
    process.exit(77);
  }
  const report = path.resolve(a.report);
  const dir = path.dirname(report);
  const failures = [];
  const fail = (m) => failures.push(m);

  const {browser, page, problems, loadMs} = await openPage(report, {height: 800, warnings: true});
  try {
    const timing = await page.evaluate(() => {
      const t = performance.getEntriesByType('navigation')[0];
      return t ? {dom: Math.round(t.domContentLoadedEventEnd), load: Math.round(t.loadEventEnd)} : null;
    });

    const first = await page.evaluate(readTable);
    if (first.rows.length !== a.rows) fail(`${first.rows.length} rows, expected ${a.rows}`);
    if (first.rows.some((r, i) => r.order !== i)) fail('rows not in id order at first');

    // Sorting: each asked column, clicked once (ascending) then again (descending).
    for (const name of a.sort) {
      const column = first.headers.indexOf(name);
      if (column < 0) {
        fail(`no column "${name}" (columns: ${first.headers.join(', ')})`);
        continue;
      }
      for (const descending of [false, true]) {
        const sortMs = await page.evaluate((c) => {
          const t = performance.now();
          document.getElementById('variants').tHead.rows[0].cells[c].click();
          return Math.round(performance.now() - t);
        }, column);
        const now = await page.evaluate(readTable);
        if (now.rows.length !== a.rows) fail(`after sorting by ${name}: ${now.rows.length} rows`);
        for (const p of checkSorted(now.rows, column, descending).slice(0, 5))
          fail(`sorted by ${name} ${descending ? 'descending' : 'ascending'}: ${p}`);
        const shown = now.rows.map((r) => r.id).join(' ');
        console.log(`sorted by ${name} ${descending ? 'descending' : 'ascending'} (${sortMs} ms): ${shown}`);
        const expected = a.expect[`${name}:${descending ? 'desc' : 'asc'}`];
        if (expected !== undefined && shown !== expected)
          fail(
              `sorted by ${name} ${descending ? 'descending' : 'ascending'}: ${shown}, expected ${expected}`);
        if (name === 'variant' && descending && shown !== first.rows.map((r) => r.id).reverse().join(' '))
          fail(`variant descending is not the ids reversed: ${shown}`);
      }
    }

    // Thumbnails: lazy, linked to their frame, which exists and loads; plots load.
    const images = await page.evaluate(loadImages);
    const thumbs = images.filter((i) => !i.plot);
    const plots = images.filter((i) => i.plot);
    for (const t of thumbs) {
      if (t.loading !== 'lazy') fail(`thumbnail ${t.src} is not loading="lazy"`);
      if (!t.href || t.href !== t.src) fail(`thumbnail ${t.src} does not link to its frame (${t.href})`);
      if (/^[a-z]+:|^\//i.test(t.src)) fail(`thumbnail ${t.src} is not a relative link`);
      if (!fs.existsSync(path.join(dir, decodeURI(t.src)))) fail(`thumbnail ${t.src}: no such file`);
      if (!t.width) fail(`thumbnail ${t.src} did not load`);
    }
    if (plots.length !== a.plots) fail(`${plots.length} plots, expected ${a.plots}`);
    for (const p of plots) {
      if (!fs.existsSync(path.join(dir, decodeURI(p.src)))) fail(`plot ${p.src}: no such file`);
      if (!p.width) fail(`plot ${p.src} did not load`);
    }
    const bytes = fs.statSync(report).size;
    fs.mkdirSync(path.dirname(path.resolve(a.screenshot)), {recursive: true});
    await page.screenshot({path: a.screenshot, fullPage: true});
    console.log(
        `report: ${bytes} bytes, ${first.rows.length} rows, ${thumbs.length} thumbnails, ${
            plots.length} plots; ` +
            `loaded in ${loadMs} ms (DOMContentLoaded ${timing && timing.dom} ms, load ${
                timing && timing.load} ms); screenshot ${a.screenshot}`,
    );
  } finally {
    await browser.close();
  }
  failures.push(...problems);
  if (failures.length) {
    for (const f of failures) console.log(`FAIL: ${f}`);
    process.exit(1);
  }
  console.log('sweep report: loads clean, rows, sorting, thumbnails and plots as expected');
}

main().catch((e) => {
  console.log(`FAIL: ${e.stack || e}`);
  process.exit(1);
});
