//! The checked-in modelDescription.xml files under `modelDescription/<system>/<component>.xml`
//! are what packing each example (`examples/*/system.toml`) generates now. Run with
//! `UPDATE_GENERATED=1` to rewrite them. Builds the example's units with cargo.

mod common;

use host::pack::{model_description_texts, PackOptions};
use host::system::System;

#[test]
fn checked_in_model_descriptions_are_fresh() {
    let root = common::workspace();
    let checked_in = root.join("modelDescription");
    let mut systems: Vec<_> = std::fs::read_dir(root.join("examples"))
        .map(|d| d.filter_map(Result::ok).map(|e| e.path().join("system.toml")).filter(|p| p.is_file()).collect())
        .unwrap_or_default();
    systems.sort();
    let mut names = Vec::new();
    let mut stale = Vec::new();
    for path in &systems {
        let system = System::load(path).unwrap_or_else(|e| panic!("{e}"));
        names.push(system.name.clone());
        let texts = model_description_texts(&system, &PackOptions { quiet: true, ..PackOptions::default() })
            .unwrap_or_else(|e| panic!("{e}"));
        for (component, xml) in texts {
            let file = checked_in.join(&system.name).join(format!("{component}.xml"));
            if !file.exists() && std::env::var("UPDATE_GENERATED").as_deref() != Ok("1") {
                stale.push(format!("{} is missing; run the tests with UPDATE_GENERATED=1 to write it", file.display()));
                continue;
            }
            if let Err(e) = fmu_core::exports::check_generated(&file, &xml) {
                stale.push(e);
            }
        }
    }
    if let Ok(dirs) = std::fs::read_dir(&checked_in) {
        for d in dirs.filter_map(Result::ok).filter(|d| d.path().is_dir()) {
            let name = d.file_name().to_string_lossy().into_owned();
            if !names.contains(&name) {
                stale.push(format!(
                    "{} belongs to no example system (no examples/*/system.toml has name = \"{name}\")",
                    d.path().display()
                ));
            }
        }
    }
    assert!(stale.is_empty(), "{}", stale.join("\n"));
}
