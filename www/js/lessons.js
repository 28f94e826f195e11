// Lessons: a handful of guided runs tied to the paper. Each sets the options
// (through the same path as a link: url.js), starts from a reset, starts its
// behavior at 0.5 s of simulated time, slows down at the key moments and
// pauses with a callout, step by step; Continue goes on. `?lesson=NAME` in a
// link starts one. Each sets a camera view (side for the sagittal figures).

import { $, escapeHtml, everyFrame, guarded } from './errors.js';
import { setLinkOption, setSpeed, LINK_BEHAVIOR_TIME } from './url.js';

/** A lesson's camera view (camera.js: CAMERA_VIEWS), framed over the robot; the follow camera is left as it is. */
export function setView(app, name) {
  app.camera.setView(name, app.status?.com);
}

const state = (name) => (s) => s.state === name;
const balancedAfter = (behavior, t = 0.6) => (s) => s.behavior === behavior && s.state === 'Balance' && s.stateTime > t;

// Steps: `until` (the status, the lesson's context) fires the step once; then
// `speed` and `view` apply, `run(app)` acts, and with `pause` the page pauses
// with `text` as the callout until Continue.
export const LESSONS = [
  {
    id: 'priorities',
    title: 'Priorities and eq. (22)',
    options: { startStanding: true, armsLocked: false, formulation: 'conic' },
    view: 'three',
    steps: [
      { until: (s) => s.time > 1.0, pause: true, inspect: true, text: 'Three priority levels: (1) the feet, (2) the centroidal momentum, (3) the pose. The drawer takes this step apart: each level holds the ones above within ε (the blue rows of eq. (22)), and only then minimizes its own error z.' },
      { until: (s) => s.time > 1.0, run: (app) => app.pushTorso(), speed: 0.25, text: 'A push forward on the torso (0.1 s)…' },
      { until: (s, c) => s.time > c.t0 + 0.15, pause: true, inspect: true, text: 'During the push: the feet (level 1) are still exact, the momentum level (2) has a large error, and the pose (3) gives way: it may not corrupt the levels above. The arms swing on their own.' },
    ],
  },
  {
    id: 'kick',
    title: 'The kick and Fig. 6',
    options: { armsLocked: false, formulation: 'conic' },
    behavior: 'kick',
    view: 'side',
    planned: true,
    steps: [
      { until: state('Lift'), speed: 0.5, text: 'The CoM moved over the stance foot (Shift), the right foot lifts off (eqs. 24–25).' },
      { until: state('Kick'), speed: 0.25, text: 'The swing: k_G,d = [0, γ I_yy θ̇_d, 0] (eq. 27) turns the whole body with the leg; nothing tells the arms to move.' },
      { until: (s, c) => c.left('Kick'), pause: true, text: 'Fig. 6: the shoulders (blue, orange) swung against the leg, the torso (white) stayed nearly upright. Try the γ slider (Edit live) or Arms locked, and run the lesson again.' },
      { until: balancedAfter('kick'), speed: 1, text: 'Back in Balance.' },
    ],
  },
  {
    id: 'jump-arms',
    title: 'The jump, flight and Fig. 9 (arms free, then locked)',
    options: { armsLocked: false, formulation: 'conic' },
    behavior: 'jump',
    view: 'side',
    ghost: true,
    steps: [
      { until: state('Thrust'), speed: 0.25, text: 'Thrust: the desired CoM jumps forward and up; the momentum task (eqs. 26–27) asks for an impulsive ground force inside the friction cones. The arms swing up.' },
      { until: state('Flight'), speed: 0.25, text: 'Flight: no ground force is possible, the momentum task is dropped; (1) feet, (2) pose.' },
      { until: balancedAfter('jump'), pause: true, text: 'Landed with the arms free. Continue runs the same jump with the arms locked; this run stays on the plots, dotted.' },
      { until: () => true, restart: { armsLocked: true }, behavior: 'jump', text: 'The same jump, the arms locked (Fig. 9).' },
      { until: state('Flight'), speed: 0.25, text: 'With the arms locked the torso has to carry the angular momentum of the thrust alone.' },
      { until: (s) => s.fell || (s.behavior === 'jump' && s.state === 'Balance' && s.stateTime > 0.6), pause: true, text: 'Fig. 9: the torso pitch (white) against the free-arms run (dotted): with locked arms it pitches more.' },
    ],
  },
  {
    id: 'conic-qp',
    title: 'Conic vs QP: Figs. 4 and 7',
    options: { formulation: 'conic', solver: 'dense', denseEqualityRows: true, compare: true, armsLocked: false },
    view: 'three',
    steps: [
      { until: (s) => s.time > 3.5, pause: true, text: 'Fig. 7: both formulations solve every control step on the dense solver; the caption shows the running median ratio conic/QP. The shaded start is warm-up, left out of the scale.' },
      { until: () => true, run: (app) => app.lessons.option('formulation', 'qp'), text: 'Now the QP drives the robot (the conic in the shadow).' },
      { until: (s, c) => s.time > c.t0 + 0.5, pause: true, text: 'Fig. 4: at each sole corner the QP’s friction pyramid (eq. 11), inscribed in the controller’s cone (eq. 23): a little less force is allowed sideways.' },
    ],
  },
  {
    id: 'slippery',
    title: 'The slippery landing',
    options: { terrain: 'slippery', muSlippery: 0.2, armsLocked: false, formulation: 'conic' },
    behavior: 'jump',
    view: 'three',
    planned: true,
    steps: [
      { until: state('Flight'), speed: 0.25, text: 'The robot lands on a patch where the simulator’s μ is 0.2; the controller keeps assuming its own μ (its cones).' },
      { until: state('Land'), speed: 0.1, text: 'Touchdown: forces the controller plans inside μ_ctrl’s cone are outside μ_sim’s; red sole points slip.' },
      { until: (s) => s.fell || (s.state === 'Balance' && s.stateTime > 0.6), pause: true, text: 'The controller never sees the terrain (only foot switches): it cannot know the feet slip. Compare muController = 0.2 (a link option) and run it again.' },
    ],
  },
];

