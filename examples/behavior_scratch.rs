//! Diagnostics: runs a behavior with settings overridden from the
//! environment and prints its telemetry every 20 ms and its summary.
//! `B=kick|jump HZ=200 SET="jump.thrust_vz=1.4,arm_weight=0.5" PRINT=1`.
//!
//!     cargo run --release --example behavior_scratch -- print_run|print_momentum|flight_momentum_conservation|print_slips|print_first_fall_contact

use ptsc::behavior::{Behavior, BehaviorSettings, STATE_NAMES};
use ptsc::scenario::{run, ScenarioSettings};
use ptsc::world::{WorldSettings, TELEMETRY_STRIDE};

fn set(b: &mut BehaviorSettings, key: &str, x: f64) {
    b.set(key, x).unwrap_or_else(|e| panic!("{e}"));
}

fn print_run() {
    let b = match std::env::var("B").as_deref() {
        Ok("kick") => Behavior::Kick,
        Ok("balance") => Behavior::Balance,
        _ => Behavior::Jump,
    };
    let sets = std::env::var("SET").unwrap_or_default();
    let locked = std::env::var("LOCKED").is_ok();
    let terrain = match std::env::var("TERRAIN").as_deref() {
        Ok("uneven") => ptsc::sim::TerrainKind::Uneven,
        Ok("slippery") => ptsc::sim::TerrainKind::Slippery,
        _ => ptsc::sim::TerrainKind::Flat,
    };
    let seed: u64 = std::env::var("SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let print = std::env::var("PRINT").is_ok();
    let rates: Vec<f64> = std::env::var("HZ").unwrap_or("200,1000".into()).split(',').map(|s| s.parse().unwrap()).collect();
    for hz in rates {
        let mut world = WorldSettings { control_hz: hz, terrain, terrain_seed: seed, ..WorldSettings::default() };
        world.behavior.arms_locked = locked;
        if let Ok(n) = std::env::var("LATTICE") { world.sim.contact_points.sole_lattice = n.parse().unwrap(); }
        for kv in sets.split(',').filter(|s| !s.is_empty()) {
            let (k, v) = kv.split_once('=').unwrap();
            set(&mut world.behavior, k.trim(), v.trim().parse().unwrap());
        }
        let s = ScenarioSettings { world, behavior: b, record: print, ..ScenarioSettings::default() };
        let (sum, rows, _) = run(&s).unwrap();
        if print {
            let every = ((0.02 * hz) as usize).max(1);
            eprintln!("t state pitch lsh rsh lfz rfz other comx comz comvx comvz");
            for (i, r) in rows.chunks_exact(TELEMETRY_STRIDE).enumerate() {
                if i % every == 0 {
                    eprintln!(
                        "{:.3} {:7} {:6.1} {:6.1} {:6.1} {:6.0} {:6.0} {:5.0} {:6.3} {:6.3} {:6.2} {:6.2}",
                        r[0], STATE_NAMES[r[1] as usize], r[6], r[7], r[8], r[9], r[10], r[11], r[12], r[14], r[15], r[17]
                    );
                }
            }
        }
        eprintln!(
            "RESULT {hz} Hz seed {seed} [{sets}] success={} fell={} non_sole={} state={} held={:.2} dist={:.3} rise={:.3} flight_pitch={:.1}..{:.1} td_pitch={:.1} pitch_thrust={:.1} sh={:.0}/{:.0} sh_total={:.0}/{:.0} dur={:.2}",
            sum.success, sum.fell, sum.touched_non_sole, sum.final_state, sum.balanced_time_s, sum.jump_distance_m, sum.peak_com_rise_m,
            sum.flight_torso_pitch_min_deg, sum.flight_torso_pitch_max_deg, sum.touchdown_torso_pitch_deg, sum.torso_pitch_max_deg, sum.shoulder_excursion_deg.left, sum.shoulder_excursion_deg.right,
            sum.shoulder_excursion_total_deg.left, sum.shoulder_excursion_total_deg.right, sum.duration_s
        );
    }
}

fn print_momentum() {
    use ptsc::dynamics::ccrba;
    use ptsc::model::Data;
    use ptsc::world::World;
    let hz: f64 = std::env::var("HZ").ok().and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let sets = std::env::var("SET").unwrap_or_default();
    let mut ws = WorldSettings { control_hz: hz, ..WorldSettings::default() };
    for kv in sets.split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').unwrap();
        set(&mut ws.behavior, k.trim(), v.trim().parse().unwrap());
    }
    let mut w = World::humanoid(ws).unwrap();
    let model = w.model().clone();
    let mut data = Data::new(&model);
    w.advance(0.5).unwrap();
    w.trigger(Behavior::Jump).unwrap();
    for _ in 0..300 {
        w.advance(0.005).unwrap();
        let q = w.simulator().q().to_vec();
        let v = w.simulator().v().to_vec();
        ccrba(&model, &mut data, &q, &v);
        let h = data.centroidal_momentum;
        let out = w.simulator().output();
        let (mut fx, mut fz, mut n) = (0.0, 0.0, 0);
        for c in &out.contacts { fx += c.force.x; fz += c.force.z; if c.in_contact { n += 1; } }
        eprint!("f=({fx:7.1},{fz:7.1}) n={n} ");
        eprintln!("{:.2} {:7} kG=({:6.2},{:6.2},{:6.2}) lG=({:6.1},{:6.1},{:6.1}) Iyy={:.2}", w.time(), w.state_name(), h.angular.x, h.angular.y, h.angular.z, h.linear.x, h.linear.y, h.linear.z, data.centroidal_inertia[(1,1)]);
        if w.fell() { break; }
    }
}

