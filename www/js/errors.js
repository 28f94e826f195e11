// Errors shown on the page (a banner), not only in the console; the page's
// global record `window.ptsc` that the browser tests read.

export const $ = (id) => document.getElementById(id);

// --- errors on the page, not only in the console ---------------------------

export function showError(title, err, level = 'error', { reset = false } = {}) {
  const msg = err instanceof Error ? err.message : String(err);
  const banner = $('error-banner');
  banner.classList.toggle('warn', level === 'warn');
  // The banner floats over the page (it never pushes the layout); a stopped
  // simulation offers Reset right there.
  $('error-reset').hidden = !reset;
  $('error-title').textContent = title;
  $('error-text').textContent = msg;
  banner.hidden = false;
  window.ptsc.messages.push({ level, title, message: msg });
  clearTimeout(showError.timer);
  if (level === 'warn') showError.timer = setTimeout(() => (banner.hidden = true), 6000);
}
$('error-close').addEventListener('click', () => ($('error-banner').hidden = true));
$('error-reset').addEventListener('click', () => {
  $('error-banner').hidden = true;
  // Reset, and run again (the failure had paused the page).
  window.ptsc.app?.reset();
  window.ptsc.app?.setPaused(false);
});
window.addEventListener('error', (e) => showError('Script error', e.error ?? e.message));
window.addEventListener('unhandledrejection', (e) => showError('Script error', e.reason));

// State the end-to-end test (tests/browser/e2e.mjs) and curious users can read.
window.ptsc = { ready: false, messages: [], frames: 0 };

/** Runs a call into wasm; a Rust error (a JS exception with the Rust message) goes to the banner. */
export function guarded(title, fn, level = 'error') {
  try {
    return fn();
  } catch (e) {
    showError(title, e, level);
    return undefined;
  }
}


/** Calls `fn` once per animation frame, for as long as the page lives. */
export function everyFrame(fn) {
  const loop = () => {
    requestAnimationFrame(loop);
    fn();
  };
  requestAnimationFrame(loop);
}

export function fmtErr(e) {
  const a = Math.abs(e);
  return a === 0 ? '0' : a < 0.01 ? e.toExponential(1) : a < 100 ? e.toFixed(2) : e.toFixed(0);
}

export function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' })[c]);
}
