//! `suspension pack`, `describe` and `variables`: the FMU archives and the files derived
//! from the variable tables.

use super::{options, CliError};
use crate::description::html::{
    between_markers, markdown_table, model_list, model_page, MODEL_LIST_MARKERS,
};
use crate::description::{fmi3, model_description};
use crate::models;
use crate::models::MODELS;
use crate::pack::ssp::write_ssp;
use crate::pack::{
    check_library, read_binary, write_fmu, Binary, Standard, CROSS_TARGETS, LIBRARY_SUFFIX,
    PLATFORM,
};
use crate::systems::systems;
use std::fs;
use std::path::{Path, PathBuf};

/// Where the running binary was built: `<target>/<profile>/`.
fn profile_dir() -> Result<PathBuf, CliError> {
    let exe = std::env::current_exe()
        .map_err(|e| CliError::usage(format!("cannot locate the suspension binary: {e}")))?;
    exe.parent()
        .map(Path::to_path_buf)
        .ok_or_else(|| CliError::usage("cannot locate the suspension binary's folder"))
}

/// The source tree: two levels above the profile folder when that holds Cargo.toml,
/// else the tree this binary was compiled from.
fn source_root(profile: &Path) -> PathBuf {
    profile
        .parent()
        .and_then(Path::parent)
        .filter(|root| root.join("Cargo.toml").is_file() && root.join("src").is_dir())
        .map(Path::to_path_buf)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")))
}

pub fn pack(args: &[String]) -> Result<String, CliError> {
    let profile = profile_dir()?;
    let mut library = profile.join(format!("libsuspension_fmu{LIBRARY_SUFFIX}"));
    let target = profile.parent().unwrap_or(&profile).to_path_buf();
    let mut out_dir = target.join("fmu");
    let mut ssp_dir = target.join("ssp");
    for (name, value) in options(args, &["--lib", "--out", "--ssp-out"])? {
        match name {
            "--lib" => library = PathBuf::from(value),
            "--out" => out_dir = PathBuf::from(value),
            _ => ssp_dir = PathBuf::from(value),
        }
    }
    let root = source_root(&profile);
    let sources = [
        root.join("src"),
        root.join("Cargo.toml"),
        root.join("Cargo.lock"),
    ];
    check_library(&library, &sources).map_err(|e| CliError::usage(e.to_string()))?;
    let usage = |e: crate::pack::PackError| CliError::usage(e.to_string());
    let mut binaries = vec![read_binary(&library, PLATFORM, LIBRARY_SUFFIX).map_err(usage)?];
    let mut report = String::new();
    // Libraries scripts/cross-build made, when they are as new as the sources.
    for cross in CROSS_TARGETS {
        let built = target
            .join("cross")
            .join(cross.triple)
            .join("release")
            .join(cross.file_name);
        match check_library(&built, &sources) {
            Ok(()) => {
                binaries.push(read_binary(&built, cross.folder, cross.suffix).map_err(usage)?)
            }
            Err(_) if built.exists() => report.push_str(&format!(
                "binaries/{}: {} is older than the sources; run scripts/cross-build\n",
                cross.folder,
                built.display()
            )),
            Err(_) if cross.suffix != ".dylib" => report.push_str(&format!(
                "binaries/{}: not built (scripts/cross-build builds it)\n",
                cross.folder
            )),
            // macOS libraries come only from the release workflow's runners.
            Err(_) => {}
        }
    }
    let folders: Vec<&str> = binaries.iter().map(|b: &Binary| b.folder).collect();
    report.push_str(&format!("platforms: {}\n", folders.join(", ")));
    for entry in MODELS {
        let (path, size) =
            write_fmu(entry.spec, &binaries, &out_dir, Standard::Fmi2).map_err(usage)?;
        report.push_str(&format!("wrote {} ({size} bytes)\n", path.display()));
    }
    // FMI 3.0 beside them, from the same libraries (they export both ABIs).
    let fmi3_dir = out_dir.join("fmi3");
    for entry in MODELS {
        let (path, size) =
            write_fmu(entry.spec, &binaries, &fmi3_dir, Standard::Fmi3).map_err(usage)?;
        report.push_str(&format!("wrote {} ({size} bytes)\n", path.display()));
    }
    for system in systems() {
        let (path, size) =
            write_ssp(&system, &out_dir, &ssp_dir).map_err(|e| CliError::usage(e.to_string()))?;
        report.push_str(&format!("wrote {} ({size} bytes)\n", path.display()));
    }
    Ok(report)
}

