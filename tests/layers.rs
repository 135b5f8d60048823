//! The layers of docs/architecture.md: dependencies point one way. Every top-level
//! module has a row in [`LAYERS`] listing the modules it may use, so a new module, or a
//! new arrow, fails here until its place is decided. `unsafe` lives in the ABI layer
//! (src/abi/: fmi2, fmi3 and the ffi helpers they share) alone: the crate root denies
//! it, and only that module is allowed it.

use std::collections::BTreeSet;
use std::path::Path;

const ROOT: &str = env!("CARGO_MANIFEST_DIR");

/// Each top-level module of src/ and the crate modules (and root macros) it may use,
/// bottom up.
const LAYERS: &[(&str, &[&str])] = &[
    // The numbers: linear algebra, the matrix exponential, root finding.
    ("numerics", &[]),
    // Exact steps and event location over the numbers.
    ("solver", &["numerics"]),
    // The FMU contract: variable table and roles, GUID, units, Model, ModelError.
    ("fmu", &["variable_table"]),
    // The engines, which know no vehicle.
    ("plant", &["fmu", "numerics", "solver"]),
    // The vehicle kit: corners, bodies, effects, road profiles, table fragments.
    ("vehicle", &["fmu", "plant", "variable_table"]),
    // One folder per FMU and the registry: the roof of the plant layers.
    (
        "models",
        &[
            "fmu",
            "plant",
            "solver",
            "vehicle",
            "variable_table",
            "road_variable_table",
            "model_spec",
        ],
    ),
    // Systems of several FMUs (the SSP vehicle on its road).
    ("systems", &["fmu", "models", "vehicle"]),
    // The generic instance and its state machine, over any registered model.
    ("runtime", &["fmu", "models"]),
    // modelDescription.xml, the manifest and the model pages, from the tables.
    ("description", &["fmu", "models", "plant", "systems"]),
    // The .fmu and .ssp archives.
    ("pack", &["description", "fmu", "systems"]),
    // Native runs: the generic instance driven as a Co-Simulation master drives it.
    ("simulation", &["fmu", "models", "runtime"]),
    // The C ABIs: the only unsafe code.
    ("abi", &["fmu", "models", "runtime"]),
    // The analyses of a linear plant: modes, responses, random road, LQR, sweeps.
    ("analysis", &["fmu", "models", "numerics", "plant"]),
    // The command-line tools.
    (
        "cli",
        &[
            "analysis",
            "description",
            "fmu",
            "models",
            "pack",
            "plant",
            "systems",
        ],
    ),
];

/// The modules that may hold `unsafe`: the C ABIs and their helpers, under src/abi/.
const ABI: [&str; 1] = ["abi"];

fn sources(path: &Path, found: &mut Vec<std::path::PathBuf>) {
    if path.is_dir() {
        for entry in std::fs::read_dir(path).expect("readable source folder") {
            sources(&entry.expect("entry").path(), found);
        }
    } else if path.is_file() && path.extension().is_some_and(|e| e == "rs") {
        found.push(path.to_path_buf());
    }
}

/// Every `crate::<name>` the sources of one top-level module name, with the file.
fn imports(module: &str) -> Vec<(String, String)> {
    let src = Path::new(ROOT).join("src");
    let mut files = Vec::new();
    sources(&src.join(module), &mut files);
    sources(&src.join(format!("{module}.rs")), &mut files);
    let mut found = Vec::new();
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable source");
        for (at, _) in text.match_indices("crate::") {
            let name: String = text[at + 7..]
                .chars()
                .take_while(|c| c.is_alphanumeric() || *c == '_')
                .collect();
            // `$crate::$macro` in a macro names its module at the call site.
            if !name.is_empty() {
                found.push((path.display().to_string(), name));
            }
        }
    }
    found
}

/// The top-level modules: the folders and files of src/ besides the crate roots.
fn top_level_modules() -> BTreeSet<String> {
    let src = Path::new(ROOT).join("src");
    std::fs::read_dir(&src)
        .expect("src/")
        .map(|e| e.expect("entry").path())
        .filter_map(|p| {
            let name = p.file_stem()?.to_str()?.to_string();
            let wanted = p.is_dir() || p.extension().is_some_and(|e| e == "rs");
            (wanted && name != "lib" && name != "bin").then_some(name)
        })
        .collect()
}

#[test]
fn every_module_has_its_place_in_the_layers() {
    let listed: BTreeSet<String> = LAYERS.iter().map(|(m, _)| m.to_string()).collect();
    assert_eq!(
        top_level_modules(),
        listed,
        "src/ and LAYERS in tests/layers.rs differ: give a new module its row (what it may use)"
    );
}

#[test]
fn dependencies_point_one_way() {
    for (module, allowed) in LAYERS {
        for (file, name) in imports(module) {
            assert!(
                name == *module || allowed.contains(&name.as_str()),
                "{file} ({module}) uses crate::{name}, which its layer may not \
                 (tests/layers.rs, docs/architecture.md)"
            );
        }
    }
}

#[test]
fn the_allowed_dependencies_have_no_cycle() {
    // Each module's allowed modules come before it in LAYERS.
    for (at, (module, allowed)) in LAYERS.iter().enumerate() {
        for name in allowed.iter() {
            if let Some(position) = LAYERS.iter().position(|(m, _)| m == name) {
                assert!(
                    position < at,
                    "{module} may use {name}, which sits above it"
                );
            }
        }
    }
}

#[test]
fn unsafe_code_is_denied_outside_the_abi_layers() {
    let lib = std::fs::read_to_string(Path::new(ROOT).join("src/lib.rs")).expect("lib.rs");
    assert!(
        lib.contains("#![deny(unsafe_code)]"),
        "src/lib.rs lacks #![deny(unsafe_code)]"
    );
    let lines: Vec<&str> = lib.lines().collect();
    for (i, line) in lines.iter().enumerate() {
        if line.contains("allow(unsafe_code)") {
            let next = lines.get(i + 1).copied().unwrap_or("");
            assert!(
                ABI.iter().any(|m| next.trim() == format!("pub mod {m};")),
                "src/lib.rs allows unsafe code for `{next}`; only {ABI:?} may have it"
            );
        }
    }
    let mut files = Vec::new();
    sources(&Path::new(ROOT).join("src"), &mut files);
    for path in files {
        let text = std::fs::read_to_string(&path).expect("readable source");
        let relative = path
            .strip_prefix(ROOT)
            .expect("under the root")
            .display()
            .to_string();
        let in_abi = ABI
            .iter()
            .any(|m| relative.starts_with(&format!("src/{m}/")));
        if relative != "src/lib.rs" && !in_abi {
            assert!(
                !text.contains("allow(unsafe_code)"),
                "{relative} allows unsafe code outside the ABI layers"
            );
        }
    }
}
