// Checks a `liondance compare --report` page in the system chromium
// (headless, through browser.js): it loads with no console error, no page
// error and no failed or network request; every image shown loads; it has
// the expected rows, sorted worst first; the counts are as expected; the
// flip and slide control changes the image shown; "hide passing frames"
// hides exactly those; and it saves a screenshot of the page.
//   node check_report.js INDEX.html --rows N [--counts pass=1,fail=1,...] [--screenshot OUT.png]
// Exit 0 when every check passes, 1 (each failure printed) when one fails,
// 77 when chromium or playwright-core is missing (the ctest's skip code).
'use strict';
const fs = require('fs');
const { openPage, missingTool } = require('./browser');

function parseArguments(argv) {
  const options = { file: null, rows: null, counts: {}, screenshot: null };
  for (let i = 0; i < argv.length; ++i) {
    const arg = argv[i];
    if (arg === '--rows') options.rows = Number(argv[++i]);
    else if (arg === '--screenshot') options.screenshot = argv[++i];
    else if (arg === '--counts')
      for (const item of argv[++i].split(',')) {
        const [name, count] = item.split('=');
        options.counts[name] = Number(count);
      }
    else if (!options.file) options.file = arg;
    else throw new Error(`unexpected argument ${arg}`);
  }
  if (!options.file || options.rows === null) throw new Error('usage: check_report.js INDEX.html --rows N ...');
  return options;
}

async function main() {
  const options = parseArguments(process.argv.slice(2));
  const why = missingTool();
  if (why) {
    console.log(`SKIP: ${why}`);
    return 77;
  }
  const failures = [];
  const check = (ok, message) => {
    if (!ok) failures.push(message);
  };
  const { browser, page, problems, loadMs } = await openPage(options.file);
  try {
    const bytes = fs.statSync(options.file).size;
    // Lazy images load as they come into view: scroll through the page.
    await page.evaluate(async () => {
      for (let y = 0; y < document.body.scrollHeight; y += window.innerHeight / 2) {
        window.scrollTo(0, y);
        await new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 20)));
      }
      const pending = [...document.images].filter((img) => !img.complete);
      await Promise.all(pending.map((img) => new Promise((resolve) => {
        img.addEventListener('load', resolve, { once: true });
        img.addEventListener('error', resolve, { once: true });
      })));
      window.scrollTo(0, 0);
    });
    await page.waitForLoadState('networkidle');
    const broken = await page.evaluate(() =>
      [...document.images].filter((img) => !img.complete || img.naturalWidth === 0).map((img) => img.getAttribute('src')));
    check(broken.length === 0, `images that did not load: ${broken.join(', ')}`);
    const lazy = await page.evaluate(() => [...document.images].filter((img) => img.loading !== 'lazy').length);
    check(lazy === 0, `${lazy} images are not loading="lazy"`);

    // Rows: the expected number, sorted worst first.
    const rows = await page.$$eval('section.pair', (sections) =>
      sections.map((s) => ({
        name: s.querySelector('h2 a').textContent,
        verdict: s.dataset.verdict,
        key: [Number(s.dataset.rank), -Number(s.dataset.overFail), -Number(s.dataset.max), -Number(s.dataset.mean)],
      })));
    check(rows.length === options.rows, `${rows.length} rows, expected ${options.rows}`);
    for (let i = 1; i < rows.length; ++i) {
      const [p, q] = [rows[i - 1].key, rows[i].key];
      const j = p.findIndex((value, k) => value !== q[k]);
      check(j < 0 || p[j] < q[j], `rows not worst first: ${rows[i - 1].name} (${rows[i - 1].verdict}) before ${rows[i].name} (${rows[i].verdict})`);
    }
    for (const [name, expected] of Object.entries(options.counts)) {
      const shown = await page.$eval(`.counts .${name}`, (e) => Number(e.dataset.count)).catch(() => null);
      check(shown === expected, `count of ${name}: ${shown}, expected ${expected}`);
      const listed = rows.filter((r) => r.verdict === name).length;
      check(listed === expected, `rows of ${name}: ${listed}, expected ${expected}`);
    }
    const data = await page.$eval('#compare-data', (e) => JSON.parse(e.textContent)).catch(() => null);
    check(data && data.pairs && data.pairs.length === options.rows, 'the inlined data does not list every pair');

    // The flip/slide control of the worst compared row.
    // (The first one on the page: rows are worst first, so the most different pair.)
    const viewer = page.locator('section.pair .viewer').first();
    const compared = rows.filter((r) => ['pass', 'warn', 'fail'].includes(r.verdict)).length;
    const viewers = await page.locator('section.pair .viewer').count();
    check(viewers === compared, `${viewers} flip/slide viewers for ${compared} compared pairs`);
    if (viewers > 0) {
      await viewer.scrollIntoViewIfNeeded();
      const stack = viewer.locator('.stack');
      const box = await stack.boundingBox();
      const topAt = (fx) => page.evaluate(([x, y]) => {
        const e = document.elementFromPoint(x, y);
        return e ? e.className : null;
      }, [box.x + fx * box.width, box.y + box.height / 2]);
      check((await topAt(0.25)) === 'under' && (await topAt(0.75)) === 'over',
            'at 50 the viewer does not show the reference left and the new image right');
      await viewer.locator('button.flip').click();
      check((await viewer.getAttribute('data-showing')) === 'reference', 'flip does not show the reference');
      check((await topAt(0.75)) === 'under', 'after flip the new image still covers the right half');
      const flipped = await stack.screenshot();
      await viewer.locator('button.flip').click();
      check((await viewer.getAttribute('data-showing')) === 'new', 'a second flip does not show the new image');
      check((await topAt(0.25)) === 'over', 'after the second flip the reference still shows');
      const back = await stack.screenshot();
      // The pixels change too, where the images differ visibly (a mean error
      // over 0.002: a pixel or two may vanish where the image is shown scaled down).
      const differs = Number(await viewer.evaluate((e) => e.closest('section.pair').dataset.mean)) > 0.002;
      check(!differs || !flipped.equals(back), 'flipping between reference and new does not change the pixels shown');
      await viewer.locator('input.slide').fill('30');
      const clip = await viewer.locator('img.over').evaluate((e) => e.style.clipPath);
      check(/30%/.test(clip), `the slider at 30 clips the new image as "${clip}"`);
    }
    // "hide passing frames" hides exactly the passing rows, and shows them again.
    const visible = () => page.$$eval('section.pair', (all) =>
      all.filter((e) => e.offsetParent !== null).map((e) => e.dataset.verdict));
    await page.locator('#hide-pass').check();
    const hidden = await visible();
    check(hidden.length === rows.filter((r) => r.verdict !== 'pass').length && !hidden.includes('pass'),
          `with passing frames hidden, ${hidden.length} rows show (${[...new Set(hidden)].join(', ')})`);
    await page.locator('#hide-pass').uncheck();
    check((await visible()).length === rows.length, 'unhiding the passing frames does not show every row');
    check(problems.length === 0, problems.join('\n'));
    if (options.screenshot) {
      await page.evaluate(() => window.scrollTo(0, 0));
      await page.screenshot({ path: options.screenshot, fullPage: false });
    }
    console.log(`report ${options.file}: ${rows.length} rows, ${bytes} bytes of HTML, loaded in ${loadMs} ms`);
  } finally {
    await browser.close();
  }
  for (const failure of failures) console.log(`FAIL: ${failure}`);
  return failures.length ? 1 : 0;
}

main().then((code) => process.exit(code), (error) => {
  console.error(error);
  process.exit(1);
});
