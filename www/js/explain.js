// What the controller is doing, state by state, for students: one or two
// sentences each, with the paper's equation numbers (Wensing & Orin, ICRA 2013).

const TEXT = {
  passive:
    'No controller is running: every joint torque is zero, so the robot is a passive chain of rigid bodies. ' +
    'The simulator integrates the articulated-body dynamics, eq. (2), with penalty contacts at the feet, hands, knees, pelvis and head.',
  balance:
    'Both feet are held still (zero foot acceleration, the first priority). The linear momentum task, eq. (26), holds the CoM at its target over the ' +
    'support polygon, and eq. (27) with k_G,d = 0 damps any angular momentum (after a jump\'s landing, k_G,d turns the pelvis upright instead). ' +
    'A PD law to one nominal pose, solved last, keeps the joints from drifting. ' +
    'Push the robot: the arms swing on their own, because only the momentum is controlled.',
  balance_locked:
    'Both feet and the locked arms are held (the first priority): together they take 20 of the 26 degrees of freedom, and the momentum tasks, ' +
    'eqs. (26)–(27), the other 6, so the pose task is left nothing to move. The pelvis is kept upright through momentum instead: ' +
    'k_G,d = K ẑ_p × ẑ, which turns it back when it tilts (with k_G,d = 0 it drifts back and the knees straighten).',
  shift:
    'Kick, step 1 (Fig. 5): a cubic spline moves the desired CoM over the left (stance) foot. The feet stay fixed, and the CoM task, eq. (26), ' +
    'asks the optimizer for the ground forces that accelerate the body sideways — within the friction cones, eq. (23).',
  lift:
    'Kick, step 2: the right foot follows a cubic spline off the ground under the foot PD laws, eqs. (24)–(25). Only the left foot\'s corners ' +
    'may push now, so the support set shrinks and the CoM must stay over one foot.',
  kick:
    'Kick, step 3: the foot swings on an arc about the initial hip position, driven by splines of the leg angle θ_d. The desired angular momentum of eq. (27) is ' +
    'k_G,d = [0, γ I_yy,0 θ̇_d, 0]{gamma}, so the whole body rotates with the leg; the arms swing without being told to, as in Fig. 6.',
  retract:
    'Kick, step 4: the foot returns along a spline to its place beside the stance foot, under eqs. (24)–(25), before both feet carry the body again.',
  return:
    'Kick, step 4: the foot returns along a spline to its place beside the stance foot, under eqs. (24)–(25), before both feet carry the body again.',
  lower:
    'The kicking foot is lowered back to the ground; when its corners touch, the support set grows back to both feet and balance resumes.',
  squat:
    'Jump, step 1 (Fig. 8): a cubic spline lowers the desired CoM. Priorities are (1) feet, (2) centroidal momentum h_G = A_G q̇, eq. (13), (3) pose.',
  thrust:
    'Jump, step 2: the desired CoM position and velocity jump forward and up at once, so the momentum task, eqs. (26)–(27), demands an impulsive ground ' +
    'force. The optimizer finds it inside the friction cones; watch the arms swing up to keep the torso from pitching back (Fig. 9).',
  thrust_locked:
    'Jump, step 2: the desired CoM position and velocity jump forward and up at once, so the momentum task, eqs. (26)–(27), demands an impulsive ground ' +
    'force. With the arms locked nothing else can carry the angular momentum, so the torso pitches more than with free arms (Fig. 9).',
  flight:
    'Jump, step 3: no ground forces are possible, so ḣ_G is fixed by gravity and the momentum task is dropped: priorities (1) feet, (2) pose. ' +
    'The feet follow near-ballistic paths moved forward for landing. The conic formulation, eq. (20), needs no special case for flight.',
  land:
    'Jump, step 4: at touchdown the CoM gains are softened for a smooth landing and the desired CoM moves over the middle of the new support. ' +
    'The controller does not know the terrain: the feet are simply told not to accelerate, and missing corners are pushed into contact.',
  fallen:
    'The robot is down: a contact point other than the soles (hands, knees, pelvis or head) touched the ground. ' +
    'The page then switches the controller off (a passive robot), so that it does not flail on the ground. Press Reset to stand it up again.',
};

// `armsLocked`: the states that read differently with the arms pinned (Fig. 9);
// `gamma`: the kick's γ in force (the `gamma` option: the setting or a live edit).
export function explainState(name, { armsLocked = false, gamma = null } = {}) {
  if (!name) return '';
  const key = name.toLowerCase();
  let text = `State “${name}”.`;
  if (armsLocked && TEXT[`${key}_locked`]) text = TEXT[`${key}_locked`];
  else if (TEXT[key]) text = TEXT[key];
  else {
    const k = Object.keys(TEXT).find((k) => key.includes(k));
    if (k) text = TEXT[k];
  }
  return text.replace('{gamma}', Number.isFinite(gamma) ? ` with γ = ${gamma}` : '');
}

/** Why the robot fell, in a sentence for the page, from what the page knows of the run. */
export function fallReason(s, { triggered, terrain, pushedAgo = Infinity, dragging = false } = {}) {
  const where = `It fell in ${s.state}`;
  if (dragging || pushedAgo < 1.5) return `${where}: pushed harder than the controller can balance within the friction cones.`;
  if (triggered?.name === 'kick' && triggered.armsLocked) {
    return `${where}: with the arms locked nothing balances the kicking leg’s angular momentum — in Fig. 6 the arms swing so that the whole body’s angular momentum follows k_G; pinned, they cannot, and the stance foot cannot hold the rest.`;
  }
  if (triggered?.name === 'jump' && triggered.armsLocked) {
    return `${where}: with the arms locked the torso takes the jump's angular momentum alone (Fig. 9), and the landing could not recover it.`;
  }
  if (terrain === 'slippery') return `${where}: the feet slipped on the patch, where the simulator's μ is lower than the μ the controller assumes.`;
  if (terrain === 'uneven') return `${where}: the controller does not know the terrain, and a foot landed on a step or bump it did not expect.`;
  return `${where}: the controller could not keep the CoM over the support polygon.`;
}

/** The solver each formulation runs on, for these options (`demo.options()`). */
export function solverNames(o) {
  const dense = o.solver === 'dense';
  return {
    conic: dense ? 'dense IPM' : 'Clarabel',
    qp: dense && o.denseEqualityRows ? 'dense IPM' : 'Clarabel',
  };
}
