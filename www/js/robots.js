// The robot picker: which humanoid the page drives.
//
// The list is www/models/index.json, written by scripts/copy-models.mjs from
// models/robots.json (the one list of the robots the page offers). The robot
// is chosen by the URL (`?robot=unitree_g1`, so that a link or a slide names
// it) and switching reloads the page with the new parameter: the Demo, the
// renderer and the plots are all built for one robot. The built-in robot
// (humanoid26) needs no file; any other is fetched and handed to the library
// as MJCF text with its side file (`<model>.robot.toml`), as
// `ptsc run --model FILE` reads them.

const PARAM = 'robot';

/** The robot list, or a one-entry list of the built-in robot when it cannot be read. */
export async function loadRobotList() {
  try {
    const r = await fetch('models/index.json');
    if (!r.ok) throw new Error(`HTTP ${r.status}`);
    const { robots } = await r.json();
    if (!Array.isArray(robots) || robots.length === 0) throw new Error('no robots listed');
    return { robots, problem: null };
  } catch (e) {
    return {
      robots: [{ id: 'humanoid26', name: 'humanoid26', builtin: true }],
      problem: `the robot list (www/models/index.json) could not be read: ${e.message}. Build it with scripts/build-wasm.sh (or make demo).`,
    };
  }
}

/** The robot the URL asks for (the first of the list when it names none). */
export function requestedRobot(robots) {
  const id = new URLSearchParams(location.search).get(PARAM);
  if (id === null) return { robot: robots[0], problem: null };
  const robot = robots.find((r) => r.id === id);
  if (robot) return { robot, problem: null };
  return {
    robot: robots[0],
    problem: `there is no robot '${id}' on this page (robots: ${robots.map((r) => r.id).join(', ')}); showing ${robots[0].name}`,
  };
}

/** The Demo options that load `robot`: its MJCF text, side file and the files it includes ({} for the built-in one). */
export async function robotOptions(robot) {
  if (robot.builtin) return {};
  const text = async (url) => {
    const r = await fetch(url);
    if (!r.ok) throw new Error(`could not fetch ${url} (HTTP ${r.status})`);
    return r.text();
  };
  const out = { mjcf: await text(robot.file) };
  if (robot.robotToml) out.robotToml = await text(robot.robotToml);
  if (robot.includes) {
    const names = Object.keys(robot.includes);
    const texts = await Promise.all(names.map((name) => text(robot.includes[name])));
    out.files = Object.fromEntries(names.map((name, i) => [name, texts[i]]));
  }
  return out;
}

/**
 * The page's options for `robot`: the controls' values with the robot's page
 * defaults over them (`options` in models/robots.json, each with its reason
 * there), written back into the controls so that the panel shows them.
 */
export function withRobotDefaults(options, robot) {
  for (const [name, value] of Object.entries(robot.options ?? {})) {
    const el = document.querySelector(`[data-option="${name}"]`);
    if (el?.type === 'checkbox') el.checked = !!value;
    else if (el) el.value = String(value);
  }
  return { ...options, ...(robot.options ?? {}) };
}

/** Fills the picker and reloads the page with `?robot=ID` when another robot is chosen. */
export function bindRobotPicker(select, robots, current) {
  select.replaceChildren(
    ...robots.map((r) => {
      const o = document.createElement('option');
      o.value = r.id;
      o.textContent = r.name;
      o.selected = r.id === current.id;
      return o;
    }),
  );
  select.addEventListener('change', () => {
    const url = new URL(location.href);
    url.searchParams.set(PARAM, select.value);
    location.assign(url);
  });
}

/**
 * The robot's size from its bodies' world positions (`demo.bodyPoses()`, 12
 * numbers a body, the position last; body 0 is the world): the height of its
 * highest body origin above its lowest, and its standing CoM height — what the
 * camera frames and the overlays scale with.
 */
export function robotSize(bodyPoses, com) {
  let lo = Infinity, hi = -Infinity;
  for (let b = 1; 12 * b + 11 < bodyPoses.length; b++) {
    const z = bodyPoses[12 * b + 11];
    lo = Math.min(lo, z);
    hi = Math.max(hi, z);
  }
  const height = Number.isFinite(hi - lo) && hi - lo > 0.05 ? hi - lo + Math.max(0, lo) : 1.0;
  return { height, comHeight: Number.isFinite(com?.[2]) ? com[2] : height * 0.55 };
}
