//! The serialized form of an FMU state, whatever the FMI version:
//!
//! ```text
//! "RIDEFMUS" | version u32 | GUID length u32 | GUID | payload length u64 | payload | CRC-32
//! ```
//!
//! all little-endian. Anything that is not such a blob for this very FMU — truncated,
//! corrupted, foreign or random bytes — is refused with a reason, never half restored.

use ridefmu_core::error::{Error, Result};

const MAGIC: &[u8; 8] = b"RIDEFMUS";
const VERSION: u32 = 1;

/// Wraps a payload for the FMU with `guid`.
pub fn seal(guid: &str, payload: &[u8]) -> Vec<u8> {
    let guid = guid.as_bytes();
    let mut bytes = Vec::with_capacity(8 + 4 + 4 + guid.len() + 8 + payload.len() + 4);
    bytes.extend(MAGIC);
    bytes.extend(VERSION.to_le_bytes());
    bytes.extend((guid.len() as u32).to_le_bytes());
    bytes.extend(guid);
    bytes.extend((payload.len() as u64).to_le_bytes());
    bytes.extend(payload);
    bytes.extend(crc32fast::hash(&bytes).to_le_bytes());
    bytes
}

/// The payload of a sealed blob, if it is one for `guid` (`name` names that FMU in messages).
pub fn open<'a>(bytes: &'a [u8], guid: &str, name: &str) -> Result<Reader<'a>> {
    let invalid = |m: String| Error::Invalid(m);
    let mut r = Reader { bytes, at: 0 };
    if r.take(8)? != MAGIC {
        return Err(invalid("not a serialized FMU state of this FMU (wrong magic tag)".into()));
    }
    let version = r.u32()?;
    if version != VERSION {
        return Err(invalid(format!("serialized state format version {version} is not supported (this FMU reads version {VERSION})")));
    }
    let guid_len = r.u32()? as usize;
    let saved_guid = r.take(guid_len)?;
    if saved_guid != guid.as_bytes() {
        return Err(invalid(format!(
            "the state belongs to another model: GUID {}, this is {name} {guid}",
            String::from_utf8_lossy(saved_guid)
        )));
    }
    let payload_len = r.u64()?;
    let expected = (r.at as u64).checked_add(payload_len).and_then(|n| n.checked_add(4));
    if expected != Some(bytes.len() as u64) {
        return Err(invalid(format!(
            "the serialized state is {} bytes, its header announces {} (truncated or padded)",
            bytes.len(),
            expected.map_or("more".into(), |e| e.to_string())
        )));
    }
    let body_end = bytes.len() - 4;
    let checksum = u32::from_le_bytes(bytes[body_end..].try_into().expect("4 bytes"));
    if crc32fast::hash(&bytes[..body_end]) != checksum {
        return Err(invalid("the serialized state is corrupted (checksum mismatch)".into()));
    }
    Ok(Reader { bytes: &bytes[..body_end], at: r.at })
}

/// Little-endian writes of a payload.
#[derive(Default)]
pub struct Writer {
    pub bytes: Vec<u8>,
}

impl Writer {
    pub fn u8(&mut self, v: u8) {
        self.bytes.push(v);
    }

    pub fn u32(&mut self, v: u32) {
        self.bytes.extend(v.to_le_bytes());
    }

    pub fn f64(&mut self, v: f64) {
        self.bytes.extend(v.to_le_bytes());
    }

    pub fn i32(&mut self, v: i32) {
        self.bytes.extend(v.to_le_bytes());
    }

    pub fn f64s(&mut self, values: &[f64]) {
        self.u32(values.len() as u32);
        values.iter().for_each(|v| self.f64(*v));
    }

    pub fn text(&mut self, s: &str) {
        self.u32(s.len() as u32);
        self.bytes.extend(s.as_bytes());
    }
}

/// Bounds-checked little-endian reads.
pub struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8]> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or_else(|| {
            Error::Invalid(format!("the serialized state is truncated: {} bytes, more than {} needed", self.bytes.len(), self.at))
        })?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    pub fn u8(&mut self) -> Result<u8> {
        Ok(self.take(1)?[0])
    }

    pub fn u32(&mut self) -> Result<u32> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn u64(&mut self) -> Result<u64> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    pub fn f64(&mut self) -> Result<f64> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    pub fn i32(&mut self) -> Result<i32> {
        Ok(i32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    pub fn f64s(&mut self) -> Result<Vec<f64>> {
        let len = self.u32()? as usize;
        if len > self.bytes.len() / 8 {
            return Err(Error::Invalid(format!("the serialized state announces {len} values, more than it holds")));
        }
        (0..len).map(|_| self.f64()).collect()
    }

    pub fn text(&mut self) -> Result<String> {
        let len = self.u32()? as usize;
        String::from_utf8(self.take(len)?.to_vec())
            .map_err(|_| Error::Invalid("the serialized state holds a text that is not UTF-8".into()))
    }

    /// Fails unless everything was read.
    pub fn finish(&self) -> Result<()> {
        if self.at == self.bytes.len() { Ok(()) } else { Err(Error::Invalid("the serialized state has trailing bytes".into())) }
    }
}
