// Loads a page of the HTML gallery in headless Chromium over the DevTools pipe and reports
// what a reader would meet: console errors, exceptions, failed loads, images without alt text
// or size, and where arrow keys lead.
//   [VIEWPORT=WxH[xDPR]] [WALK=1] [CLICKS="SELECTOR;SELECTOR"] node check_reader.js CHROMIUM URL [KEY...]
// Prints "error: ...", "image-without-alt: SRC", "image-without-size: SRC", "broken-image: SRC",
// "images: N", "lettering: LINE | LINE…", "lettering-px: N" (the smallest line of lettering
// the reader sees),
// "lettering-font: loaded|missing", in the guided view "shown-picture: FILE" (the panel's picture
// shown) and "picture-density: N" (its image pixels per device pixel across), "way-on: visible"
// or "way-on: below", "strip-density: N" (the strip's least image pixels per device pixel), "panel-buttons: shown|none" (the guided view's Previous and Next) (the page view's Next link, without scrolling), "at: URL", per key
// "after KEY: URL" and per selector "after click SELECTOR: URL" (a mouse click at the middle
// of the element).
'use strict';
const { spawn } = require('child_process');
const fs = require('fs');
const os = require('os');
const path = require('path');

const [chromium, startUrl, ...keys] = process.argv.slice(2);
const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'gamecomic-chromium-'));
const browser = spawn(chromium, [
  '--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync',
  '--allow-file-access-from-files', '--user-data-dir=' + profile, '--remote-debugging-pipe',
  'about:blank',
], { stdio: ['ignore', 'ignore', 'ignore', 'pipe', 'pipe'] });

let buffer = '';
let nextId = 1;
const pending = new Map();
const listeners = [];
browser.stdio[4].on('data', (chunk) => {
  buffer += chunk.toString('utf8');
  let end;
  while ((end = buffer.indexOf('\0')) >= 0) {
    const message = JSON.parse(buffer.slice(0, end));
    buffer = buffer.slice(end + 1);
    if (message.id && pending.has(message.id)) {
      pending.get(message.id)(message);
      pending.delete(message.id);
    } else {
      for (const listener of listeners) listener(message);
    }
  }
});

function send(method, params = {}, sessionId = undefined) {
  const id = nextId++;
  const message = { id, method, params };
  if (sessionId) message.sessionId = sessionId;
  browser.stdio[3].write(JSON.stringify(message) + '\0');
  return new Promise((resolve, reject) => {
    pending.set(id, (reply) => (reply.error ? reject(new Error(method + ': ' + reply.error.message))
                                            : resolve(reply.result)));
  });
}

const sleep = (ms) => new Promise((resolve) => setTimeout(resolve, ms));  // retries and waits only

