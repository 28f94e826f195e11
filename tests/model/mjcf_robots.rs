//! The MJCF features of published robot files (Menagerie's G1, H1, OP3,
//! Talos; dm_control's humanoid): each alone, together, their simulated
//! effects, every problem of a file reported at once, and the published
//! files themselves (models/third_party/) loaded unchanged.

use nalgebra::Vector3;
use ptsc::error::{ModelError, MAX_REPORTED_PROBLEMS};
use ptsc::mjcf::{load_file, load_str, load_str_with_files, FileMap};
use ptsc::model::{ActuatorKind, EqualityKind, JointKind, Model};
use ptsc::sim::{SimSettings, Simulator, Terrain};
use std::path::PathBuf;

fn load(xml: &str) -> Model {
    load_str(xml, "robot.xml").unwrap_or_else(|e| panic!("{e}\n{xml}"))
}

fn err(xml: &str) -> ModelError {
    match load_str(xml, "robot.xml") {
        Ok(_) => panic!("expected an error for\n{xml}"),
        Err(e) => e,
    }
}

fn fixture(path: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join(path)
}

fn joint<'m>(m: &'m Model, name: &str) -> &'m ptsc::model::Joint {
    &m.bodies[m.joint_body(name).unwrap()].joint
}

/// A body hanging from the world on one hinge, 5 m up (no ground contact).
fn pendulum(joint_attrs: &str, extra: &str) -> String {
    format!(
        r#"<mujoco><compiler angle="radian"/><worldbody><body name="b" pos="0 0 5">
        <joint name="j" axis="0 1 0" {joint_attrs}/>
        <inertial pos="0 0 -0.5" mass="1" diaginertia="0.01 0.01 0.01"/></body></worldbody>{extra}</mujoco>"#
    )
}

fn simulator(m: Model) -> Simulator {
    Simulator::new(m, SimSettings::default(), Terrain::flat()).unwrap()
}

/// Runs `seconds` with a constant command; returns q and v.
fn run(sim: &mut Simulator, ctrl: &[f64], seconds: f64) -> (Vec<f64>, Vec<f64>) {
    let steps = (seconds / sim.timestep()).round() as usize;
    for _ in 0..steps {
        sim.step(ctrl).unwrap();
    }
    (sim.q().to_vec(), sim.v().to_vec())
}

// ---------------------------------------------------------------- meshes and assets

const MESH_ASSETS: &str = r#"<compiler meshdir="assets"/>
  <asset><mesh file="torso.stl"/><mesh name="hull" file="sub/hull.obj"/><material name="m" rgba="1 0 0 1"/>
  <texture name="t" type="2d" builtin="checker" width="8" height="8"/></asset>"#;

#[test]
fn mesh_geoms_are_accepted_when_an_inertial_gives_the_mass() {
    let xml = format!(
        r#"<mujoco>{MESH_ASSETS}<default><default class="visual"><geom type="mesh" group="2" density="0"/></default></default>
        <worldbody><body name="b"><freejoint/>
        <inertial pos="0 0 0" mass="2" diaginertia="0.1 0.1 0.1"/>
        <geom class="visual" mesh="torso"/><geom type="mesh" mesh="hull" material="m"/><geom size="0.1"/>
        </body></worldbody></mujoco>"#
    );
    let m = load(&xml);
    assert_eq!(m.total_mass, 2.0);
    // Mesh geoms are not kept (no shape to draw, no contact points); the sphere is.
    assert_eq!(m.geoms.len(), 1);
    assert!(m.warnings.iter().any(|w| w.contains("2 mesh geom")), "{:?}", m.warnings);
}

