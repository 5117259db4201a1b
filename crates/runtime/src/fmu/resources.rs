//! An FMU's `resources/` folder, whatever the FMI version: the resource file that says what the
//! FMU simulates, checked against the GUID the importer instantiates with, on its bytes before
//! it is read as a model and on the whole FMU after.

use std::io::Read;
use std::path::Path;

use super::{Definition, RESOURCE_FILE, guid_fits_resource};
use ridefmu_core::model::file::MAX_FILE;

/// The definition in `folder`, which the importer named as `source` (for messages), if its GUID
/// is `token`, the value of the instantiation argument `token_name`.
pub fn definition(folder: &Path, source: &str, token_name: &str, token: &str) -> Result<Definition, String> {
    let path = folder.join(RESOURCE_FILE);
    let unreadable = |e: std::io::Error| format!("cannot read {} (from {source}): {e}", path.display());
    let mut bytes = Vec::new();
    // One byte past the limit tells a file at it from a longer one, without reading the rest.
    std::fs::File::open(&path).and_then(|f| f.take(MAX_FILE as u64 + 1).read_to_end(&mut bytes)).map_err(unreadable)?;
    if bytes.len() > MAX_FILE {
        return Err(format!(
            "{} is larger than {MAX_FILE} bytes, the most a resource file has: it is not one this FMU packaged",
            path.display()
        ));
    }
    if !guid_fits_resource(token, &bytes) {
        return Err(format!(
            "{token_name} {token} does not match {}: the file was altered, or it belongs to another FMU (its content is not the one this GUID was made for)",
            path.display()
        ));
    }
    let text = String::from_utf8(bytes).map_err(|e| format!("{} is not UTF-8 text: {e}", path.display()))?;
    let definition =
        Definition::from_resource(&path.display().to_string(), &text).map_err(|e| e.to_string())?.with_resources(folder.to_path_buf());
    if definition.table.guid != token {
        return Err(format!(
            "{token_name} {token} does not match {} in {} (GUID {}): the resource file was altered, or it belongs to another FMU",
            definition.name(),
            path.display(),
            definition.table.guid
        ));
    }
    Ok(definition)
}
