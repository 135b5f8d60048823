//! The `.ssp` archive of a system: SystemStructure.ssd at the root and each model's FMU
//! once under `resources/`, taken from the folder `pack` has just written them to.

use super::{io_error, write_zip, Entry, PackError};
use crate::description::ssd::{fmu_resource, system_structure};
use crate::systems::System;
use std::collections::BTreeSet;
use std::fs;
use std::path::{Path, PathBuf};
use zip::CompressionMethod;

/// Write `<out_dir>/<system>.ssp` from the FMUs in `fmu_dir`; returns its path and size.
pub fn write_ssp(
    system: &System,
    fmu_dir: &Path,
    out_dir: &Path,
) -> Result<(PathBuf, u64), PackError> {
    let ssd = system_structure(system).map_err(|e| PackError(e.to_string()))?;
    let resources: BTreeSet<(String, &str)> = system
        .components
        .iter()
        .map(|c| (fmu_resource(c), c.model.model_identifier))
        .collect();
    let mut fmus = Vec::new();
    for (resource, identifier) in resources {
        let source = fmu_dir.join(format!("{identifier}.fmu"));
        let bytes = fs::read(&source).map_err(|e| io_error("cannot read", &source, e))?;
        fmus.push((resource, bytes));
    }
    let path = out_dir.join(format!("{}.ssp", system.name));
    let mut entries = vec![Entry::deflated(
        "SystemStructure.ssd",
        ssd.as_bytes(),
        0o644,
    )];
    for (resource, bytes) in &fmus {
        // An FMU is a zip already: store it as it is.
        entries.push(Entry {
            name: resource,
            bytes,
            mode: 0o644,
            method: CompressionMethod::Stored,
        });
    }
    let size = write_zip(&path, &entries)?;
    Ok((path, size))
}