#[test]
fn a_mesh_geom_that_would_define_mass_is_an_error_naming_its_file() {
    // No <inertial>: under inertiafromgeom="auto" the geoms give the mass, and a mesh's needs its file.
    let xml = format!(
        r#"<mujoco>{MESH_ASSETS}<worldbody><body name="b"><joint/>
        <geom type="mesh" mesh="torso"/></body></worldbody></mujoco>"#
    );
    let e = err(&xml).to_string();
    assert!(e.contains("robot.xml:4: <geom>"), "{e}");
    assert!(e.contains("mesh 'torso'") && e.contains("assets/torso.stl") && e.contains("not found"), "{e}");
    assert!(e.contains("<inertial>"), "the fix is named: {e}");
    // Zero mass, a group outside inertiagrouprange, or inertiafromgeom="false": nothing to compute.
    for (geom, compiler) in [
        (r#"<geom type="mesh" mesh="torso" density="0"/><geom size="0.1"/>"#, ""),
        (r#"<geom mesh="torso" mass="0"/><geom size="0.1"/>"#, ""),
        (r#"<geom type="mesh" mesh="torso" group="4"/><geom size="0.1"/>"#, r#"<compiler inertiagrouprange="0 3"/>"#),
    ] {
        let xml = format!(r#"<mujoco>{MESH_ASSETS}{compiler}<worldbody><body name="b"><joint/>{geom}</body></worldbody></mujoco>"#);
        let m = load(&xml);
        assert!((m.total_mass - 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * 1e-3).abs() < 1e-9, "{geom}");
    }
    // inertiafromgeom="true" overrides an <inertial>: the mesh counts again.
    let xml = format!(
        r#"<mujoco>{MESH_ASSETS}<compiler inertiafromgeom="true"/><worldbody><body name="b"><joint/>
        <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/><geom type="mesh" mesh="hull"/></body></worldbody></mujoco>"#
    );
    assert!(err(&xml).to_string().contains("sub/hull.obj"));
}

#[test]
fn mesh_errors() {
    let body = |geom: &str| {
        format!(
            r#"<mujoco>{MESH_ASSETS}<worldbody><body name="b"><joint/><inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/>
            {geom}</body></worldbody></mujoco>"#
        )
    };
    assert!(err(&body(r#"<geom type="mesh" mesh="nope"/>"#)).to_string().contains("unknown mesh 'nope'"));
    assert!(err(&body(r#"<geom type="mesh"/>"#)).to_string().contains("needs a 'mesh'"));
    assert!(err(&body(r#"<geom type="box" size="1 1 1" mesh="torso"/>"#)).to_string().contains("fitting"));
    let xml = r#"<mujoco><asset><mesh file="a.stl"/><mesh file="b/a.obj"/></asset></mujoco>"#;
    assert!(err(xml).to_string().contains("duplicate mesh name 'a'"));
    let xml = r#"<mujoco><asset><model name="x" file="x.xml"/></asset></mujoco>"#;
    assert!(err(xml).to_string().contains("not supported inside <asset>"));
}

/// A body whose mass comes from one mesh geom of the mesh fixtures
/// (tests/model/fixtures/mujoco/meshes/), with `mesh_attrs` on the <mesh>.
fn mesh_body(mesh_attrs: &str, geom_attrs: &str) -> Result<Model, ModelError> {
    let xml = format!(
        r#"<mujoco><compiler meshdir="meshes"/><asset><mesh name="m" {mesh_attrs}/></asset>
        <worldbody><body name="b"><freejoint/><geom type="mesh" mesh="m" {geom_attrs}/></body></worldbody></mujoco>"#
    );
    let file = fixture("tests/model/fixtures/mujoco/robot.xml");
    load_str(&xml, &file.display().to_string())
}

#[test]
fn mesh_files_give_mass_properties_as_in_mujoco() {
    // The same triangles as binary and as ASCII STL give the same body, bit for bit.
    let binary = mesh_body(r#"file="octahedron.stl""#, "").unwrap();
    let ascii = mesh_body(r#"file="octahedron_ascii.stl""#, "").unwrap();
    assert_eq!(binary.bodies[1].inertia, ascii.bodies[1].inertia);
    // An octahedron with half-axes a, b, c has volume 4abc/3; density 1000 by default
    // (to single precision: the file's vertices are floats; MuJoCo's step matches it exactly).
    let volume = 4.0 * 0.05 * 0.03 * 0.08 / 3.0;
    assert!((binary.total_mass - 1000.0 * volume).abs() < 1e-7 * binary.total_mass, "{}", binary.total_mass);
    // A given mass wins over the density; scale stretches the mesh.
    let m = mesh_body(r#"file="octahedron.stl""#, r#"mass="2""#).unwrap();
    assert!((m.total_mass - 2.0).abs() < 1e-15);
    let m = mesh_body(r#"file="octahedron.stl" scale="2 1 1""#, "").unwrap();
    assert!((m.total_mass - 2.0 * binary.total_mass).abs() < 1e-12);
    // Two disjoint boxes (volumes 1 and 2): exact gives 3; legacy (the default)
    // overcounts as MuJoCo's does (4.775…, tools/mujoco_reference.py agrees); shell uses the area 16.
    let exact = mesh_body(r#"file="two_boxes.obj" inertia="exact""#, r#"density="1""#).unwrap();
    assert!((exact.total_mass - 3.0).abs() < 1e-12, "{}", exact.total_mass);
    let legacy = mesh_body(r#"file="two_boxes.obj""#, r#"density="1""#).unwrap();
    assert!((legacy.total_mass - 4.775219298245616).abs() < 1e-12, "{}", legacy.total_mass);
    let shell = mesh_body(r#"file="two_boxes.obj" inertia="shell""#, r#"density="1""#).unwrap();
    assert!((shell.total_mass - 16.0).abs() < 1e-12, "{}", shell.total_mass);
    // A mesh in the file: a unit right tetrahedron has volume 1/6 and its centre at (1/4, 1/4, 1/4).
    let m = mesh_body(r#"vertex="0 0 0 1 0 0 0 1 0 0 0 1" face="0 2 1 0 1 3 0 3 2 1 2 3""#, r#"density="6""#).unwrap();
    assert!((m.total_mass - 1.0).abs() < 1e-12);
    assert!((m.bodies[1].inertia.first_moment - Vector3::repeat(0.25)).norm() < 1e-12);
}

#[test]
fn mesh_problems_are_errors_only_when_the_mesh_is_needed() {
    let message = |mesh: &str, geom: &str| mesh_body(mesh, geom).map(|_| ()).unwrap_err().to_string();
    // A missing file: fine while an <inertial> gives the mass, an error naming the file when it does not.
    let xml = r#"<mujoco><asset><mesh file="absent.stl"/></asset><worldbody><body><freejoint/>
        <inertial pos="0 0 0" mass="1" diaginertia="1 1 1"/><geom type="mesh" mesh="absent"/></body></worldbody></mujoco>"#;
    assert!(load_str(xml, "robot.xml").is_ok());
    let e = message(r#"file="absent.stl""#, "");
    assert!(e.contains("meshes/absent.stl") && e.contains("not found") && e.contains("<inertial>"), "{e}");
    for (mesh, geom, words) in [
        // Not a closed, outward mesh: faces reversed give a negative volume.
        (r#"vertex="0 0 0 1 0 0 0 1 0 0 0 1" face="0 1 2 0 3 1 0 2 3 1 3 2" inertia="exact""#, "", &["volume", "positive"][..]),
        (r#"file="two_boxes.obj" inertia="convex""#, "", &["convex hull", "exact"]),
        (r#"vertex="0 0 0 1 0 0" face="0 1 2""#, "", &["face index 2"]),
        (r#"vertex="0 0 0 1 0" face="0 1 2""#, "", &["multiples of 3"]),
        (r#"file="ell.obj" refpos="0 0 0""#, "", &["refpos", "not supported"]),
        (r#"file="ell.obj" inertia="solid""#, "", &["inertia", "solid"]),
        (r#"file="../meshes.xml""#, "", &["not an STL or OBJ"]),
    ] {
        let e = message(mesh, geom);
        assert!(words.iter().all(|w| e.contains(w)), "{mesh}: {e}");
    }
    // A geom with a mesh and no type is a sphere fitted to the mesh in MuJoCo (not supported).
    let xml = format!(
        r#"<mujoco><compiler meshdir="meshes"/><asset><mesh file="ell.obj"/></asset>
        <worldbody><body><freejoint/><geom mesh="ell"/></body></worldbody></mujoco>"#
    );
    let e = load_str(&xml, &fixture("tests/model/fixtures/mujoco/robot.xml").display().to_string()).unwrap_err().to_string();
    assert!(e.contains("fitted"), "{e}");
    // A <default><mesh scale> is not applied: a mesh that needs it is refused, not wrong.
    let xml = r#"<mujoco><compiler meshdir="meshes"/><default><mesh scale="2 2 2"/></default><asset><mesh file="ell.obj"/></asset>
        <worldbody><body><freejoint/><geom type="mesh" mesh="ell"/></body></worldbody></mujoco>"#;
    let e = load_str(xml, &fixture("tests/model/fixtures/mujoco/robot.xml").display().to_string()).unwrap_err().to_string();
    assert!(e.contains("<default><mesh>"), "{e}");
}

#[test]
fn the_convexity_check_is_bounded() {
    // A fan of 8 000 thin triangles and as many vertices: 6.4·10⁷ vertex-plane tests, past the bound.
    let n = 8000;
    let vertex: Vec<String> = (0..n).map(|i| format!("{} {} 0", (i as f64 * 0.001).cos(), (i as f64 * 0.001).sin())).collect();
    let face: Vec<String> = (1..n - 1).map(|i| format!("0 {i} {}", i + 1)).collect();
    let mesh = format!(r#"vertex="{} 0 0 1" face="{} 0 1 {n}" inertia="convex""#, vertex.join(" "), face.join(" "));
    let e = mesh_body(&mesh, "").map(|_| ()).unwrap_err().to_string();
    assert!(e.contains("too much work") && e.contains("exact"), "{e}");
}

#[test]
fn malformed_mesh_files_are_errors() {
    let dir = std::env::temp_dir().join(format!("ptsc-mesh-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let cases: [(&str, &[u8]); 5] = [
        ("empty.stl", b""),
        ("short.stl", &[0u8; 90]),
        ("garbage.obj", b"v 1 2\nf 1 2 3 4\nv nan 0 0\n"),
        ("huge_count.stl", &{
            let mut b = vec![0u8; 84];
            b[80..84].copy_from_slice(&u32::MAX.to_le_bytes());
            b
        }),
        ("nan.obj", b"v nan 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
    ];
    for (name, bytes) in cases {
        std::fs::write(dir.join(name), bytes).unwrap();
        let xml = format!(
            r#"<mujoco><asset><mesh name="m" file="{name}"/></asset><worldbody><body><freejoint/>
            <geom type="mesh" mesh="m"/></body></worldbody></mujoco>"#
        );
        let e = load_str(&xml, &dir.join("robot.xml").display().to_string()).map(|_| ()).unwrap_err().to_string();
        assert!(e.contains(name) || e.contains("mesh 'm'"), "{name}: {e}");
    }
    std::fs::remove_dir_all(&dir).ok();
}

#[test]
fn equality_defaults_give_active_and_solref() {
    let xml = pendulum(
        r#"range="-1 1""#,
        r#"<default><equality solref="0.05 0.8" solimp="0.9 0.95 0.001"/><default class="off"><equality active="false"/></default></default>"#,
    )
    .replace("</body></worldbody>", r#"<body name="c"><joint name="k" axis="0 1 0"/><geom size="0.1"/></body></body></worldbody>"#)
    .replace("</mujoco>", r#"<equality><joint joint1="k" joint2="j"/><joint class="off" joint1="k"/><joint joint1="k" solref="0.1 1"/></equality></mujoco>"#);
    let m = load(&xml);
    let e = &m.equalities;
    assert_eq!((e[0].solref, e[0].active), ((0.05, 0.8), true));
    assert_eq!((e[1].solref, e[1].active), ((0.05, 0.8), false), "class 'off' inherits main's solref");
    assert_eq!(e[2].solref, (0.1, 1.0), "its own solref wins");
    let bad = pendulum("", r#"<default><equality polycoef="1"/></default>"#);
    assert!(err(&bad).to_string().contains("polycoef"), "{}", err(&bad));
}

// ---------------------------------------------------------------- joints

#[test]
fn joint_friction_springs_and_actuator_force_ranges_are_stored() {
    let xml = r#"<mujoco><default><joint frictionloss="0.3" armature="0.01"/></default>
      <worldbody><body name="b"><freejoint/><geom size="0.1"/>
        <body name="c"><joint name="j" axis="0 1 0" stiffness="10" springref="30" range="-90 90"
          actuatorfrcrange="-88 88"/><geom size="0.1"/>
          <body name="d"><joint name="k" actuatorfrcrange="-5 5" actuatorfrclimited="false"/><geom size="0.1"/></body>
        </body></body></worldbody></mujoco>"#;
    let m = load(xml);
    let j = joint(&m, "j");
    assert_eq!((j.frictionloss, j.stiffness, j.armature), (0.3, 10.0, 0.01));
    assert!((j.springref - 30f64.to_radians()).abs() < 1e-15, "springref is an angle in the compiler's unit");
    assert_eq!(j.actuator_force_range, Some((-88.0, 88.0)));
    assert_eq!(joint(&m, "k").actuator_force_range, None);
    // A <freejoint> takes no defaults (MuJoCo): no friction on the floating base.
    assert_eq!(m.bodies[1].joint.frictionloss, 0.0);
    // dof_M0: the diagonal of the mass matrix at qpos0, armature included.
    assert!(m.dof_m0.iter().all(|x| *x > 0.0) && m.dof_m0.len() == m.nv);
    for (attrs, words) in [
        (r#"frictionloss="-1""#, &["'frictionloss'", "negative"][..]),
        (r#"stiffness="-1""#, &["'stiffness'", "negative"]),
        (r#"type="ball" stiffness="1""#, &["'stiffness'", "hinge joints only"]),
        (r#"actuatorfrcrange="5 -5""#, &["'actuatorfrcrange'", "lower limit"]),
        (r#"actuatorgravcomp="true""#, &["'actuatorgravcomp'"]),
    ] {
        let e = err(&pendulum(attrs, "")).to_string();
        assert!(words.iter().all(|w| e.contains(w)), "{attrs}: {e}");
    }
}

#[test]
fn joint_spring_oscillates_about_springref_and_friction_loss_stops_a_joint() {
    // No gravity: a free pendulum with a spring, period 2π·√(I/k).
    let spring = pendulum(r#"stiffness="2.6" springref="0.5""#, r#"<option gravity="0 0 0"/>"#);
    let mut sim = simulator(load(&spring));
    let inertia = 0.01 + 0.25; // about the hinge
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for _ in 0..8000 {
        sim.step(&[]).unwrap();
        lo = lo.min(sim.q()[0]);
        hi = hi.max(sim.q()[0]);
    }
    assert!((lo - 0.0).abs() < 1e-3 && (hi - 1.0).abs() < 1e-3, "swings 0 ↔ 1 about 0.5: [{lo}, {hi}]");
    let _ = inertia;
    // Friction loss: a spinning joint stops within F·t ≈ I·ω, and stays (gravity off).
    let xml = pendulum(r#"frictionloss="0.5""#, r#"<option gravity="0 0 0"/>"#);
    let mut sim = simulator(load(&xml));
    sim.set_state(&[0.0], &[2.0]).unwrap();
    let (_, v) = run(&mut sim, &[], 1.5);
    assert!(v[0].abs() < 0.02, "stopped: {}", v[0]);
    let (_, v) = run(&mut sim, &[], 1.0);
    assert!(v[0].abs() < 0.02, "stays stopped: {}", v[0]);
    // Below the friction, a torque moves the joint only as slowly as the regularization allows.
    let xml = pendulum(r#"frictionloss="0.5""#, r#"<option gravity="0 0 0"/><actuator><motor joint="j"/></actuator>"#);
    let mut sim = simulator(load(&xml));
    let (_, v) = run(&mut sim, &[0.3], 1.0);
    assert!(v[0].abs() < 0.02, "held by dry friction: {}", v[0]);
    let (_, v) = run(&mut sim, &[1.0], 0.5);
    assert!(v[0] > 0.5, "a torque above the friction moves it: {}", v[0]);
}

// ---------------------------------------------------------------- actuators

#[test]
fn position_actuators_read_kp_kv_dampratio_and_inheritrange() {
    let xml = r#"<mujoco><compiler angle="radian"/>
      <default><position kp="500" dampratio="1" inheritrange="1"/>
        <default class="soft"><position kp="20" kv="2" ctrlrange="-1 1" forcerange="-5 5" inheritrange="0"/></default>
      </default>
      <worldbody><body name="b"><joint name="j" range="-1 2" armature="0.01"/>
        <inertial pos="0 0 -0.5" mass="1" diaginertia="0.01 0.01 0.01"/>
        <body name="c"><joint name="k"/><geom size="0.1"/></body></body></worldbody>
      <actuator><position name="a" joint="j"/><position name="s" class="soft" joint="k"/>
        <position name="g" joint="k" kp="3" kv="0.5" gear="2" inheritrange="0"/></actuator></mujoco>"#;
    let m = load(xml);
    let a = &m.actuators[0];
    let ActuatorKind::Position { kp, kv } = a.kind else { panic!("{:?}", a.kind) };
    // MuJoCo's rule: the reflected inertia 1/(H⁻¹)ⱼⱼ at qpos0, the child free to move.
    let mut data = ptsc::model::Data::new(&m);
    let h = ptsc::dynamics::crba(&m, &mut data, &m.qpos0).clone();
    let reflected = 1.0 / h.try_inverse().unwrap()[(0, 0)];
    assert!(reflected < m.dof_m0[0], "the child's freedom lowers the inertia the servo sees");
    assert_eq!(kp, 500.0);
    assert!((kv - 2.0 * (500.0 * reflected).sqrt()).abs() < 1e-12, "dampratio 1: kv = 2√(kp·m) = {kv}");
    assert_eq!(a.ctrl_range, Some((-1.0, 2.0)), "inheritrange 1 takes the joint's range");
    let s = &m.actuators[1];
    assert_eq!(s.kind, ActuatorKind::Position { kp: 20.0, kv: 2.0 });
    assert_eq!((s.ctrl_range, s.force_range), (Some((-1.0, 1.0)), Some((-5.0, 5.0))));
    assert_eq!(m.actuators[2].gear[0], 2.0);
    for (extra, words) in [
        (r#"<position joint="j" kv="1" dampratio="1"/>"#, &["not both"][..]),
        (r#"<position joint="j" inheritrange="1"/>"#, &["no range to inherit"]),
        (r#"<position joint="j" kp="-1"/>"#, &["'kp'", "negative"]),
        (r#"<position joint="nope"/>"#, &["unknown joint 'nope'"]),
    ] {
        let e = err(&pendulum("", &format!("<actuator>{extra}</actuator>"))).to_string();
        assert!(words.iter().all(|w| e.contains(w)), "{extra}: {e}");
    }
    let xml = r#"<mujoco><worldbody><body><joint name="b" type="ball"/><geom size="1"/></body></worldbody>
      <actuator><position joint="b"/></actuator></mujoco>"#;
    assert!(err(xml).to_string().contains("hinge joints only"));
}

#[test]
fn general_actuators_read_as_motors_or_position_servos() {
    let xml = pendulum(
        r#"range="-1 1""#,
        r#"<default><general biastype="affine" gainprm="40" biasprm="0 -40 -2"/></default>
        <actuator><general name="servo" joint="j" ctrlrange="-1 1"/>
        <general name="motor" joint="j" biastype="none" gainprm="1"/>
        <general name="ratio" joint="j" gainprm="40" biasprm="0 -40 1"/></actuator>"#,
    );
    let m = load(&xml);
    assert_eq!(m.actuators[0].kind, ActuatorKind::Position { kp: 40.0, kv: 2.0 });
    assert_eq!(m.actuators[1].kind, ActuatorKind::Motor);
    // A positive third bias is MuJoCo's dampratio: kv = 2·ratio·√(kp·m), m the effective inertia.
    let inertia = ptsc::dynamics::effective_inertia(&m)[0];
    let ActuatorKind::Position { kv, .. } = m.actuators[2].kind else { panic!() };
    assert!((kv - 2.0 * (40.0 * inertia).sqrt()).abs() < 1e-12, "{kv}");
    for (attrs, words) in [
        (r#"dyntype="filter""#, &["dyntype", "'filter'"][..]),
        (r#"gaintype="affine""#, &["gaintype"]),
        (r#"biastype="muscle""#, &["biastype", "'muscle'"]),
        (r#"gainprm="3""#, &["neither a motor", "position"]),
        (r#"biastype="affine" gainprm="5" biasprm="1 -5 0""#, &["neither a motor"]),
        (r#"gainprm="1 2 3 4 5 6 7 8 9 10 11""#, &["at most 10"]),
    ] {
        let e = err(&pendulum("", &format!(r#"<actuator><general joint="j" {attrs}/></actuator>"#))).to_string();
        assert!(words.iter().all(|w| e.contains(w)), "{attrs}: {e}");
    }
}

#[test]
fn a_position_servo_holds_its_target_and_force_limits_clamp() {
    // kp = 50, critically damped; gravity pulls the 1 kg at 0.5 m: the steady error is m·g·l·sin(q)/kp.
    let xml = pendulum("", r#"<actuator><position joint="j" kp="50" dampratio="1"/></actuator>"#);
    let mut sim = simulator(load(&xml));
    let (q, v) = run(&mut sim, &[0.5], 3.0);
    let sag = 9.81 * 0.5 * q[0].sin() / 50.0;
    assert!((q[0] - (0.5 - sag)).abs() < 2e-3 && v[0].abs() < 1e-3, "q {} v {}", q[0], v[0]);
    // A force range saturates it: 1 N·m cannot hold 1 kg out at 0.5 m (4.9 N·m at 90°).
    let xml = pendulum("", r#"<actuator><position joint="j" kp="50" kv="5" forcerange="-1 1"/></actuator>"#);
    let mut sim = simulator(load(&xml));
    let (q, _) = run(&mut sim, &[1.5], 3.0);
    assert!(q[0] < 0.3 && sim.output().actuator_force[0] == 1.0, "q {} f {}", q[0], sim.output().actuator_force[0]);
    assert_eq!(sim.output().saturated_actuators, 1);
    // A joint's actuatorfrcrange clamps the sum of its actuators' forces (MuJoCo's qfrc_actuator clamp).
    let xml = pendulum(r#"actuatorfrcrange="-1 1""#, r#"<option gravity="0 0 0"/><actuator><motor joint="j"/><motor joint="j"/></actuator>"#);
    let mut sim = simulator(load(&xml));
    let (_, v) = run(&mut sim, &[2.0, 2.0], 0.1);
    assert!((v[0] - 1.0 * 0.1 / 0.26).abs() < 1e-6, "accelerates at 1 N·m / 0.26 kg·m²: {}", v[0]);
}

// ---------------------------------------------------------------- include, frame

#[test]
fn include_splices_files_relative_to_the_including_file() {
    let m = load_file(&fixture("tests/model/fixtures/include/main.xml")).unwrap();
    assert_eq!(m.name, "included arm");
    assert_eq!(m.nq, 2, "arm.xml includes hand.xml from its own directory");
    assert_eq!(joint(&m, "wrist").damping, 0.5, "the defaults of defaults.xml apply");
    // A problem in an included file names that file and its line.
    let e = load_file(&fixture("tests/model/fixtures/include/bad_main.xml")).unwrap_err();
    match &e {
        ModelError::Mjcf { file, line, element, message } => {
            assert!(file.ends_with("bad_part.xml") && *line == 3 && element == "joint", "{e}");
            assert!(message.contains("damping"), "{e}");
        }
        other => panic!("{other:?}"),
    }
    let e = load_file(&fixture("tests/model/fixtures/include/cycle_a.xml")).unwrap_err().to_string();
    assert!(e.contains("include cycle") && e.contains("cycle_b.xml"), "{e}");
    let e = load_file(&fixture("tests/model/fixtures/include/missing.xml")).unwrap_err().to_string();
    assert!(e.contains("missing.xml:2: <include>") && e.contains("no_such_file.xml"), "{e}");
    // Not a regular file (a device would never end): refused before reading.
    let e = err(r#"<mujoco><include file="/dev/zero"/></mujoco>"#).to_string();
    assert!(e.contains("not a regular file"), "{e}");
    let e = err(r#"<mujoco><include/></mujoco>"#).to_string();
    assert!(e.contains("'file' is required"), "{e}");
}

/// The fixture files under `dir`, by path relative to it, as a page would hand them over.
fn file_map(dir: &std::path::Path, prefix: &str, files: &mut FileMap) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        let name = format!("{prefix}{}", p.file_name().unwrap().to_string_lossy());
        if p.is_dir() {
            file_map(&p, &format!("{name}/"), files);
        } else {
            files.insert(&name, std::fs::read(&p).unwrap());
        }
    }
}

#[test]
fn includes_from_a_file_map_load_as_from_the_file_system() {
    // The fixtures: main.xml includes arm.xml from parts/, which includes hand.xml from its own directory.
    let dir = fixture("tests/model/fixtures/include");
    let mut files = FileMap::new();
    file_map(&dir, "", &mut files);
    let main = std::fs::read_to_string(dir.join("main.xml")).unwrap();
    let from_map = load_str_with_files(&main, "main.xml", &files).unwrap();
    let from_disk = load_file(&dir.join("main.xml")).unwrap();
    assert_eq!(format!("{from_map:?}"), format!("{from_disk:?}"));
    // Talos as the page gets it: talos_motor.xml, and talos.xml by its relative name.
    let talos = fixture("models/third_party/pal_talos");
    let mut files = FileMap::new();
    files.insert("talos.xml", std::fs::read(talos.join("talos.xml")).unwrap());
    let motor = std::fs::read_to_string(talos.join("talos_motor.xml")).unwrap();
    let from_map = load_str_with_files(&motor, "options.mjcf", &files).unwrap();
    let from_disk = load_file(&talos.join("talos_motor.xml")).unwrap();
    assert_eq!(format!("{from_map:?}"), format!("{from_disk:?}"));
    // Missing from the map: named, with the including file and line.
    let e = load_str_with_files(&motor, "options.mjcf", &FileMap::new()).unwrap_err().to_string();
    assert!(e.contains("options.mjcf") && e.contains("talos.xml") && e.contains("no such file"), "{e}");
    // A cycle through the map is found, not followed.
    let mut files = FileMap::new();
    files.insert("a.xml", r#"<mujoco><include file="./b.xml"/></mujoco>"#);
    files.insert("b.xml", r#"<mujoco><include file="sub/../a.xml"/></mujoco>"#);
    let e = load_str_with_files(r#"<mujoco><include file="a.xml"/></mujoco>"#, "main.xml", &files).unwrap_err().to_string();
    assert!(e.contains("include cycle"), "{e}");
    // The map is the only source: a file on disk is not read through it.
    let e = load_str_with_files(r#"<mujoco><include file="/etc/hostname"/></mujoco>"#, "m.xml", &FileMap::new()).unwrap_err();
    assert!(e.to_string().contains("no such file"), "{e}");
}

#[test]
fn frames_compose_their_pose_with_their_children() {
    let xml = r#"<mujoco><default><default class="big"><geom size="0.2"/></default></default>
      <worldbody><frame pos="1 0 0" euler="0 0 90">
        <body name="b" pos="1 0 0"><joint/><geom size="0.1"/>
          <frame pos="0 0 1" childclass="big"><geom name="g" pos="0 1 0"/><site name="s"/></frame>
        </body></frame></worldbody></mujoco>"#;
    let m = load(xml);
    let f = m.frame("b").unwrap();
    let world_from_b = m.bodies[f.body].parent_from_joint * f.body_from_frame;
    assert!((world_from_b.translation - Vector3::new(1.0, 1.0, 0.0)).amax() < 1e-12, "{}", world_from_b.translation);
    let g = m.geoms.iter().find(|g| g.name == "g").unwrap();
    assert!((g.body_from_geom.translation - Vector3::new(0.0, 1.0, 1.0)).amax() < 1e-12);
    assert_eq!(g.shape, ptsc::model::GeomShape::Sphere { radius: 0.2 }, "the frame's childclass");
    let s = m.site_id("s").unwrap();
    assert!((m.sites[s].body_from_frame.translation - Vector3::new(0.0, 0.0, 1.0)).amax() < 1e-12);
    // The mass of the framed geom counts at its composed position.
    let c = m.bodies[1].inertia.com();
    assert!(c.y > 0.0 && c.z > 0.0, "{c}");
    let e = err(r#"<mujoco><worldbody><body><frame><joint/></frame><geom size="1"/></body></worldbody></mujoco>"#);
    assert!(e.to_string().contains("joints inside a <frame>"), "{e}");
}

// ---------------------------------------------------------------- equality, tendon

#[test]
fn joint_couplings_are_stored_and_simulated_welds_are_warned() {
    let xml = r#"<mujoco><option gravity="0 0 0"/><worldbody><body name="a" pos="0 0 5"><joint name="j1"/>
        <geom size="0.1" pos="0.3 0 0"/><body name="b"><joint name="j2" axis="0 1 0"/><geom size="0.1" pos="0 0 0.3"/></body>
      </body><body name="w"><freejoint/><geom size="0.1"/></body></worldbody>
      <equality><joint name="c" joint1="j1" joint2="j2" polycoef="0 -2 0 0 0" solref="0.01 1"/>
        <weld name="glue" body1="w"/><connect body1="w" body2="a" anchor="0 0 0" active="false"/></equality>
      <actuator><motor joint="j2"/></actuator></mujoco>"#;
    let m = load(xml);
    assert_eq!(m.equalities.len(), 3);
    assert!(matches!(m.equalities[0].kind, EqualityKind::Joint { joint2: Some(_), polycoef, .. } if polycoef[1] == -2.0));
    assert!(m.warnings.iter().any(|w| w.contains("weld") && w.contains("not simulated")), "{:?}", m.warnings);
    let mut sim = simulator(m);
    sim.step(&[0.0]).unwrap();
    let (q, _) = run(&mut sim, &[0.05], 0.5);
    assert!(q[1].abs() > 1e-3 && (q[0] + 2.0 * q[1]).abs() < 0.02 * q[1].abs(), "q1 = −2·q2: {q:?}");
    for (eq, words) in [
        (r#"<joint joint1="j1" joint2="j1"/>"#, &["same joint"][..]),
        (r#"<joint joint1="nope"/>"#, &["unknown joint 'nope'"]),
        (r#"<joint joint1="j1" solref="-100 -1"/>"#, &["'solref'", "positive"]),
        (r#"<joint/>"#, &["'joint1' is required"]),
        (r#"<glue/>"#, &["equality"]),
    ] {
        let xml = pendulum("", &format!("<equality>{}</equality>", eq.replace("j1", "j")));
        let e = err(&xml).to_string();
        assert!(words.iter().all(|w| e.contains(w)), "{eq}: {e}");
    }
}

#[test]
fn fixed_tendon_limits_are_stored_and_simulated() {
    let xml = r#"<mujoco><compiler angle="radian"/><option gravity="0 0 0"/><worldbody><body name="a" pos="0 0 5">
        <joint name="h" axis="0 1 0"/><geom size="0.1" pos="0 0 -0.3"/>
        <body name="b" pos="0 0 -0.5"><joint name="k" axis="0 1 0"/><geom size="0.1" pos="0 0 -0.3"/></body></body></worldbody>
      <tendon><fixed name="t" limited="true" range="-0.3 0.2" stiffness="1"><joint joint="h" coef=".5"/><joint joint="k" coef="-.5"/></fixed>
        <spatial name="s"/></tendon>
      <actuator><motor joint="h"/></actuator></mujoco>"#;
    let m = load(xml);
    assert_eq!(m.tendons[0].range, Some((-0.3, 0.2)));
    assert_eq!(m.tendons[0].joints.len(), 2);
    assert!(m.warnings.iter().any(|w| w.contains("fixed tendon 't'") && w.contains("stiffness")), "{:?}", m.warnings);
    assert!(m.warnings.iter().any(|w| w.contains("spatial tendon 's'")), "{:?}", m.warnings);
    let mut sim = simulator(m);
    let (q, _) = run(&mut sim, &[2.0], 1.0);
    let length = 0.5 * q[0] - 0.5 * q[1];
    assert!(length < 0.2 + 0.01, "the tendon stops at its upper limit: {length}");
    let e = err(r#"<mujoco><tendon><fixed range="0 1"/></tendon></mujoco>"#).to_string();
    assert!(e.contains("at least one <joint>"), "{e}");
}

// ---------------------------------------------------------------- every problem at once

#[test]
fn every_problem_of_a_file_is_reported_at_once() {
    let xml = r#"<mujoco>
  <default><joint springiness="1"/></default>
  <worldbody>
    <body name="a"><joint name="j" damping="-1"/><geom size="0.1"/></body>
    <body name="b"><joint name="k"/><geom type="ellipsoid" size="1 1 1"/>
      <body name="c"><joint name="l"/><geom size="0.1"/></body></body>
    <body name="d"><joint name="m"/><geom size="0.1" rgba="2 0 0 1"/></body>
  </worldbody>
  <actuator><motor joint="j"/><motor joint="l"/><motor joint="nope"/><velocity joint="m"/></actuator>
</mujoco>"#;
    let e = err(xml);
    let lines: Vec<u32> = e
        .problems()
        .iter()
        .map(|p| match p {
            ModelError::Mjcf { line, .. } => *line,
            other => panic!("{other:?}"),
        })
        .collect();
    // The motors on j and l are not reported again: their joints' problems are.
    assert_eq!(lines, vec![2, 4, 5, 7, 9, 9], "{e}");
    let text = e.to_string();
    assert!(text.starts_with("6 problems:"), "{text}");
    for word in ["'springiness'", "'damping'", "ellipsoid", "'rgba'", "unknown joint 'nope'", "<velocity>"] {
        assert!(text.contains(word), "{word}: {text}");
    }
    // Up to a cap, then counted.
    let bodies: String = (0..30).map(|i| format!(r#"<body name="b{i}"><joint/><geom size="-1"/></body>"#)).collect();
    let e = err(&format!("<mujoco><worldbody>{bodies}</worldbody></mujoco>"));
    match &e {
        ModelError::Several { errors, more } => assert_eq!((errors.len(), *more), (MAX_REPORTED_PROBLEMS, 30 - MAX_REPORTED_PROBLEMS)),
        other => panic!("{other:?}"),
    }
    assert!(e.to_string().contains("and 10 more"), "{e}");
}

// ---------------------------------------------------------------- all together, and published files

#[test]
fn the_features_work_together() {
    let xml = r#"<mujoco model="all"><compiler angle="radian" meshdir="meshes"/>
      <asset><mesh file="torso.stl"/></asset>
      <default><default class="r"><joint armature="0.01" frictionloss="0.1" damping="0.5"/>
        <position kp="100" dampratio="1" inheritrange="1"/>
        <default class="visual"><geom type="mesh" group="2" density="0"/></default></default></default>
      <worldbody><body name="torso" pos="0 0 1" childclass="r"><freejoint/>
        <inertial pos="0 0 0" mass="10" diaginertia="0.1 0.1 0.1"/><geom class="visual" mesh="torso"/>
        <frame pos="0 0.1 0"><body name="l"><joint name="lh" axis="2 1 1" range="-1 1" stiffness="5" actuatorfrcrange="-20 20"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.03"/></body></frame>
        <frame pos="0 -0.1 0"><body name="r"><joint name="rh" axis="0 1 0" range="-1 1"/>
          <geom type="capsule" fromto="0 0 0 0 0 -0.4" size="0.03"/></body></frame>
      </body></worldbody>
      <equality><joint joint1="rh" joint2="lh"/></equality>
      <tendon><fixed range="-1 1"><joint joint="lh" coef="1"/><joint joint="rh" coef="1"/></fixed></tendon>
      <actuator><position class="r" joint="lh"/></actuator></mujoco>"#;
    let m = load(xml);
    assert_eq!((m.nq, m.nv, m.nu()), (9, 8, 1));
    assert!(matches!(joint(&m, "lh").kind, JointKind::Hinge { axis } if (axis.norm() - 1.0).abs() < 1e-15));
    let mut sim = simulator(m);
    let (q, _) = run(&mut sim, &[0.5], 0.2);
    assert!(q.iter().all(|x| x.is_finite()));
}

/// The published files, shipped unchanged under models/third_party/ (XML
/// only; their meshes are not shipped and not needed).
const PUBLISHED: [(&str, usize, usize, usize); 11] = [
    // (file, nq, nv, nu)
    ("models/third_party/unitree_g1/g1.xml", 36, 35, 29),
    ("models/third_party/unitree_h1/h1.xml", 26, 25, 19),
    ("models/third_party/robotis_op3/op3.xml", 27, 26, 20),
    ("models/third_party/pal_talos/talos.xml", 51, 50, 0),
    ("models/third_party/pal_talos/talos_motor.xml", 51, 50, 32),
    ("models/third_party/unitree_g1/scene.xml", 36, 35, 29),
    ("models/third_party/booster_t1/t1.xml", 30, 29, 23),
    ("models/third_party/apptronik_apollo/apptronik_apollo.xml", 39, 38, 32),
    ("models/third_party/berkeley_humanoid/berkeley_humanoid.xml", 19, 18, 12),
    ("models/third_party/fourier_n1/n1.xml", 30, 29, 23),
    ("models/third_party/dm_control_humanoid/humanoid.xml", 28, 27, 21),
];

#[test]
fn published_humanoids_load_unchanged() {
    for (file, nq, nv, nu) in PUBLISHED {
        let m = load_file(&fixture(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!((m.nq, m.nv, m.nu()), (nq, nv, nu), "{file}");
        assert!(m.total_mass > 1.0 && m.total_mass.is_finite(), "{file}: {}", m.total_mass);
        // A short fall in the air stays finite (servos held at qpos0): 1000 steps, 0.5 s.
        let ctrl: Vec<f64> = m
            .actuators
            .iter()
            .map(|a| match a.kind {
                ActuatorKind::Motor => 0.0,
                ActuatorKind::Position { .. } => m.qpos0[m.bodies[a.body].joint.idx_q],
            })
            .collect();
        let mut sim = simulator(m);
        // 2 m up, clear of the ground (Talos's base starts at 0.1 m, its feet below the floor).
        let mut q = sim.q().to_vec();
        q[2] += 2.0;
        let v = vec![0.0; sim.model().nv];
        sim.set_state(&q, &v).unwrap();
        for k in 0..1000 {
            if let Err(e) = sim.step(&ctrl) {
                panic!("{file}: step {k}: {e}");
            }
        }
    }
    // Menagerie's scene.xml includes the robot file.
    let m = load_file(&fixture("models/third_party/unitree_g1/scene.xml")).unwrap();
    assert_eq!(m.nu(), 29);
    // What each reads but does not simulate is said.
    let talos = load_file(&fixture("models/third_party/pal_talos/talos.xml")).unwrap();
    assert_eq!(talos.equalities.len(), 6);
    assert!(talos.equalities.iter().all(|e| matches!(e.kind, EqualityKind::Joint { .. }) && e.solref == (0.01, 1.0)));
    assert_eq!(joint(&talos, "torso_1_joint").frictionloss, 2.0);
    let humanoid = load_file(&fixture("models/third_party/dm_control_humanoid/humanoid.xml")).unwrap();
    assert_eq!(humanoid.tendons.len(), 2);
    assert!(joint(&humanoid, "abdomen_z").stiffness == 20.0);
}

/// The simulator caps joint damping, limit springs and limit dampers of light
/// joints for stability (`sim/passive.rs`, `sim/limits.rs`); humanoid26 must
/// keep every value exactly (the golden runs depend on it): no cap binds.
#[test]
fn humanoid26_is_below_every_stability_cap() {
    let m = load_str(ptsc::HUMANOID26_MJCF, "humanoid26.xml").unwrap();
    let mut data = ptsc::model::Data::new(&m);
    let h = ptsc::dynamics::crba(&m, &mut data, &m.qpos0).clone();
    let inv = h.cholesky().unwrap().inverse();
    let s = SimSettings::default();
    let dt = s.timestep;
    let mut tightest = f64::INFINITY;
    for i in 0..m.nv {
        let eff = 1.0 / inv[(i, i)];
        assert!(m.dof_damping[i] <= 0.5 * eff / dt, "dof {i}: damping {} vs cap {}", m.dof_damping[i], 0.5 * eff / dt);
        let b = &m.bodies[m.dof_body[i]];
        if b.joint.range.is_some() {
            assert!(s.joint_limits.stiffness <= eff / (dt * dt) && s.joint_limits.damping <= eff / dt, "dof {i}: {eff}");
            tightest = tightest.min(eff / dt / s.joint_limits.damping);
        }
    }
    assert!(tightest > 1.0, "{tightest}");
    // No friction loss, springs, couplings or tendons: nothing else is added.
    assert!(m.bodies.iter().all(|b| b.joint.frictionloss == 0.0 && b.joint.stiffness == 0.0));
    assert!(m.equalities.is_empty() && m.tendons.is_empty() && m.warnings.is_empty());
}

/// The controller commands torques: a world turns position servos into torque
/// sources (docs/robots.md) within their force range, and the controller
/// drives them as motors; the loaded model itself keeps its servos.
#[test]
fn position_servos_become_torque_sources_in_a_world() {
    use ptsc::world::{World, WorldSettings};
    // The knees (hinges) get servos with a force range; the ball-jointed hips keep their motors.
    let servos: String = ptsc::HUMANOID26_MJCF
        .lines()
        .map(|l| {
            if l.contains("<motor") && l.contains("knee") {
                l.replace("<motor ", "<position kp=\"100\" forcerange=\"-240 240\" ").replace("ctrllimited=\"true\" ctrlrange=\"-250 250\"", "ctrlrange=\"0 2.6\"")
            } else {
                l.to_string()
            }
        })
        .collect::<Vec<_>>()
        .join("\n");
    let m = load_str(&servos, "humanoid26_servos.xml").unwrap();
    assert_eq!(m.actuators.iter().filter(|a| matches!(a.kind, ActuatorKind::Position { kp, .. } if kp == 100.0)).count(), 2);
    let mut world = World::new(m.clone(), WorldSettings::default()).unwrap();
    let knee = world.model().actuators.iter().position(|a| a.name.contains("knee")).unwrap();
    assert_eq!(world.model().actuators[knee].kind, ActuatorKind::Motor);
    assert_eq!(world.model().actuators[knee].ctrl_range, None, "a servo's ctrlrange is angles");
    assert_eq!(world.description().torque_limits[knee], (-240.0, 240.0), "its forcerange bounds the torque");
    world.step(200).unwrap();
    assert!(!world.fell());
    let mut passive = World::new(m, WorldSettings { run_controller: false, ..WorldSettings::default() }).unwrap();
    passive.step(20).unwrap();
}

/// Past the cap, problems are only counted: no line lookups (each a scan of
/// the file), so a file with 10 000 bad elements costs no more than with 20.
#[test]
fn problems_past_the_cap_cost_no_line_lookups() {
    let geoms = r#"<geom size="-1"/>"#.repeat(10_000);
    let xml = format!(r#"<mujoco><worldbody><body><joint/>{geoms}</body></worldbody></mujoco>"#);
    let (result, stats) = ptsc::mjcf::load_str_with_stats(&xml, "many.xml");
    match result {
        Err(ModelError::Several { errors, more }) => assert_eq!((errors.len(), more), (MAX_REPORTED_PROBLEMS, 10_000 - MAX_REPORTED_PROBLEMS)),
        other => panic!("{other:?}"),
    }
    assert!(stats.line_lookups <= MAX_REPORTED_PROBLEMS as u64 + 2, "{stats:?}");
}