async function main() {
  const { targetId } = await send('Target.createTarget', { url: 'about:blank' });
  const { sessionId } = await send('Target.attachToTarget', { targetId, flatten: true });
  listeners.push((message) => {
    if (message.sessionId !== sessionId) return;
    const p = message.params;
    if (message.method === 'Runtime.exceptionThrown') {
      console.log('error: exception ' + (p.exceptionDetails.exception?.description || p.exceptionDetails.text));
    } else if (message.method === 'Runtime.consoleAPICalled' && (p.type === 'error' || p.type === 'assert')) {
      console.log('error: console ' + p.args.map((a) => a.value ?? a.description).join(' '));
    } else if (message.method === 'Log.entryAdded' && p.entry.level === 'error') {
      console.log('error: log ' + p.entry.text + ' ' + (p.entry.url || ''));
    } else if (message.method === 'Network.loadingFailed' && !p.canceled) {
      console.log('error: load failed ' + p.errorText);
    }
  });
  for (const domain of ['Runtime', 'Log', 'Page', 'Network']) await send(domain + '.enable', {}, sessionId);
  if (process.env.VIEWPORT) {  // "375x812": a phone's screen
    const [width, height, ratio] = process.env.VIEWPORT.split('x').map(Number);
    await send('Emulation.setDeviceMetricsOverride',
               { width, height, deviceScaleFactor: ratio || 1, mobile: false }, sessionId);
  }
  const evaluate = async (expression) =>
    (await send('Runtime.evaluate', { expression, awaitPromise: true, returnByValue: true }, sessionId)).result.value;
  // A load is over when the main frame's latest document has fired its load event and no
  // navigation the page asked for (the level switch's redirect) is still on its way.
  await send('Page.setLifecycleEventsEnabled', { enabled: true }, sessionId);
  const { frameTree } = await send('Page.getFrameTree', {}, sessionId);
  const mainFrame = frameTree.frame.id;
  let loader = null, requested = false, loadedLoader = null, onSettled = null;
  const settle = () => {
    if (onSettled && !requested && loader && loadedLoader === loader) onSettled();
  };
  listeners.push((message) => {
    if (message.sessionId !== sessionId) return;
    const p = message.params;
    if (message.method === 'Page.frameRequestedNavigation' && p.frameId === mainFrame) {
      requested = true;
    } else if (message.method === 'Page.frameNavigated' && p.frame.id === mainFrame) {
      loader = p.frame.loaderId;
      requested = false;
    } else if (message.method === 'Page.lifecycleEvent' && p.frameId === mainFrame && p.name === 'load') {
      loadedLoader = p.loaderId;
    }
    settle();
  });
  // Set when the page asks to leave for another document.
  let leaving = false;
  listeners.push((message) => {
    if (message.sessionId === sessionId && message.method === 'Page.frameRequestedNavigation' &&
        message.params.frameId === mainFrame) leaving = true;
  });
  // What a key or a click did: 'left' (another document was asked for), 'moved' (the view or
  // the address changed) or, after ten seconds of neither, 'still'.
  const changed = async (before) => {
    for (let wait = 0; wait < 200; ++wait) {
      if (leaving) return 'left';
      if ((await evaluate(where)) !== before) return 'moved';
      await sleep(50);
    }
    return 'still';
  };
  const settled = (timeout) =>
    new Promise((resolve) => {
      const timer = setTimeout(() => { onSettled = null; resolve(false); }, timeout);
      onSettled = () => { clearTimeout(timer); onSettled = null; resolve(true); };
    });
  const navigate = async (url) => {
    loader = null;
    loadedLoader = null;
    requested = false;
    const done = settled(10000);
    await send('Page.navigate', { url }, sessionId);
    return done;
  };
  // From a blank page: the same address with a #fragment would be no new load at all.
  const load = async (url) => {
    await navigate('about:blank');
    if (!(await navigate(url))) console.log('error: ' + url + ' did not finish loading');
  };

  const where = `location.href + ' ' + (document.querySelector('figure.page') || {}).style?.transform`;
  // The heights of the lines of lettering a reader sees: every line in the page view; in the
  // guided view those of the panel shown, on the screen.
  const seenLines = `() => {
    const shown = document.body.classList.contains('guided')
      ? document.getElementById(decodeURIComponent(location.hash.slice(1))) : null;
    const area = shown ? shown.getBoundingClientRect() : null;
    const heights = [];
    for (const line of document.querySelectorAll('.lettering text')) {
      const box = line.getBoundingClientRect();
      const x = box.left + box.width / 2, y = box.top + box.height / 2;
      if (area && (x < Math.max(0, area.left) || x > Math.min(innerWidth, area.right) ||
                   y < Math.max(0, area.top) || y > Math.min(innerHeight, area.bottom))) continue;
      heights.push(box.height);
    }
    return heights;
  }`;
  await load(startUrl);
  const report = await evaluate(`(async () => {
    const images = [...document.images];
    const out = [];
    for (const image of images) {
      const src = image.getAttribute('src');
      if (!image.hasAttribute('alt') || image.getAttribute('alt').trim() === '') out.push('image-without-alt: ' + src);
      if (!image.getAttribute('width') || !image.getAttribute('height')) out.push('image-without-size: ' + src);
      image.loading = 'eager';
      try { await image.decode(); } catch (e) { out.push('broken-image: ' + src); }
    }
    out.push('images: ' + images.length);
    // The live lettering: its words, the smallest line box in CSS pixels, its font loaded.
    await document.fonts.ready;
    const lines = [...document.querySelectorAll('.lettering text')];
    out.push('lettering: ' + lines.map((line) => line.textContent).join(' | '));
    if (lines.length) {
      const seen = (${seenLines})();
      if (seen.length) out.push('lettering-px: ' + Math.min(...seen).toFixed(1));
      const family = getComputedStyle(lines[0]).fontFamily;
      out.push('lettering-font: ' + (document.fonts.check('12px ' + family) ? 'loaded' : 'missing'));
    }
    const shown = document.body.classList.contains('guided')
      ? document.getElementById(decodeURIComponent(location.hash.slice(1))) : null;
    if (shown) {
      out.push('shown-picture: ' + shown.currentSrc.split('/').pop());
      const across = shown.getBoundingClientRect().width * devicePixelRatio;
      out.push('picture-density: ' + (shown.naturalWidth / across).toFixed(2));
    }
    const strip = [...document.querySelectorAll('.strip-panel img')];
    if (strip.length) {
      const densities = strip.map((image) =>
        image.naturalWidth / (image.getBoundingClientRect().width * devicePixelRatio));
      out.push('strip-density: ' + Math.min(...densities).toFixed(2));
    }
    const guide = document.querySelector('.guide');
    if (guide) out.push('panel-buttons: ' + (guide.getClientRects().length ? 'shown' : 'none'));
    const next = document.querySelector('.turn-bar .next');
    if (next && !document.body.classList.contains('guided')) {
      const box = next.getBoundingClientRect();
      out.push('way-on: ' + (box.width > 0 && box.bottom <= innerHeight ? 'visible' : 'below'));
    }
    out.push('at: ' + location.href);
    return out;
  })()`);
  for (const line of report) console.log(line);

  // WALK=1: space, again and again, through every panel (and every screenful of one) of the
  // page, until the next page loads: "walk: N steps through ID ID…" (the panels in the order
  // shown) and "walk-lettering-px: N", the smallest line seen on the way.
  if (process.env.WALK) {
    let steps = 0, smallest = Infinity;
    const visited = [];
    for (; steps < 400; ++steps) {
      await evaluate('document.fonts.ready.then(() => true)');
      smallest = Math.min(smallest, ...(await evaluate('(' + seenLines + ')()')));
      const panel = await evaluate('location.hash.slice(1)');
      if (visited[visited.length - 1] !== panel) visited.push(panel);
      const before = await evaluate(where);
      loadedLoader = null;
      leaving = false;
      const loaded = settled(10000);
      for (const type of ['keyDown', 'keyUp']) {
        await send('Input.dispatchKeyEvent', { type, key: ' ', code: 'Space', windowsVirtualKeyCode: 32 }, sessionId);
      }
      // The key either moves the view or asks for the next page: whichever happens first.
      const outcome = await changed(before);
      if (outcome === 'left') {
        await loaded;  // the next page
        break;
      }
      if (outcome === 'still') break;  // the end of the book
    }
    console.log('walk: ' + (steps + 1) + ' steps through ' + visited.join(' '));
    if (isFinite(smallest)) console.log('walk-lettering-px: ' + smallest.toFixed(1));
  }

  for (const selector of (process.env.CLICKS || '').split(';').filter(Boolean)) {
    await load(startUrl);
    const box = await evaluate(`(() => {
      const element = document.querySelector(${JSON.stringify(selector)});
      if (!element) return null;
      const r = element.getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    })()`);
    if (!box) {
      console.log('error: no ' + selector);
      continue;
    }
    // The view fitted again once the lettering's font is in: then the click.
    await evaluate('document.fonts.ready.then(() => new Promise((done) => ' +
                   'requestAnimationFrame(() => requestAnimationFrame(() => done(true)))))');
    const before = await evaluate(where);
    loadedLoader = null;
    leaving = false;
    const loaded = settled(10000);
    for (const type of ['mousePressed', 'mouseReleased']) {
      await send('Input.dispatchMouseEvent', { type, x: box.x, y: box.y, button: 'left', clickCount: 1 }, sessionId);
    }
    if ((await changed(before)) === 'left') await loaded;
    // The new page's script has placed the reader (its address says the panel shown).
    await evaluate('new Promise((done) => { const ready = () => requestAnimationFrame(() => ' +
                   'requestAnimationFrame(() => done(true))); if (document.readyState === ' +
                   "'complete') ready(); else addEventListener('load', ready); })");
    console.log('after click ' + selector + ': ' + (await evaluate('location.href')));
  }

  for (const key of keys) {
    await load(startUrl);
    loadedLoader = null;
    const moved = settled(3000);
    const code = { ArrowRight: 39, ArrowLeft: 37, ' ': 32 }[key] || 0;
    for (const type of ['keyDown', 'keyUp']) {
      await send('Input.dispatchKeyEvent', { type, key, code: key, windowsVirtualKeyCode: code }, sessionId);
    }
    await moved;
    console.log('after ' + key + ': ' + (await evaluate('location.href')));
  }
}

main()
  .catch((error) => console.log('error: ' + error.message))
  .finally(async () => {
    const exited = new Promise((resolve) => browser.once('exit', resolve));
    browser.kill();
    await exited;
    // Chromium's helper processes may still be writing to the profile for a moment.
    for (let attempt = 0; attempt < 20; attempt++) {
      try {
        fs.rmSync(profile, { recursive: true, force: true });
        break;
      } catch (error) {
        await sleep(250);
      }
    }
    process.exit(0);
  });
