//! The robots the demo page offers (`models/robots.json`, copied into
//! `www/models/` by `scripts/copy-models.mjs`): every entry loads with the
//! side file next to it, is described, and builds a world with its own
//! behavior defaults, as the page's `new Demo({ mjcf, robotToml })` does; the
//! built-in entry is the library's embedded humanoid26; and every MJCF file
//! under `models/` is either offered or named in `notListed` with a reason,
//! so that a robot added to the repository is not silently left off the page.

use ptsc::robot::Robot;
use ptsc::world::{options, World, WorldSettings};
use serde::Deserialize;
use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Entry {
    id: String,
    name: String,
    file: String,
    #[serde(default)]
    builtin: bool,
    /// The page's defaults for this robot (Demo option names), each with its reason.
    #[serde(default)]
    options: BTreeMap<String, serde_json::Value>,
    #[serde(default)]
    why: Option<String>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields, rename_all = "camelCase")]
struct Manifest {
    #[allow(dead_code)]
    about: String,
    robots: Vec<Entry>,
    not_listed: BTreeMap<String, String>,
}

fn models_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("models")
}

fn manifest() -> Manifest {
    let text = std::fs::read_to_string(models_dir().join("robots.json")).unwrap();
    serde_json::from_str(&text).unwrap_or_else(|e| panic!("models/robots.json: {e}"))
}

fn xml_files(dir: &Path, root: &Path, out: &mut BTreeSet<String>) {
    for e in std::fs::read_dir(dir).unwrap() {
        let p = e.unwrap().path();
        if p.is_dir() {
            xml_files(&p, root, out);
        } else if p.extension().is_some_and(|x| x == "xml") {
            out.insert(p.strip_prefix(root).unwrap().to_string_lossy().replace('\\', "/"));
        }
    }
}

#[test]
fn every_offered_robot_loads_and_builds_a_world() {
    let m = manifest();
    let ids: BTreeSet<&str> = m.robots.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(ids.len(), m.robots.len(), "robot ids must be unique");
    assert_eq!(m.robots.iter().filter(|r| r.builtin).count(), 1, "exactly one built-in robot (the page's default)");
    for r in &m.robots {
        assert!(!r.name.is_empty() && r.id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'), "{}: id is a URL word", r.id);
        let path = models_dir().join(&r.file);
        if r.builtin {
            assert_eq!(std::fs::read_to_string(&path).unwrap(), ptsc::HUMANOID26_MJCF, "{}: the built-in robot is the embedded model", r.id);
        }
        assert_eq!(r.options.is_empty(), r.why.is_none(), "{}: page options come with their reason ('why'), and only with them", r.id);
        let robot = Robot::load(&path).unwrap_or_else(|e| panic!("{}: {e}", r.file));
        let behavior = robot.behavior_defaults().unwrap_or_else(|e| panic!("{}: {e}", r.file));
        let mut settings = WorldSettings { behavior, ..WorldSettings::default() };
        for (name, value) in &r.options {
            options::set(&mut settings, name, value.clone()).unwrap_or_else(|e| panic!("{}: page option {name}: {e}", r.id));
        }
        World::for_robot(robot, settings).unwrap_or_else(|e| panic!("{}: {e}", r.file));
    }
}

#[test]
fn every_model_file_is_offered_or_excluded_with_a_reason() {
    let m = manifest();
    let mut files = BTreeSet::new();
    xml_files(&models_dir(), &models_dir(), &mut files);
    let offered: BTreeSet<String> = m.robots.iter().map(|r| r.file.clone()).collect();
    for f in &files {
        let reason = m.not_listed.get(f);
        assert!(offered.contains(f) != reason.is_some(), "{f}: offered on the page or in notListed (exactly one)");
        assert!(reason.is_none_or(|r| !r.trim().is_empty()), "{f}: give the reason it is not offered");
    }
    for f in offered.iter().chain(m.not_listed.keys()) {
        assert!(files.contains(f), "models/robots.json names {f}, which is not under models/");
    }
}
