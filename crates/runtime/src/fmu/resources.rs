//! An FMU's `resources/` folder, whatever the FMI version: the resource file that says what the
//! FMU simulates, read and checked against the GUID the importer instantiates with.

use std::path::Path;

use super::{Definition, RESOURCE_FILE};

/// The definition in `folder`, which the importer named as `source` (for messages), if its GUID
/// is `token`, the value of the instantiation argument `token_name`.
pub fn definition(folder: &Path, source: &str, token_name: &str, token: &str) -> Result<Definition, String> {
    let path = folder.join(RESOURCE_FILE);
    let text = std::fs::read_to_string(&path).map_err(|e| format!("cannot read {} (from {source}): {e}", path.display()))?;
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
