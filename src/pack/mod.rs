//! The `.fmu` archive: modelDescription.xml, the shared library for each platform under
//! `binaries/<platform>/<modelIdentifier>.<suffix>` and `documentation/index.html`, zipped
//! with deflate and a fixed timestamp so that equal inputs give equal archives; and the
//! `.ssp` archive of a system (`ssp`).

#![forbid(unsafe_code)]

pub mod ssp;

use crate::description::{fmi3, html::documentation_page, model_description};
use crate::fmu::ModelSpec;
use std::fmt;
use std::fs::{self, File};
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::time::SystemTime;
use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

/// The FMI platform folder of the library this build produces.
pub const PLATFORM: &str = if cfg!(all(target_os = "linux", target_pointer_width = "64")) {
    "linux64"
} else if cfg!(all(target_os = "linux", target_pointer_width = "32")) {
    "linux32"
} else if cfg!(all(target_os = "macos")) {
    "darwin64"
} else if cfg!(all(target_os = "windows", target_pointer_width = "64")) {
    "win64"
} else {
    "unknown"
};

/// The shared-library file suffix of this platform.
pub const LIBRARY_SUFFIX: &str = std::env::consts::DLL_SUFFIX;

/// A built library for one platform folder of the FMU.
#[derive(Debug, Clone)]
pub struct Binary {
    /// The folder under `binaries/`: `linux64`, `win64`, `aarch64-linux`.
    pub folder: &'static str,
    /// The file suffix: `.so` or `.dll`.
    pub suffix: &'static str,
    pub bytes: Vec<u8>,
}

/// A platform `scripts/cross-build` builds for: the Rust target, the FMU's folder for
/// it (FMI 2.0 names Windows `win64`; it has no arm64 folder, so the FMI 3.0 platform
/// tuple `aarch64-linux` is used), and the library's file name.
#[derive(Debug, Clone, Copy)]
pub struct CrossTarget {
    pub triple: &'static str,
    pub folder: &'static str,
    pub suffix: &'static str,
    pub file_name: &'static str,
}

/// Built here by scripts/cross-build (Windows, arm64 Linux) or by the release workflow
/// on macOS runners (.github/workflows/release.yml), which puts them in the same place.
pub const CROSS_TARGETS: [CrossTarget; 4] = [
    CrossTarget {
        triple: "x86_64-pc-windows-gnu",
        folder: "win64",
        suffix: ".dll",
        file_name: "suspension_fmu.dll",
    },
    CrossTarget {
        triple: "aarch64-unknown-linux-gnu",
        folder: "aarch64-linux",
        suffix: ".so",
        file_name: "libsuspension_fmu.so",
    },
    CrossTarget {
        triple: "x86_64-apple-darwin",
        folder: "darwin64",
        suffix: ".dylib",
        file_name: "libsuspension_fmu.dylib",
    },
    CrossTarget {
        triple: "aarch64-apple-darwin",
        folder: "aarch64-darwin",
        suffix: ".dylib",
        file_name: "libsuspension_fmu.dylib",
    },
];

/// Read a library into a [`Binary`] for `folder`.
pub fn read_binary(
    path: &Path,
    folder: &'static str,
    suffix: &'static str,
) -> Result<Binary, PackError> {
    let bytes = fs::read(path).map_err(|e| io_error("cannot read", path, e))?;
    Ok(Binary {
        folder,
        suffix,
        bytes,
    })
}

/// Why packing failed, in words for the command line.
#[derive(Debug)]
pub struct PackError(pub String);

impl fmt::Display for PackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for PackError {}

fn io_error(what: &str, path: &Path, e: io::Error) -> PackError {
    PackError(format!("{what} {}: {e}", path.display()))
}

/// Whether the compiler reads a file of this name: Rust sources and the pages they
/// include. A model's checks.toml is for the tests only, so editing it must not make
/// a fresh build look stale (cargo would not rebuild for it).
fn compiled(path: &Path) -> bool {
    matches!(path.extension().and_then(|e| e.to_str()), Some("rs" | "md"))
}

/// The newest modification time among the files the compiler reads under `paths`
/// (recursively), and of `paths` that are files themselves.
pub fn newest_modification(paths: &[PathBuf]) -> Option<SystemTime> {
    let mut newest = None;
    let mut pending: Vec<PathBuf> = paths.to_vec();
    while let Some(path) = pending.pop() {
        let Ok(meta) = fs::metadata(&path) else {
            continue;
        };
        if meta.is_dir() {
            if let Ok(entries) = fs::read_dir(&path) {
                pending.extend(entries.filter_map(|e| e.ok().map(|e| e.path())));
            }
        } else if let Ok(modified) = meta.modified() {
            if compiled(&path) || paths.contains(&path) {
                newest = Some(newest.map_or(modified, |n: SystemTime| n.max(modified)));
            }
        }
    }
    newest
}

/// Refuse a library that is missing or older than the sources it is built from.
pub fn check_library(library: &Path, sources: &[PathBuf]) -> Result<(), PackError> {
    let meta = fs::metadata(library).map_err(|_| {
        PackError(format!(
            "the library {} is missing: run `cargo build --release` first (scripts/build-fmu does both)",
            library.display()
        ))
    })?;
    let built = meta
        .modified()
        .map_err(|e| io_error("cannot read the time of", library, e))?;
    if let Some(newest) = newest_modification(sources) {
        if newest > built {
            return Err(PackError(format!(
                "the library {} is older than the sources: run `cargo build --release` again (scripts/build-fmu does both)",
                library.display()
            )));
        }
    }
    Ok(())
}

/// Which standard an archive follows: its modelDescription.xml and platform folders.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Standard {
    Fmi2,
    Fmi3,
}

