//! The MJCF loader against hostile input: cost that must stay linear in the
//! file (measured as peak heap and counted work, not time), values outside
//! the physical ranges, overflowing orientations, names that would collide
//! with generated ones, and huge values quoted in errors.
//!
//! The peak heap is this thread's, from the test binary's counting allocator,
//! so other tests running beside these do not disturb it.

use ptsc::error::ModelError;
use ptsc::mjcf::{load_str, load_str_with_stats, LoadStats};
use ptsc::model::{BodySpec, JointKind, JointSpec, Model, ModelBuilder};
use ptsc::spatial::{Inertia, Matrix3, Transform, Vector3};

/// One load: its result, its counted work and the peak heap it added (bytes),
/// counted on this thread by the test binary's allocator (`tests/support/alloc.rs`).
fn measured_load(xml: &str) -> (Result<Model, ModelError>, LoadStats, usize) {
    let ((result, stats), peak) = crate::support::alloc::peak_bytes(|| load_str_with_stats(xml, "hostile.xml"));
    (result, stats, peak)
}

// ---------------------------------------------------------------- generators

/// `n` named sites on one body.
fn named_sites(n: usize) -> String {
    let mut s = String::from(r#"<mujoco><worldbody><body name="b"><joint/><geom size="1"/>"#);
    for i in 0..n {
        s += &format!(r#"<site name="s{i}" pos="0 0 {}"/>"#, i % 10);
    }
    s + "</body></worldbody></mujoco>"
}

/// A chain of `n` nested unnamed bodies without joints (all fused into the first).
fn nested_jointless_bodies(n: usize) -> String {
    let mut s = String::from(r#"<mujoco><worldbody><body name="b"><joint/><geom size="1"/>"#);
    s += &r#"<body pos="0 0 0.001"><geom size="0.01"/>"#.repeat(n);
    s += &"</body>".repeat(n);
    s + "</body></worldbody></mujoco>"
}

/// `n` named bodies, each with a named joint driven by a named motor.
fn named_bodies_and_motors(n: usize) -> String {
    let mut s = String::from("<mujoco><worldbody>");
    for i in 0..n {
        s += &format!(r#"<body name="b{i}"><joint name="j{i}"/><geom size="1"/></body>"#);
    }
    s += "</worldbody><actuator>";
    for i in 0..n {
        s += &format!(r#"<motor name="m{i}" joint="j{i}"/>"#);
    }
    s + "</actuator></mujoco>"
}

/// `n` nested default classes, each setting several attributes, with elements
/// in classes spread over the depth (the deepest included).
fn nested_defaults(n: usize) -> String {
    let mut s = String::from("<mujoco><default>");
    for i in 0..n {
        s += &format!(
            r#"<default class="c{i}"><joint damping="{}" armature="0.01"/><geom size="{}" rgba="0.1 0.2 0.3 1" density="900"/><site size="0.01"/><motor gear="{}"/>"#,
            i % 5,
            0.01 + (i % 7) as f64 * 0.01,
            1 + i % 3
        );
    }
    s += &"</default>".repeat(n);
    s += r#"</default><worldbody><body name="b"><joint class="c0"/>"#;
    let step = (n / 1000).max(1);
    let mut k = 0;
    for i in (0..n).step_by(step).chain([n - 1]) {
        s += &format!(r#"<geom class="c{i}"/><site class="c{i}"/>"#);
        k += 1;
    }
    s += r#"<body name="c"><joint name="j" class=""#;
    s += &format!(r#"c{}"/><geom size="1"/></body></body></worldbody><actuator>"#, n - 1);
    s += &format!(r#"<motor joint="j" class="c{}"/>"#, n - 1);
    assert!(k > 0);
    s + "</actuator></mujoco>"
}

// ---------------------------------------------------------------- linear cost

/// Loading 10k and 100k of each kind of element: peak heap and counted work
/// grow at most 12 times for 10 times the input, and no line number is made.
#[test]
fn cost_is_linear_in_sites_bodies_names_and_nested_defaults() {
    type Generator = fn(usize) -> String;
    let cases: [(&str, Generator); 4] = [
        ("named sites", named_sites),
        ("nested jointless bodies", nested_jointless_bodies),
        ("named bodies and motors", named_bodies_and_motors),
        ("nested default classes", nested_defaults),
    ];
    for (what, make) in cases {
        let mut runs = Vec::new();
        for n in [10_000, 100_000] {
            let xml = make(n);
            let started = std::time::Instant::now();
            let (result, stats, peak) = measured_load(&xml);
            let seconds = started.elapsed().as_secs_f64();
            let model = result.unwrap_or_else(|e| panic!("{what}, n = {n}: {e}"));
            println!(
                "{what}: n = {n}, file {} KB, {seconds:.3} s, peak heap {:.1} MB, {stats:?}, {} bodies",
                xml.len() / 1024,
                peak as f64 / 1e6,
                model.nbodies()
            );
            assert_eq!(stats.line_lookups, 0, "{what}: a valid file needs no line numbers");
            runs.push((xml.len(), stats, peak));
        }
        let [(len_small, small, peak_small), (len_large, large, peak_large)] = [runs[0], runs[1]];
        let ratio = |a: u64, b: u64| a as f64 / b.max(1) as f64;
        let bytes = ratio(len_large as u64, len_small as u64);
        assert!(bytes < 12.0, "{what}: the generator is not linear");
        for (name, r) in [
            ("peak heap", ratio(peak_large as u64, peak_small as u64)),
            ("attribute copies", ratio(large.attr_copies, small.attr_copies)),
            ("name probes", ratio(large.name_probes, small.name_probes)),
        ] {
            assert!(r <= 12.0, "{what}: {name} grew {r:.1} times for 10 times the input");
        }
        // Absolute sanity: a few hundred bytes of heap per byte of input would be a leak of structure.
        assert!(peak_large < 64 * len_large, "{what}: peak heap {peak_large} B for {len_large} B of input");
    }
}

// ---------------------------------------------------------------- defaults semantics

/// A nested class copies its parent as read at that moment; `size` and `gear`
/// overlay entry by entry along the chain; a later top-level block changes
/// only classes read after it.
#[test]
fn nested_defaults_keep_mujoco_semantics() {
    let xml = r#"<mujoco>
  <default>
    <geom type="box" size="0.1 0.2 0.3"/>
    <motor gear="2 0 0 0 0 0"/>
    <default class="a">
      <geom size="0.4"/>
      <default class="b">
        <geom size="0.5 0.6"/>
        <motor gear="3"/>
      </default>
    </default>
  </default>
  <default>
    <geom size="0.7"/>
    <default class="late"><geom size="0.8 0.9"/></default>
  </default>
  <worldbody><body name="x"><joint name="j" armature="0.1"/><joint name="k" type="ball" armature="0.1"/>
    <geom name="main"/><geom name="a" class="a"/><geom name="b" class="b"/>
    <geom name="late" class="late"/><geom name="own" class="b" size="0.05"/>
  </body></worldbody>
  <actuator><motor name="m" joint="j" class="b"/><motor name="n" joint="k" class="a" gear="1 1"/></actuator>
</mujoco>"#;
    let m = load_str(xml, "d.xml").unwrap();
    let half = |name: &str| match m.geoms.iter().find(|g| g.name == name).unwrap().shape {
        ptsc::model::GeomShape::Box { half_extents } => [half_extents.x, half_extents.y, half_extents.z],
        other => panic!("{other:?}"),
    };
    assert_eq!(half("main"), [0.7, 0.2, 0.3]);
    assert_eq!(half("a"), [0.4, 0.2, 0.3]);
    assert_eq!(half("b"), [0.5, 0.6, 0.3]);
    assert_eq!(half("late"), [0.8, 0.9, 0.3]);
    assert_eq!(half("own"), [0.05, 0.6, 0.3]);
    assert_eq!(m.actuators[0].gear, [3.0, 0.0, 0.0]);
    assert_eq!(m.actuators[1].gear, [1.0, 1.0, 0.0]);
}

/// An error in an inherited value points at the `<default>` that set it, even many levels up.
#[test]
fn errors_in_deep_inherited_values_point_at_their_default() {
    let mut xml = String::from("<mujoco><default>\n<default class=\"top\"><geom size=\"0.1 x\"/>");
    for i in 0..2000 {
        xml += &format!("<default class=\"c{i}\"><joint damping=\"1\"/>");
    }
    xml += &"</default>".repeat(2001);
    xml += "</default><worldbody><body name=\"b\"><joint/>\n<geom class=\"c1999\"/></body></worldbody></mujoco>";
    let e = load_str(&xml, "deep.xml").unwrap_err().to_string();
    assert!(e.starts_with("deep.xml:2: <geom> attribute 'size' (from default class 'top')"), "{e}");
    assert!(e.contains("'x' is not a number"), "{e}");
}

// ---------------------------------------------------------------- ranges

fn body_with(inner: &str) -> String {
    format!("<mujoco><worldbody><body name=\"b\">\n{inner}</body></worldbody></mujoco>")
}

fn motor(attributes: &str) -> String {
    format!(
        r#"<mujoco><worldbody><body name="b"><joint name="j"/><geom size="1"/></body></worldbody>
<actuator>
<motor joint="j" {attributes}/></actuator></mujoco>"#
    )
}

fn assert_range_error(xml: &str, element: &str, attribute: &str, value: &str) {
    let e = load_str(xml, "r.xml").expect_err(xml).to_string();
    for needle in [
        "r.xml:".to_string(),
        format!("<{element}>"),
        format!("attribute '{attribute}'"),
        format!("'{value}'"),
        "is outside [".to_string(),
        "docs/limits.md".to_string(),
    ] {
        assert!(e.contains(&needle), "{needle:?} missing from: {e}");
    }
    assert!(e.len() < 400, "{e}");
}

#[test]
fn values_outside_the_physical_ranges_are_rejected() {
    let g = r#"<joint/><geom size="0.1"/>"#;
    for (xml, element, attribute, value) in [
        (body_with(r#"<joint/><inertial pos="0 0 0" mass="1e308"/>"#), "inertial", "mass", "1e308"),
        (body_with(r#"<joint/><geom size="0.1" mass="2e5"/>"#), "geom", "mass", "2e5"),
        (body_with(r#"<joint/><geom size="0.1" density="1e9"/>"#), "geom", "density", "1e9"),
        (body_with(r#"<joint/><geom size="1e5"/>"#), "geom", "size", "1e5"),
        (body_with(r#"<joint/><geom type="capsule" size="0.1" fromto="0 0 0 0 0 1e300"/>"#), "geom", "fromto", "1e300"),
        (body_with(&format!(r#"{g}<body pos="1e300 0 0"><joint/><geom size="1"/></body>"#)), "body", "pos", "1e300"),
        (body_with(r#"<joint pos="0 2e4 0"/><geom size="0.1"/>"#), "joint", "pos", "2e4"),
        (body_with(r#"<joint damping="1e300"/><geom size="0.1"/>"#), "joint", "damping", "1e300"),
        (body_with(r#"<joint armature="1e7"/><geom size="0.1"/>"#), "joint", "armature", "1e7"),
        (body_with(r#"<joint range="-1e300 0"/><geom size="0.1"/>"#), "joint", "range", "-1e300"),
        (body_with(r#"<joint ref="1e6"/><geom size="0.1"/>"#), "joint", "ref", "1e6"),
        (body_with(r#"<joint/><geom size="0.1" euler="0 1e200 0"/>"#), "geom", "euler", "1e200"),
        (
            body_with(r#"<joint/><inertial pos="0 0 0" mass="1" diaginertia="1e300 1e300 1e300"/>"#),
            "inertial",
            "diaginertia",
            "1e300",
        ),
        (
            body_with(r#"<joint/><inertial pos="0 0 0" mass="1" fullinertia="1e8 1e8 1e8 0 0 0"/>"#),
            "inertial",
            "fullinertia",
            "1e8",
        ),
        (body_with(r#"<joint/><site size="0.1 1e9"/><geom size="1"/>"#), "site", "size", "1e9"),
        ("<mujoco><option gravity=\"0 0 -1e308\"/></mujoco>".into(), "option", "gravity", "-1e308"),
        ("<mujoco><option timestep=\"1e-300\"/></mujoco>".into(), "option", "timestep", "1e-300"),
        ("<mujoco><option timestep=\"10\"/></mujoco>".into(), "option", "timestep", "10"),
        (motor(r#"gear="1e300""#), "motor", "gear", "1e300"),
        (motor(r#"ctrlrange="-1e300 1""#), "motor", "ctrlrange", "-1e300"),
        (motor(r#"forcerange="0 1e10""#), "motor", "forcerange", "1e10"),
    ] {
        assert_range_error(&xml, element, attribute, value);
    }
    // An out-of-range value in a default class names the class.
    let xml = "<mujoco><default>\n<geom mass=\"1e300\"/></default><worldbody><body name=\"b\"><joint/><geom size=\"1\"/></body></worldbody></mujoco>";
    let e = load_str(xml, "r.xml").unwrap_err().to_string();
    assert!(e.starts_with("r.xml:2: <geom> attribute 'mass' (from default class 'main'): '1e300' is outside"), "{e}");
    // Bounded components can still have too long a sum.
    let e = load_str("<mujoco><option gravity=\"800 800 0\"/></mujoco>", "r.xml").unwrap_err().to_string();
    assert!(e.contains("'gravity'") && e.contains("norm") && e.contains("1000"), "{e}");
    // In degrees the angle range is 1000 rad expressed in degrees.
    assert!(load_str(&body_with(r#"<joint range="-50000 50000"/><geom size="0.1"/>"#), "r.xml").is_ok());
    let xml = "<mujoco><compiler angle=\"radian\"/><worldbody><body name=\"b\">\n<joint range=\"-5000 0\"/><geom size=\"0.1\"/></body></worldbody></mujoco>";
    assert_range_error(xml, "joint", "range", "-5000");
}

/// The largest values of published humanoids (MuJoCo Menagerie's Unitree G1
/// and H1, Robotis OP3, PAL Talos; dm_control's humanoid), each scaled up
/// tenfold, still load.
#[test]
fn real_humanoid_values_are_well_inside_the_ranges() {
    let xml = r#"<mujoco>
  <option timestep="0.0005" gravity="0 0 -98.1"/>
  <worldbody>
    <body name="pelvis" pos="0 0 10.5">
      <freejoint/>
      <inertial pos="0 0 -0.7" mass="450" diaginertia="60 50 30"/>
      <body name="leg" pos="0 1 -1">
        <joint name="hip" axis="0 1 0" range="-1800 1800" damping="500" armature="5"/>
        <inertial pos="0 0 -2" mass="120" fullinertia="10 10 3 -0.1 0.2 0.01"/>
        <geom type="capsule" size="0.6 4" density="10000"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor name="m" joint="hip" gear="1000" ctrlrange="-10000 10000" forcerange="-10000 10000"/></actuator>
</mujoco>"#;
    load_str(xml, "ten_times.xml").unwrap();
}

// ---------------------------------------------------------------- orientations

fn rotation_of(orientation: &str) -> Matrix3<f64> {
    let xml = format!(
        r#"<mujoco><worldbody><body name="b" {orientation}><joint/><geom size="0.1"/></body></worldbody></mujoco>"#
    );
    let m = load_str(&xml, "q.xml").unwrap_or_else(|e| panic!("{orientation}: {e}"));
    m.bodies[m.body_id("b").unwrap()].parent_from_joint.rotation
}

/// Components large enough that their squares overflow give the same rotation
/// as the same direction written small (they used to give the identity or zero).
#[test]
fn huge_orientation_components_are_normalized_without_overflow() {
    for (huge, small) in [
        (r#"quat="1e200 0 0 1e200""#, r#"quat="1 0 0 1""#),
        (r#"quat="0 1.7e308 -1.7e308 0""#, r#"quat="0 1 -1 0""#),
        (r#"axisangle="1e300 0 1e300 90""#, r#"axisangle="1 0 1 90""#),
        (r#"zaxis="0 1e300 1e300""#, r#"zaxis="0 1 1""#),
        (r#"xyaxes="1e300 1e300 0 -1e300 1e300 0""#, r#"xyaxes="1 1 0 -1 1 0""#),
        (r#"xyaxes="1 0 0 1.7e308 1.7e308 1.7e308""#, r#"xyaxes="1 0 0 1 1 1""#),
    ] {
        let (a, b) = (rotation_of(huge), rotation_of(small));
        assert!((a - b).amax() < 1e-12, "{huge}: {a} vs {small}: {b}");
        assert!((a.transpose() * a - Matrix3::identity()).amax() < 1e-12, "{huge}: not a rotation");
    }
    // Tiny ones are still "zero", as MuJoCo's mjEPS has it.
    let e = load_str(&body_with(r#"<joint/><geom size="0.1" quat="1e-8 0 0 0"/>"#), "q.xml").unwrap_err();
    assert!(e.to_string().contains("the quaternion is zero"), "{e}");
    // A huge hinge axis is normalized to its direction (as MuJoCo does), without overflow.
    let m = load_str(&body_with(r#"<joint axis="0 1e300 0"/><geom size="0.1"/>"#), "q.xml").unwrap();
    assert_eq!(m.bodies[1].joint.kind, ptsc::model::JointKind::Hinge { axis: nalgebra::Vector3::new(0.0, 1.0, 0.0) });
}

// ---------------------------------------------------------------- generated names

#[test]
fn user_names_cannot_collide_with_generated_names() {
    // The chain link of left_foot's first joint is named left_foot:left_ankle_pitch.
    let xml = r#"<mujoco><worldbody>
  <body name="left_foot"><joint name="left_ankle_pitch"/><joint name="left_ankle_roll" axis="1 0 0"/><geom size="0.1"/></body>
  <body name="left_foot:left_ankle_pitch"><joint/><geom size="0.1"/></body>
</worldbody></mujoco>"#;
    let e = load_str(xml, "n.xml").unwrap_err().to_string();
    assert!(e.starts_with("n.xml:3: <body> attribute 'name'") && e.contains("':'") && e.contains("reserved"), "{e}");
    let xml = "<mujoco><worldbody><body><joint/><geom size=\"1\"/></body>\n<body name=\"body#1\"><joint/><geom size=\"1\"/></body></worldbody></mujoco>";
    let e = load_str(xml, "n.xml").unwrap_err().to_string();
    assert!(e.starts_with("n.xml:2: <body> attribute 'name'") && e.contains("'#'"), "{e}");
    let xml =
        "<mujoco><worldbody><body name=\"b\">\n<joint name=\"j#0\"/><geom size=\"1\"/></body></worldbody></mujoco>";
    let e = load_str(xml, "n.xml").unwrap_err().to_string();
    assert!(e.starts_with("n.xml:2: <joint> attribute 'name'") && e.contains("'#'"), "{e}");
    // Joint names may contain ':'; an unnamed joint's link does not collide with a joint named like it.
    let xml = r#"<mujoco><worldbody><body><joint armature="0.1"/><joint name="joint0" armature="0.1"/><joint name="a:b" armature="0.1"/><joint armature="0.1"/><geom size="1"/></body></worldbody></mujoco>"#;
    let m = load_str(xml, "n.xml").unwrap();
    let names: Vec<&str> = m.bodies.iter().map(|b| b.name.as_str()).collect();
    assert_eq!(names, ["world", "body#1:#0", "body#1:joint0", "body#1:a:b", "body#1"]);
}

#[test]
fn the_builder_enforces_the_name_rules() {
    let spec = |name: &str, joint: &str| BodySpec {
        name: name.to_string(),
        parent_from_body: Transform::IDENTITY,
        joints: vec![JointSpec::new(joint, JointKind::Hinge { axis: Vector3::z() })],
        inertia: Inertia::from_com(1.0, Vector3::zeros(), Matrix3::identity()),
    };
    let mut b = ModelBuilder::new("m");
    for (name, joint) in [("a:b", "j"), ("a#b", "j"), ("world", "j"), ("a", "j#1")] {
        assert!(matches!(b.add_body(0, spec(name, joint)), Err(ModelError::Invalid(_))), "{name} {joint}");
    }
    assert_eq!(b.add_body(0, spec("", "j")).unwrap(), 1);
    b.add_body(0, spec("a", "k")).unwrap();
    assert!(b.add_body(0, spec("a", "l")).is_err());
    assert!(b.add_body(0, spec("c", "k")).is_err(), "duplicate joint name");
    b.add_motor("m", "k", [1.0, 0.0, 0.0], None, None).unwrap();
    let m = b.build().unwrap();
    assert_eq!(m.bodies[1].name, "body#1");
}

// ---------------------------------------------------------------- quoting

/// No error quotes more than 64 characters of any input value.
#[test]
fn errors_do_not_echo_huge_values() {
    let big = "x".repeat(1 << 20);
    let num = "1".repeat(1 << 20);
    let body = |inner: &str| body_with(&format!("<joint name=\"j\"/><geom size=\"1\"/>{inner}"));
    let cases = [
        body(&format!(r#"<geom size="{big}"/>"#)),
        body(&format!(r#"<geom size="1 {big} 2"/>"#)),
        body(&format!(r#"<geom size="{num}"/>"#)),
        body(&format!(r#"<geom type="{big}" size="1"/>"#)),
        body(&format!(r#"<geom class="{big}" size="1"/>"#)),
        body(&format!(r#"<geom group="{big}" size="1"/>"#)),
        body(&format!(r#"<geom {big}="1"/>"#)),
        body(&format!(r#"<{big}/>"#)),
        body(&format!(r#"<body childclass="{big}"/>"#)),
        body(&format!(r#"<body name="{big}:x"/>"#)),
        body(&format!(r#"<geom mass="{num}" size="1"/>"#)),
        body(&format!(r#"<joint name="{big}"/><joint name="{big}"/>"#)),
        body(&format!(r#"<site name="{big}"/><site name="{big}"/>"#)),
        body(&format!(r#"<geom size="1" pos="{}1"/>"#, "0 ".repeat(1 << 19))),
        body(&format!(r#"<{big}></{big}y>"#)),
        format!(r#"<mujoco><default><default class="{big}"/><default class="{big}"/></default></mujoco>"#),
        format!(r#"<mujoco><worldbody/><actuator><motor joint="{big}"/></actuator></mujoco>"#),
        format!(r#"<mujoco><compiler angle="{big}"/></mujoco>"#),
        format!(r#"<mujoco><option><flag {big}="enable"/></option></mujoco>"#),
        format!(r#"<mujoco><worldbody>&{big};</worldbody></mujoco>"#),
    ];
    for xml in &cases {
        let e = load_str(xml, "big.xml").expect_err("must fail").to_string();
        assert!(e.len() < 600, "{} bytes: {}", e.len(), &e[..e.len().min(300)]);
    }
}
