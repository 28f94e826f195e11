// The `?` overlay: the keyboard shortcuts (from shortcuts.js, the table the
// page dispatches), the mouse and touch gestures, and the link to what the
// page shows now (url.js), to copy onto a slide.

import { $, escapeHtml } from './errors.js';
import { PAGE_KEYS, VIEW_KEYS } from './shortcuts.js';
import { currentLink } from './url.js';

const GESTURES = [
  ['drag empty space', 'orbit'],
  ['shift-drag, right-drag', 'pan'],
  ['wheel, two-finger pinch', 'zoom'],
  ['drag a body (mouse or finger)', 'pull it with a spring: a push (the force is shown)'],
];

/** A panel shown over the page (`el`): open, toggle, close (true if it was open); subclasses define show(). */
export class Overlay {
  get open() {
    return !this.el.hidden;
  }

  toggle() {
    if (this.open) this.close();
    else this.show();
  }

  close() {
    if (!this.open) return false;
    this.el.hidden = true;
    return true;
  }
}

export class Help extends Overlay {
  constructor(app) {
    super();
    this.app = app;
    const btn = document.createElement('button');
    btn.id = 'btn-help';
    btn.className = 'help-button';
    btn.textContent = '?';
    btn.title = 'Keyboard shortcuts and a link to this view (key ?)';
    btn.setAttribute('aria-label', 'Help: keyboard shortcuts and a link to this view');
    btn.addEventListener('click', () => this.toggle());
    document.querySelector('.topbar').append(btn);

    const el = document.createElement('div');
    el.id = 'help';
    el.className = 'help-overlay';
    el.hidden = true;
    el.setAttribute('role', 'dialog');
    el.setAttribute('aria-modal', 'true');
    el.setAttribute('aria-labelledby', 'help-title');
    const rows = (table) => table.map((k) => `<tr><td><kbd>${escapeHtml(k.label)}</kbd></td><td>${escapeHtml(k.what)}</td></tr>`).join('');
    el.innerHTML = `<div class="help-card">
      <h2 id="help-title">Keys, gestures and links <button class="help-close" aria-label="Close">×</button></h2>
      <table class="keys" id="help-page-keys"><caption>Anywhere on the page</caption><tbody>${rows(PAGE_KEYS)}</tbody></table>
      <table class="keys" id="help-view-keys"><caption>With the 3D view focused (click it or Tab to it)</caption><tbody>${rows(VIEW_KEYS)}</tbody></table>
      <table class="keys"><caption>Mouse and touch on the 3D view</caption><tbody>${GESTURES.map(([g, w]) => `<tr><td>${escapeHtml(g)}</td><td>${escapeHtml(w)}</td></tr>`).join('')}</tbody></table>
      <h3>A link to this view</h3>
      <p class="hint">Every option of the library by name (as in <code>new Demo({…})</code>), plus <code>behavior</code> (started 0.5 s in), <code>speed</code> and <code>autoplay=0</code> (start paused), <code>lesson=kick</code> (a lesson, see the sidebar), e.g. <code>?behavior=jump&amp;terrain=slippery&amp;armsLocked=1&amp;speed=0.25</code>.</p>
      <div class="link-row"><input id="help-link" readonly aria-label="Link to this view"><button id="help-copy">Copy</button></div>
    </div>`;
    document.body.append(el);
    this.el = el;
    el.querySelector('.help-close').addEventListener('click', () => this.close());
    el.addEventListener('click', (e) => e.target === el && this.close());
    $('help-copy').addEventListener('click', () => {
      const input = $('help-link');
      input.select();
      navigator.clipboard?.writeText(input.value).catch(() => {});
      $('help-copy').textContent = 'Copied';
    });
  }

  show() {
    $('help-link').value = currentLink(this.app);
    $('help-copy').textContent = 'Copy';
    this.el.hidden = false;
    this.el.querySelector('.help-close').focus();
  }

}