export class Lessons {
  constructor(app) {
    this.app = app;
    this.active = null;
    const panel = document.createElement('details');
    panel.className = 'panel lessons-panel';
    panel.id = 'lessons';
    panel.innerHTML = `<summary>Lessons</summary><div class="lessons">
      <p class="hint">Guided runs tied to the paper: each sets the options, slows down at the key moments and pauses with a note.</p>
      <ol>${LESSONS.map((l) => `<li><button data-lesson="${l.id}">${escapeHtml(l.title)}</button></li>`).join('')}</ol></div>`;
    document.querySelector('.sidebar .panel').after(panel);
    panel.addEventListener('click', (e) => {
      const b = e.target.closest('button');
      if (b?.dataset.lesson) this.start(b.dataset.lesson);
    });
    const card = document.createElement('div');
    card.id = 'lesson-card';
    card.className = 'lesson-card';
    card.hidden = true;
    card.setAttribute('role', 'status');
    card.innerHTML = '<div class="lesson-title"></div><p class="lesson-text"></p><div class="buttons"><button id="lesson-continue">Continue</button><button id="lesson-stop">End lesson</button></div>';
    document.querySelector('.viewport').append(card);
    $('lesson-continue').addEventListener('click', () => this.resume());
    $('lesson-stop').addEventListener('click', () => this.stop());
    everyFrame(() => this.tick());
  }

  /** Sets an option the way a link does (its control follows; a refusal is on the page). */
  option(name, value) {
    return setLinkOption(this.app, name, value);
  }

  start(id) {
    const lesson = LESSONS.find((l) => l.id === id);
    if (!lesson) return false;
    const app = this.app;
    this.active = { lesson, step: 0, waiting: false, t0: 0, states: [], refused: [] };
    for (const [name, value] of Object.entries(lesson.options)) if (!this.option(name, value)) this.active.refused.push(name);
    if (lesson.planned) {
      $('show-planned').checked = true;
      app.planned.show = true;
    }
    $('plot-ghost').checked = !!lesson.ghost;
    app.plots.forEach((p) => p.setGhost(!!lesson.ghost));
    this.restart(lesson.behavior);
    if (lesson.view) {
      app.camera.follow = true;
      $('show-follow').checked = true;
      setView(app, lesson.view);
    }
    this.show(`Lesson: ${lesson.title}`, 'Watch: the lesson slows down and pauses at the key moments.', false);
    window.ptsc.lesson = this.active;
    return true;
  }

  /** From a reset, with `behavior` started at 0.5 s of simulated time; runs at speed 1. */
  restart(behavior) {
    const app = this.app;
    app.reset();
    setSpeed(app, 1);
    if (behavior) {
      guarded('Lesson', () => app.demo.advance(LINK_BEHAVIOR_TIME - app.demo.time));
      app.trigger(behavior);
    }
    app.setPaused(false);
    this.active.states = [];
  }

  /** Per frame: record the states seen, fire the next step when its condition holds. */
  tick() {
    const a = this.active, s = this.app.status;
    if (a?.waiting && !this.app.paused) this.resume(); // resumed with the page's own button
    if (!a || !s || a.waiting) return;
    if (a.states.at(-1) !== s.state) a.states.push(s.state);
    const step = a.lesson.steps[a.step];
    if (!step) return this.stop(false);
    const ctx = { t0: a.t0, left: (name) => a.states.includes(name) && s.state !== name };
    if (!step.until(s, ctx)) return;
    a.step++;
    a.t0 = s.time;
    if (step.restart) {
      for (const [name, value] of Object.entries(step.restart)) this.option(name, value);
      this.restart(step.behavior);
    }
    if (step.speed) setSpeed(this.app, step.speed);
    if (step.view) setView(this.app, step.view);
    step.run?.(this.app);
    if (step.pause) {
      this.app.setPaused(true);
      a.waiting = true;
      if (step.inspect) this.app.inspector?.show();
    }
    this.show(`${a.lesson.title} · ${a.step}/${a.lesson.steps.length}`, step.text, !!step.pause);
  }

  show(title, text, waiting) {
    const card = $('lesson-card');
    card.hidden = false;
    card.querySelector('.lesson-title').textContent = title;
    card.querySelector('.lesson-text').textContent = text;
    $('lesson-continue').hidden = !waiting;
  }

  resume() {
    if (!this.active) return;
    this.active.waiting = false;
    this.app.inspector?.close();
    $('lesson-continue').hidden = true;
    this.app.setPaused(false);
  }

  /** Ends the lesson (the card stays with the last note unless `hide`). */
  stop(hide = true) {
    if (this.active) this.active.done = true;
    this.active = null;
    if (hide) $('lesson-card').hidden = true;
    else $('lesson-continue').hidden = true;
  }
}