fn flight_momentum_conservation() {
    use ptsc::dynamics::ccrba;
    use ptsc::model::Data;
    use ptsc::sim::{SimSettings, Simulator, Terrain};
    use ptsc::world::World;
    let w = World::humanoid(WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap();
    let model = w.model().clone();
    let mut sim = Simulator::new(model.clone(), SimSettings::default(), Terrain::flat()).unwrap();
    let mut q = model.qpos0.clone();
    q[2] += 3.0;
    let speed: f64 = std::env::var("SPEED").ok().and_then(|s| s.parse().ok()).unwrap_or(5.0);
    let mut v = vec![0.0; model.nv];
    for (i, x) in v.iter_mut().enumerate().skip(6) {
        *x = speed * ((i as f64 * 1.7).sin());
    }
    sim.set_state(&q, &v).unwrap();
    let mut data = Data::new(&model);
    let zero = vec![0.0; model.nu()];
    let mass = model.total_mass;
    for k in 0..=400 {
        if k % 40 == 0 {
            let (q, v) = (sim.q().to_vec(), sim.v().to_vec());
            ccrba(&model, &mut data, &q, &v);
            let h = data.centroidal_momentum;
            let t = sim.time();
            eprintln!("t={t:.3} kG=({:8.4},{:8.4},{:8.4}) lG=({:8.4},{:8.4},{:8.4}) lz+mgt={:8.4} limits={:?}", h.angular.x, h.angular.y, h.angular.z, h.linear.x, h.linear.y, h.linear.z, h.linear.z + mass * 9.81 * t, sim.output().joints_at_limit);
        }
        sim.step(&zero).unwrap();
    }
}

fn print_slips() {
    use ptsc::world::World;
    let hz: f64 = std::env::var("HZ").ok().and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let mu: f64 = std::env::var("MU").ok().and_then(|s| s.parse().ok()).unwrap_or(0.6);
    let stance = if std::env::var("NOMINAL").is_ok() { ptsc::world::InitialStance::Nominal } else { ptsc::world::InitialStance::Neutral };
    let mut w = World::humanoid(WorldSettings { control_hz: hz, ground_friction: mu, initial_stance: stance, ..WorldSettings::default() }).unwrap();
    let mut last = 0;
    for k in 0..4000 {
        w.step(1).unwrap();
        if w.sole_slip_steps() != last {
            last = w.sole_slip_steps();
            if k % 10 == 0 || k < 40 {
                let sim = w.simulator();
                let names: Vec<String> = sim.contact_points().iter().zip(&sim.output().contacts).filter(|(_, c)| c.slipping).map(|(p, c)| format!("{} fn={:.1} ft=({:.1},{:.1}) pen={:.4}", p.name, c.force.z, c.force.x, c.force.y, c.penetration)).collect();
                eprintln!("t={:.4} slipping {}: {:?}", sim.time(), names.len(), &names[..names.len().min(3)]);
            }
        }
    }
    eprintln!("total {}", w.sole_slip_steps());
}

fn print_first_fall_contact() {
    use ptsc::sim::ContactKind;
    use ptsc::world::World;
    let hz: f64 = std::env::var("HZ").ok().and_then(|s| s.parse().ok()).unwrap_or(200.0);
    let seed: u64 = std::env::var("SEED").ok().and_then(|s| s.parse().ok()).unwrap_or(1);
    let mut ws = WorldSettings { control_hz: hz, terrain: ptsc::sim::TerrainKind::Uneven, terrain_seed: seed, ..WorldSettings::default() };
    for kv in std::env::var("SET").unwrap_or_default().split(',').filter(|s| !s.is_empty()) {
        let (k, v) = kv.split_once('=').unwrap();
        set(&mut ws.behavior, k.trim(), v.trim().parse().unwrap());
    }
    let mut w = World::humanoid(ws).unwrap();
    w.advance(0.5).unwrap();
    w.trigger(Behavior::Jump).unwrap();
    for _ in 0..40000 {
        w.step(1).unwrap();
        if w.fell() { eprintln!("world fell at {:.4}", w.time()); }
        let sim = w.simulator();
        let hits: Vec<String> = sim.contact_points().iter().zip(&sim.output().contacts).filter(|(p, c)| p.kind == ContactKind::Body && c.in_contact && !w.model().bodies[p.body].name.contains("foot")).map(|(p, c)| format!("{} at ({:.3},{:.3},{:.3})", p.name, c.position.x, c.position.y, c.position.z)).collect();
        if !hits.is_empty() {
            let soles: Vec<String> = sim.contact_points().iter().zip(&sim.output().contacts).filter(|(p, c)| p.kind == ContactKind::Sole && c.in_contact).map(|(p, c)| format!("{} z={:.3}", p.name, c.position.z)).collect();
            eprintln!("t={:.3} state {} hits {:?} soles {:?}", sim.time(), w.state_name(), hits, soles);
            break;
        }
    }
}

fn main() {
    match std::env::args().nth(1).as_deref() {
        Some("print_run") => print_run(),
        Some("print_momentum") => print_momentum(),
        Some("flight_momentum_conservation") => flight_momentum_conservation(),
        Some("print_slips") => print_slips(),
        Some("print_first_fall_contact") => print_first_fall_contact(),
        _ => eprintln!("usage: behavior_scratch print_run|print_momentum|flight_momentum_conservation|print_slips|print_first_fall_contact"),
    }
}
