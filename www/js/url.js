// Shareable links: `…/?behavior=jump&terrain=slippery&armsLocked=1&speed=0.25`.
//
// The option parameters are the library's options, by name: every key of
// `demo.options()` (the options table of src/world/options.rs), each value
// read with the type the library gives it (a boolean: 1/0, true/false, on/off;
// a number; a string) and set through the same path as the page's controls,
// so a refused value is the library's error on the page, never a crash. Three
// more belong to the page: `speed` (the simulation speed, 0.05–4),
// `autoplay` (0: start paused) and `behavior` (started at t = 0.5 s after the
// start, as the native scenarios and the browser test do, so that the run
// does not depend on how fast the machine loads the page). The address bar
// follows the page: after each change it holds the link to what is shown.

import { $, showError, guarded } from './errors.js';
import { setOption } from './controls.js';

/** The page's own parameters (not options of the library). */
// (`robot` is read by robots.js before the Demo is made: `?robot=unitree_g1`.)
const PAGE_PARAMS = ['robot', 'speed', 'autoplay', 'lesson'];
/** When a behavior given in the link starts (s of simulated time after the start). */
export const LINK_BEHAVIOR_TIME = 0.5;

const TRUE = ['1', 'true', 'yes', 'on'];
const FALSE = ['0', 'false', 'no', 'off'];

/** A parameter's text as a value of the type `like` has (the option's current value); throws with a sentence. */
export function parseParam(name, text, like) {
  switch (typeof like) {
    case 'boolean': {
      const t = text.toLowerCase();
      if (TRUE.includes(t)) return true;
      if (FALSE.includes(t)) return false;
      throw new Error(`'${name}' is a yes/no option: use 1 or 0 (true/false), got "${text}"`);
    }
    case 'number': {
      const x = Number(text);
      if (text.trim() === '' || !Number.isFinite(x)) throw new Error(`'${name}' is a number, got "${text}"`);
      return x;
    }
    case 'object': {
      // A record (taskWeights, stackLevels): its JSON.
      try {
        return JSON.parse(text);
      } catch {
        throw new Error(`'${name}' is a JSON object, e.g. ${JSON.stringify(like)}; got "${text.slice(0, 40)}"`);
      }
    }
    default:
      return text;
  }
}

/** A value as it goes into a link. */
const paramText = (v) => (typeof v === 'boolean' ? (v ? '1' : '0') : typeof v === 'object' ? JSON.stringify(v) : String(v));

/**
 * Applies the page's URL parameters to a freshly started app: options, speed,
 * autoplay, then the behavior. Returns what it did ({ options, behavior,
 * speed, paused, refused: [..] }) for the tests; problems go to the banner.
 */
export function applyUrl(app, search = window.location.search) {
  const params = new URLSearchParams(search);
  const demo = app.demo;
  // What a link leaves out: the page as it starts without parameters.
  app.linkBaseline = { options: demo.options(), speed: app.speed };
  const current = demo.options();
  const done = { options: {}, behavior: null, speed: app.speed, paused: app.paused, refused: [] };
  const refuse = (name, why) => done.refused.push(`${name}: ${why}`);
  let behavior = null;
  for (const [name, text] of params) {
    if (PAGE_PARAMS.includes(name)) continue;
    if (name === 'behavior') {
      behavior = text;
      continue;
    }
    if (!(name in current)) {
      refuse(name, `not an option (options: ${[...Object.keys(current), ...PAGE_PARAMS].join(', ')})`);
      continue;
    }
    let value;
    try {
      value = parseParam(name, text, current[name]);
    } catch (e) {
      refuse(name, e.message);
      continue;
    }
    if (setLinkOption(app, name, value)) done.options[name] = value;
    else refuse(name, `refused: ${window.ptsc.messages.at(-1)?.message ?? 'see the banner'}`);
  }
  if (params.has('speed')) {
    const x = Number(params.get('speed'));
    if (Number.isFinite(x) && x >= 0.05 && x <= 4) setSpeed(app, x);
    else refuse('speed', `must be a number in 0.05..4, got "${params.get('speed')}"`);
    done.speed = app.speed;
  }
  if (params.has('autoplay')) {
    try {
      if (!parseParam('autoplay', params.get('autoplay'), true)) app.setPaused(true);
    } catch (e) {
      refuse('autoplay', e.message);
    }
  }
  if (behavior !== null) {
    if (!app.info.capabilities.behaviors.includes(behavior)) {
      refuse('behavior', `"${behavior}" is not one of ${app.info.capabilities.behaviors.join(', ')}`);
    } else if (behavior !== 'balance') {
      // From the start, at a fixed simulated time (not after a wall-clock delay).
      guarded('Link', () => demo.time < LINK_BEHAVIOR_TIME && demo.advance(LINK_BEHAVIOR_TIME - demo.time));
      app.trigger(behavior);
      done.behavior = behavior;
    }
  }
  if (params.has('lesson') && !app.lessons?.start(params.get('lesson'))) refuse('lesson', `"${params.get('lesson')}" is not a lesson`);
  done.paused = app.paused;
  if (done.refused.length) showError('Link', `ignored ${done.refused.join('; ')}`, 'warn');
  window.ptsc.link = done;
  bindAddressBar(app);
  return done;
}

