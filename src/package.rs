//! Packaging: one `.fmu` archive per unit and FMI version, with its modelDescription, the
//! shared library (the same generic one for every unit and both versions: it exports the
//! `fmi2*` and the `fmi3*` functions) under each platform's folder of `binaries/`, the resource
//! file that tells the library what to simulate, and the documentation page.

use std::fs;
use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;
use zip::{CompressionMethod, DateTime, ZipWriter};

use crate::documentation::documentation;
use ridefmu_core::error::{Error, Result};
use ridefmu_runtime::fmu::{Definition, Edition, RESOURCE_FILE};
use ridefmu_runtime::{fmi2, fmi3};

/// The runtime crate's library name, which names its shared library on every platform.
pub const RUNTIME_LIBRARY: &str = "ridefmu_runtime";

/// One binary of an FMU: `binaries/<folder>/<identifier><suffix>` (see [`crate::platform`]).
pub struct Binary {
    pub folder: String,
    pub suffix: &'static str,
    pub bytes: Vec<u8>,
}

/// Writes `<out>/<Model>.fmu`, the `edition` of the unit with `binaries`, and returns its path.
/// The archive is written beside its final name and renamed into place, so a failure never
/// leaves a half-written FMU; entries carry a fixed date so that two builds of the same library
/// give the same archive.
pub fn package(definition: &Definition, edition: Edition, binaries: Vec<Binary>, out: &Path) -> Result<PathBuf> {
    let name = definition.name();
    let description = match edition {
        Edition::Fmi2 => fmi2::description::model_description(definition)?,
        Edition::Fmi3 => fmi3::description::model_description(definition)?,
    };
    let mut entries: Vec<(String, Vec<u8>, u32)> = vec![("modelDescription.xml".into(), description.into_bytes(), 0o644)];
    for b in binaries {
        entries.push((format!("binaries/{}/{name}{}", b.folder, b.suffix), b.bytes, 0o755));
    }
    entries.push((format!("resources/{RESOURCE_FILE}"), definition.table.resource.clone().into_bytes(), 0o644));
    entries.push(("documentation/index.html".into(), documentation(definition, edition).into_bytes(), 0o644));
    fs::create_dir_all(out).map_err(|e| Error::io(out, e))?;
    let target = out.join(format!("{name}.fmu"));
    let partial = out.join(format!(".{name}.fmu.partial"));
    let write = || -> Result<(), Box<dyn std::error::Error>> {
        let mut zip = ZipWriter::new(fs::File::create(&partial)?);
        for (path, bytes, mode) in &entries {
            let options = SimpleFileOptions::default()
                .compression_method(CompressionMethod::Deflated)
                .last_modified_time(DateTime::default())
                .unix_permissions(*mode);
            zip.start_file(path.as_str(), options)?;
            zip.write_all(bytes)?;
        }
        zip.finish()?;
        fs::rename(&partial, &target)?;
        Ok(())
    };
    write().map_err(|e| {
        let _ = fs::remove_file(&partial);
        Error::io(&target, e)
    })?;
    Ok(target)
}
