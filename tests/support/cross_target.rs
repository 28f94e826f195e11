//! One run's bits, the same natively and in wasm (src/math.rs): the
//! fingerprint of short runs — humanoid26 kicking on the uneven course, G1
//! kicking on flat ground — is recorded once in `tests/fixtures/cross_target.txt`
//! and checked by the native tests (`tests/sim/cross_target.rs`) and by
//! `wasm-pack test` (`tests/wasm_smoke.rs`). A change of behavior changes it:
//! re-record with `PTSC_RECORD_CROSS_TARGET=1 cargo test --profile opt-test
//! --test sim cross_target` (natively), and the wasm test then checks that the
//! page computes the same.

use ptsc::behavior::Behavior;
use ptsc::sim::TerrainKind;
use ptsc::world::{World, WorldSettings};

/// The recorded fingerprint.
pub const RECORDED: &str = include_str!("../fixtures/cross_target.txt");

const G1_MJCF: &str = include_str!("../../models/third_party/unitree_g1/g1.xml");
const G1_TOML: &str = include_str!("../../models/third_party/unitree_g1/g1.robot.toml");

/// FNV-1a over the bits of the simulator's state.
fn fold(hash: &mut u64, xs: &[f64]) {
    for x in xs {
        for b in x.to_bits().to_le_bytes() {
            *hash = (*hash ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

fn kick(world: &mut World, hash: &mut u64) {
    world.advance(0.3).unwrap();
    world.trigger(Behavior::Kick).unwrap();
    for _ in 0..6 {
        world.advance(0.2).unwrap();
        fold(hash, world.simulator().q());
        fold(hash, world.simulator().v());
    }
}

/// The fingerprint of the runs, as 16 hex digits per robot.
pub fn fingerprint() -> String {
    let mut out = Vec::new();
    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let settings = WorldSettings { terrain: TerrainKind::Uneven, terrain_seed: 3, control_hz: 200.0, ..WorldSettings::default() };
    kick(&mut World::humanoid(settings).unwrap(), &mut hash);
    out.push(format!("humanoid26 {hash:016x}"));

    let mut hash = 0xcbf2_9ce4_8422_2325u64;
    let model = ptsc::mjcf::load_str(G1_MJCF, "g1.xml").unwrap();
    let side = ptsc::robot::SideFile::parse(G1_TOML, "g1.robot.toml").unwrap();
    let robot = ptsc::robot::Robot::new(model, Some(&side)).unwrap();
    let behavior = robot.behavior_defaults().unwrap();
    let settings = WorldSettings { control_hz: 200.0, behavior, ..WorldSettings::default() };
    kick(&mut World::for_robot(robot, settings).unwrap(), &mut hash);
    out.push(format!("unitree_g1 {hash:016x}"));
    out.join("\n") + "\n"
}