/** Sets an option from a link: through its control if the page has one, else straight to the library. */
export function setLinkOption(app, name, value) {
  const n = window.ptsc.messages.length;
  const el = document.querySelector(`[data-option="${name}"]`);
  if (el) {
    let added = null;
    if (el.type === 'checkbox') el.checked = !!value;
    else {
      if (el.tagName === 'SELECT' && ![...el.options].some((o) => o.value === String(value))) {
        // A value the menu does not list (controlHz=400): listed for this page, if the library takes it.
        added = new Option(String(value), String(value));
        el.add(added);
      }
      el.value = String(value);
    }
    setOption(app, el, name, value);
    if (added && window.ptsc.messages.length !== n) added.remove();
  } else {
    try {
      const didReset = app.demo.setOption(name, value);
      if (didReset) app.onReset();
      else app.onOptionChanged(name);
    } catch (e) {
      showError(`Option ${name}`, e);
    }
  }
  return window.ptsc.messages.length === n;
}

export function setSpeed(app, x) {
  const sel = $('opt-speed');
  if (![...sel.options].some((o) => Number(o.value) === x)) sel.add(new Option(`${x}×`, String(x)));
  sel.value = [...sel.options].find((o) => Number(o.value) === x).value;
  app.speed = x;
}

/** The link to what the page shows now: the options that differ from its start, the behavior, speed, paused. */
export function currentLink(app, base = window.location.href) {
  const url = new URL(base);
  const robot = url.searchParams.get('robot');
  url.search = '';
  const p = url.searchParams;
  if (robot) p.set('robot', robot);
  const start = app.linkBaseline?.options ?? {};
  const now = app.demo.options();
  for (const [name, v] of Object.entries(now)) {
    if (name === 'behavior') continue;
    // After a fall the page itself switched the controller off: not part of the setup.
    if (name === 'controller' && app.fallHandled) continue;
    if (JSON.stringify(v) !== JSON.stringify(start[name])) p.set(name, paramText(v));
  }
  // The option a behavior defers (arms locked in flight) is part of the setup.
  if (app.pendingArms !== null && app.pendingArms !== undefined) p.set('armsLocked', paramText(app.pendingArms));
  const b = app.triggered?.name;
  if (b && b !== 'balance') p.set('behavior', b);
  if (app.speed !== (app.linkBaseline?.speed ?? 1)) p.set('speed', String(app.speed));
  if (app.paused) p.set('autoplay', '0');
  return url.toString();
}

/** Keeps the address bar on the current link (after each change of a control or a behavior). */
function bindAddressBar(app) {
  let queued = false;
  const update = () => {
    queued = false;
    const link = currentLink(app);
    if (link !== window.location.href) history.replaceState(null, '', link);
  };
  const soon = () => {
    if (!queued) {
      queued = true;
      setTimeout(update, 0);
    }
  };
  document.addEventListener('change', soon);
  document.addEventListener('click', soon);
  window.addEventListener('keyup', soon);
  app.updateLink = update;
}