impl Standard {
    /// The folder under `binaries/` for a library packed as `fmi2_folder` in FMI 2.0.
    /// FMI 3.0 names platforms by architecture and system (`x86_64-linux`).
    pub fn platform_folder(self, fmi2_folder: &'static str) -> &'static str {
        match (self, fmi2_folder) {
            (Standard::Fmi2, folder) => folder,
            (Standard::Fmi3, "linux64") => "x86_64-linux",
            (Standard::Fmi3, "linux32") => "x86-linux",
            (Standard::Fmi3, "win64") => "x86_64-windows",
            (Standard::Fmi3, "darwin64") => "x86_64-darwin",
            (Standard::Fmi3, folder) => folder,
        }
    }
}

/// Write `<out_dir>/<modelIdentifier>.fmu` for one model with these libraries, in the
/// given standard; returns its path and size.
pub fn write_fmu(
    spec: &ModelSpec,
    binaries: &[Binary],
    out_dir: &Path,
    standard: Standard,
) -> Result<(PathBuf, u64), PackError> {
    let xml = match standard {
        Standard::Fmi2 => model_description(spec),
        Standard::Fmi3 => fmi3::model_description(spec),
    }
    .map_err(|e| PackError(e.to_string()))?;
    let documentation = documentation_page(spec);
    let path = out_dir.join(format!("{}.fmu", spec.model_identifier));
    let names: Vec<String> = binaries
        .iter()
        .map(|b| {
            format!(
                "binaries/{}/{}{}",
                standard.platform_folder(b.folder),
                spec.model_identifier,
                b.suffix
            )
        })
        .collect();
    let mut entries = vec![Entry::deflated(
        "modelDescription.xml",
        xml.as_bytes(),
        0o644,
    )];
    for (name, binary) in names.iter().zip(binaries) {
        entries.push(Entry::deflated(name, &binary.bytes, 0o755));
    }
    entries.push(Entry::deflated(
        "documentation/index.html",
        documentation.as_bytes(),
        0o644,
    ));
    let size = write_zip(&path, &entries)?;
    Ok((path, size))
}

/// One file of an archive: its name, bytes, permissions and compression.
pub struct Entry<'a> {
    pub name: &'a str,
    pub bytes: &'a [u8],
    pub mode: u32,
    pub method: CompressionMethod,
}

impl<'a> Entry<'a> {
    pub fn deflated(name: &'a str, bytes: &'a [u8], mode: u32) -> Self {
        Entry {
            name,
            bytes,
            mode,
            method: CompressionMethod::Deflated,
        }
    }
}

/// Write a zip archive with a fixed timestamp (equal inputs, equal archives), creating
/// its folder; returns its size.
pub fn write_zip(path: &Path, entries: &[Entry]) -> Result<u64, PackError> {
    if let Some(folder) = path.parent() {
        fs::create_dir_all(folder).map_err(|e| io_error("cannot create", folder, e))?;
    }
    let file = File::create(path).map_err(|e| io_error("cannot create", path, e))?;
    let mut zip = ZipWriter::new(file);
    let zip_error =
        |e: zip::result::ZipError| PackError(format!("cannot write {}: {e}", path.display()));
    for entry in entries {
        let options = SimpleFileOptions::default()
            .last_modified_time(DateTime::default())
            .compression_method(entry.method)
            .unix_permissions(entry.mode);
        zip.start_file(entry.name, options).map_err(zip_error)?;
        zip.write_all(entry.bytes)
            .map_err(|e| io_error("cannot write", path, e))?;
    }
    zip.finish().map_err(zip_error)?;
    Ok(fs::metadata(path)
        .map_err(|e| io_error("cannot read", path, e))?
        .len())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// FMI 3.0 section 2.5.1.1: platform tuples, not FMI 2.0's folder names.
    #[test]
    fn fmi3_platform_folders_follow_the_standard() {
        let fmi3: Vec<&str> = [
            "linux64",
            "win64",
            "aarch64-linux",
            "darwin64",
            "aarch64-darwin",
        ]
        .iter()
        .map(|folder| Standard::Fmi3.platform_folder(folder))
        .collect();
        assert_eq!(
            fmi3,
            [
                "x86_64-linux",
                "x86_64-windows",
                "aarch64-linux",
                "x86_64-darwin",
                "aarch64-darwin"
            ]
        );
        assert_eq!(Standard::Fmi2.platform_folder("win64"), "win64");
    }

    /// A library built after the last Rust edit stays current when only a model's
    /// checks.toml changes (cargo does not rebuild for it), and turns stale on an edit
    /// of a Rust source or an included page.
    #[test]
    fn a_library_is_stale_only_after_an_edit_the_compiler_reads() {
        let dir = std::env::temp_dir().join(format!("suspension-stale-{}", std::process::id()));
        let models = dir.join("src").join("models").join("some");
        fs::create_dir_all(&models).expect("temp dir");
        let (source, checks, library) = (
            models.join("mod.rs"),
            models.join("checks.toml"),
            dir.join("libmodel.so"),
        );
        let now = SystemTime::now();
        let touch = |path: &Path, seconds_ago: u64| {
            fs::write(path, "text").expect("write");
            let file = fs::File::options().write(true).open(path).expect("open");
            let time = now - std::time::Duration::from_secs(seconds_ago);
            file.set_modified(time).expect("set the time");
        };
        touch(&source, 300);
        touch(&library, 200);
        touch(&checks, 100);
        let sources = [dir.join("src")];
        let current = check_library(&library, &sources);
        touch(&models.join("documentation.md"), 0);
        let stale = check_library(&library, &sources);
        fs::remove_dir_all(&dir).expect("clean up");
        assert!(current.is_ok(), "{current:?}");
        assert!(stale.is_err());
    }
}
