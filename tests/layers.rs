//! The layers of docs/architecture.md: dependencies point one way. The runtime (fmi2, fmi3,
//! runtime, model, solver, numerics) never reaches the command-line tools or the
//! analyses; description and the ABI layers share only `interface`; `unsafe` lives in
//! the ABI layers (fmi2, fmi3 and the ffi helpers they share) alone.

use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Every `crate::<module>` a source folder names.
fn imports(folder: &str) -> Vec<(String, String)> {
    let mut found = Vec::new();
    let mut stack = vec![Path::new(ROOT).join("src").join(folder)];
    while let Some(path) = stack.pop() {
        if path.is_dir() {
            for entry in std::fs::read_dir(&path).expect("readable source folder") {
                stack.push(entry.expect("entry").path());
            }
        } else if path.extension().is_some_and(|e| e == "rs") {
            let text = std::fs::read_to_string(&path).expect("readable source");
            for (at, _) in text.match_indices("crate::") {
                let module: String = text[at + 7..]
                    .chars()
                    .take_while(|c| c.is_alphanumeric() || *c == '_')
                    .collect();
                found.push((path.display().to_string(), module));
            }
        }
    }
    found
}

#[test]
fn dependencies_point_one_way() {
    let forbidden: &[(&str, &[&str])] = &[
        (
            "numerics",
            &[
                "model",
                "solver",
                "fmi2",
                "fmi3",
                "runtime",
                "description",
                "analysis",
                "cli",
                "pack",
            ],
        ),
        (
            "solver",
            &["model", "fmi2", "description", "analysis", "cli", "pack"],
        ),
        (
            "model",
            &["fmi2", "description", "analysis", "cli", "pack", "system"],
        ),
        (
            "system",
            &["fmi2", "description", "analysis", "cli", "pack"],
        ),
        (
            "interface",
            &["model", "fmi2", "description", "analysis", "cli", "pack"],
        ),
        ("description", &["fmi2", "analysis", "cli", "pack"]),
        ("fmi2", &["analysis", "cli", "pack", "fmi3"]),
        ("fmi3", &["analysis", "cli", "pack", "fmi2"]),
        ("runtime", &["fmi2", "fmi3", "analysis", "cli", "pack"]),
        ("analysis", &["fmi2", "cli", "pack"]),
    ];
    for (folder, banned) in forbidden {
        for (file, module) in imports(folder) {
            assert!(
                !banned.contains(&module.as_str()),
                "{file} ({folder}) uses crate::{module}"
            );
        }
    }
}

#[test]
fn unsafe_code_is_forbidden_outside_the_abi_layers() {
    for folder in [
        "analysis",
        "cli",
        "description",
        "interface",
        "model",
        "numerics",
        "pack",
        "runtime",
        "solver",
        "system",
    ] {
        let module = Path::new(ROOT).join("src").join(folder).join("mod.rs");
        let text = std::fs::read_to_string(&module).expect("mod.rs");
        assert!(
            text.contains("#![forbid(unsafe_code)]"),
            "{} lacks #![forbid(unsafe_code)]",
            module.display()
        );
    }
}