pub fn describe(args: &[String]) -> Result<String, CliError> {
    let mut out_dir = source_root(&profile_dir()?).join("modelDescription");
    for (_, value) in options(args, &["--out"])? {
        out_dir = PathBuf::from(value);
    }
    fs::create_dir_all(&out_dir)
        .map_err(|e| CliError::usage(format!("cannot create {}: {e}", out_dir.display())))?;
    let fmi3_dir = out_dir.join("fmi3");
    fs::create_dir_all(&fmi3_dir)
        .map_err(|e| CliError::usage(format!("cannot create {}: {e}", fmi3_dir.display())))?;
    let mut report = String::new();
    for entry in MODELS {
        let file = format!("{}.xml", entry.spec.model_identifier);
        for (xml, path) in [
            (model_description(entry.spec), out_dir.join(&file)),
            (fmi3::model_description(entry.spec), fmi3_dir.join(&file)),
        ] {
            let xml = xml.map_err(|e| CliError::usage(e.to_string()))?;
            fs::write(&path, xml)
                .map_err(|e| CliError::usage(format!("cannot write {}: {e}", path.display())))?;
            report.push_str(&format!("wrote {}\n", path.display()));
        }
    }
    // The pages go to docs/models/ of the source tree, or with --out to DIR/docs/models.
    let docs = if args.is_empty() {
        source_root(&profile_dir()?).join("docs").join("models")
    } else {
        out_dir.join("docs").join("models")
    };
    fs::create_dir_all(&docs)
        .map_err(|e| CliError::usage(format!("cannot create {}: {e}", docs.display())))?;
    for entry in MODELS {
        let path = docs.join(format!("{}.md", entry.spec.model_identifier));
        fs::write(&path, model_page(entry.spec))
            .map_err(|e| CliError::usage(format!("cannot write {}: {e}", path.display())))?;
        report.push_str(&format!("wrote {}\n", path.display()));
    }
    if args.is_empty() {
        let readme = source_root(&profile_dir()?).join("README.md");
        let text = fs::read_to_string(&readme)
            .map_err(|e| CliError::usage(format!("cannot read {}: {e}", readme.display())))?;
        let (begin, end) = MODEL_LIST_MARKERS;
        let updated = between_markers(&text, begin, end, &model_list()).ok_or_else(|| {
            CliError::usage(format!(
                "{} has no {begin} ... {end} markers",
                readme.display()
            ))
        })?;
        fs::write(&readme, updated)
            .map_err(|e| CliError::usage(format!("cannot write {}: {e}", readme.display())))?;
        report.push_str(&format!("wrote {} (the list of FMUs)\n", readme.display()));
    }
    let path = out_dir.join("models.json");
    fs::write(&path, crate::description::manifest::manifest())
        .map_err(|e| CliError::usage(format!("cannot write {}: {e}", path.display())))?;
    report.push_str(&format!("wrote {}\n", path.display()));
    Ok(report)
}

pub fn variables(args: &[String]) -> Result<String, CliError> {
    let name = args.first().map(String::as_str).unwrap_or("QuarterCar");
    let entry =
        models::find(name).ok_or_else(|| CliError::usage(format!("unknown model \"{name}\"")))?;
    Ok(markdown_table(entry.spec))
}
