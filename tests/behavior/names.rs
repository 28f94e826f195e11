//! Every name a user types or reads is the library's: the page's option
//! controls, the option names in the page's and the tests' JavaScript and in
//! www/README.md are options of the table in `src/world/options.rs`; the
//! `DemoStatus` TypeScript interface (src/wasm/types.rs) has exactly the fields the world's
//! status serializes to.

use ptsc::world::{World, WorldSettings, OPTION_NAMES};
use std::collections::BTreeSet;

fn read(path: &str) -> String {
    std::fs::read_to_string(std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path)).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The quoted words after `marker` in `text` (`data-option="NAME"`, `setOption('NAME'`).
fn after(text: &str, marker: &str) -> Vec<String> {
    text.match_indices(marker)
        .filter_map(|(i, _)| {
            let rest = &text[i + marker.len()..];
            let end = rest.find(['"', '\'', '`'])?;
            Some(rest[..end].to_string())
        })
        .collect()
}

#[test]
fn the_page_and_its_docs_use_the_option_names() {
    let known: BTreeSet<&str> = OPTION_NAMES.iter().copied().collect();
    let controls = after(&read("www/index.html"), "data-option=\"");
    assert!(controls.len() >= 9, "{controls:?}");
    let mut used = controls.clone();
    let mut files: Vec<String> = ["tests/browser/e2e.mjs", "tests/browser/rate.mjs", "tests/browser/memory.mjs", "www/README.md"].map(String::from).to_vec();
    let js = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("www/js");
    for e in std::fs::read_dir(&js).unwrap() {
        let name = e.unwrap().file_name().into_string().unwrap();
        if name.ends_with(".js") {
            files.push(format!("www/js/{name}"));
        }
    }
    for file in &files {
        let text = read(file);
        used.extend(after(&text, "setOption('"));
        used.extend(after(&text, "setOption(\""));
        // live.js: its sliders' options, and the records it sets.
        used.extend(after(&text, "{ option: '"));
        used.extend(after(&text, "this.set(null, '"));
    }
    assert!(used.iter().any(|n| n == "stackLevels") && used.iter().any(|n| n == "comGain"), "the live-edit panel's options are checked too");
    for name in &used {
        assert!(known.contains(name.as_str()), "'{name}' is not an option of src/world/options.rs: {known:?}");
    }
    // www/README.md points at the generated declaration instead of copying it.
    let readme = read("www/README.md");
    assert!(!readme.contains("interface DemoOptions {"), "www/README.md copies DemoOptions; point at pkg/ptsc.d.ts");
}

/// The top-level field names of a TypeScript interface in src/wasm/types.rs.
fn declared_fields(interface: &str) -> BTreeSet<String> {
    let wasm = read("src/wasm/types.rs");
    let start = wasm.find(&format!("export interface {interface} {{")).unwrap_or_else(|| panic!("{interface} in src/wasm/types.rs"));
    let body = &wasm[start..];
    let body = &body[body.find('{').unwrap() + 1..body.find("\n}").unwrap()];
    // Field names at the top level of the interface: `name:` or `name?:` outside nested braces and comments.
    let mut declared = BTreeSet::new();
    let mut depth = 0;
    for line in body.lines() {
        let line = line.trim();
        if line.starts_with("/**") || line.starts_with('*') {
            continue;
        }
        let mut token = String::new();
        for c in line.chars() {
            match c {
                '{' | '[' => depth += 1,
                '}' | ']' => depth -= 1,
                ':' if depth == 0 && !token.trim().is_empty() => {
                    declared.insert(token.trim().trim_end_matches('?').to_string());
                    token.clear();
                }
                ';' if depth == 0 => token.clear(),
                _ if depth == 0 => token.push(c),
                _ => {}
            }
        }
    }
    declared
}

fn keys(v: &serde_json::Value) -> BTreeSet<String> {
    v.as_object().unwrap().keys().cloned().collect()
}

#[test]
fn demo_status_declaration_matches_the_serialized_status() {
    let mut world = World::humanoid(WorldSettings::default()).unwrap();
    world.step(10).unwrap();
    let status = serde_json::to_value(world.status()).unwrap();
    assert_eq!(declared_fields("DemoStatus"), keys(&status), "DemoStatus in src/wasm/types.rs against WorldStatus's serde names");
    // The inspection drawer's and the stack editor's records too.
    let inspect = serde_json::to_value(world.inspect().expect("a control step to inspect")).unwrap();
    assert_eq!(declared_fields("StepInspection"), keys(&inspect), "StepInspection against the serialized inspection");
    let stacks = serde_json::to_value(world.stack_orders().unwrap()).unwrap();
    assert_eq!(declared_fields("StackOrders"), keys(&stacks), "StackOrders against the serialized stacks");
}
