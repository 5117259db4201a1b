//! FMU states: a complete copy of an instance (state vector, time, inputs and their slopes,
//! every parameter and start value, the calling-sequence state and the stop time), and its
//! serialized form:
//!
//! ```text
//! "RIDEFMUS" | version u32 | GUID length u32 | GUID | payload length u64 | payload | CRC-32
//! ```
//!
//! all little-endian. Anything that is not such a blob for this very model — truncated,
//! corrupted, foreign or random bytes — is refused with a reason, never half restored.

use super::instance::{Interface, State};
use crate::simulator::{Simulator, Snapshot};
use crate::spec::Spec;

const MAGIC: &[u8; 8] = b"RIDEFMUS";
const VERSION: u32 = 1;
/// Tag of a live `SavedState` in memory, to refuse pointers that are not ours.
const LIVE: u64 = 0x7361_7665_6473_7461; // "savedsta"

pub struct SavedState {
    tag: u64,
    pub spec: &'static Spec,
    pub interface: Interface,
    pub state: State,
    pub stop_time: Option<f64>,
    pub sim: Simulator,
}

impl SavedState {
    pub fn new(interface: Interface, state: State, stop_time: Option<f64>, sim: Simulator) -> SavedState {
        SavedState { tag: LIVE, spec: sim.spec(), interface, state, stop_time, sim }
    }

    /// The saved state behind an `fmi2FMUstate`, if it is one of ours.
    ///
    /// # Safety
    /// `p` must be NULL or a pointer that `fmi2GetFMUstate` or `fmi2DeSerializeFMUstate`
    /// returned and that has not been freed (freed ones are detected on a best-effort basis).
    pub unsafe fn from_handle<'a>(p: *mut std::ffi::c_void) -> Result<&'a mut SavedState, String> {
        let saved = unsafe { (p as *mut SavedState).as_mut() }.ok_or("the FMU state is NULL")?;
        if saved.tag != LIVE {
            return Err("the FMU state is not one this FMU made (or it was freed)".into());
        }
        Ok(saved)
    }

    /// # Safety
    /// As for [`SavedState::from_handle`]; the state must not be used afterwards.
    pub unsafe fn free(p: *mut std::ffi::c_void) -> Result<(), String> {
        let saved = unsafe { SavedState::from_handle(p)? };
        saved.tag = 0;
        drop(unsafe { Box::from_raw(saved as *mut SavedState) });
        Ok(())
    }

    pub fn serialize(&self) -> Vec<u8> {
        let mut payload = Vec::new();
        payload.push(self.interface as u8);
        payload.push(self.state as u8);
        payload.push(self.stop_time.is_some() as u8);
        payload.extend(self.stop_time.unwrap_or(0.0).to_le_bytes());
        let s = self.sim.snapshot();
        for values in [&s.parameters, &s.start, &s.state, &s.inputs, &s.input_slopes] {
            payload.extend((values.len() as u32).to_le_bytes());
            values.iter().for_each(|v| payload.extend(v.to_le_bytes()));
        }
        payload.extend(s.time.to_le_bytes());

        let guid = self.spec.guid.as_bytes();
        let mut bytes = Vec::with_capacity(8 + 4 + 4 + guid.len() + 8 + payload.len() + 4);
        bytes.extend(MAGIC);
        bytes.extend(VERSION.to_le_bytes());
        bytes.extend((guid.len() as u32).to_le_bytes());
        bytes.extend(guid);
        bytes.extend((payload.len() as u64).to_le_bytes());
        bytes.extend(&payload);
        bytes.extend(crc32fast::hash(&bytes).to_le_bytes());
        bytes
    }

    /// Reads a serialized state of `spec` for an instance of `interface`.
    pub fn deserialize(bytes: &[u8], spec: &'static Spec, interface: Interface) -> Result<SavedState, String> {
        let mut r = Reader { bytes, at: 0 };
        if r.take(8)? != MAGIC {
            return Err("not a serialized FMU state of this FMU (wrong magic tag)".into());
        }
        let version = r.u32()?;
        if version != VERSION {
            return Err(format!("serialized state format version {version} is not supported (this FMU reads version {VERSION})"));
        }
        let guid_len = r.u32()? as usize;
        let guid = r.take(guid_len)?;
        if guid != spec.guid.as_bytes() {
            let other = std::str::from_utf8(guid).ok().and_then(Spec::by_guid).map_or(String::new(), |s| format!(" ({})", s.def.name));
            return Err(format!(
                "the state belongs to another model: GUID {}{other}, this is {} {}",
                String::from_utf8_lossy(guid),
                spec.def.name,
                spec.guid
            ));
        }
        let payload_len = r.u64()?;
        let expected = (r.at as u64).checked_add(payload_len).and_then(|n| n.checked_add(4));
        if expected != Some(bytes.len() as u64) {
            return Err(format!("the serialized state is {} bytes, its header announces {} (truncated or padded)", bytes.len(), expected.map_or("more".into(), |e| e.to_string())));
        }
        let body_end = bytes.len() - 4;
        let checksum = u32::from_le_bytes(bytes[body_end..].try_into().expect("4 bytes"));
        if crc32fast::hash(&bytes[..body_end]) != checksum {
            return Err("the serialized state is corrupted (checksum mismatch)".into());
        }
        let saved_interface = match r.u8()? {
            0 => Interface::ModelExchange,
            1 => Interface::CoSimulation,
            k => return Err(format!("unknown interface {k} in the serialized state")),
        };
        if saved_interface != interface {
            return Err(format!("the state was saved by a {saved_interface:?} instance, this one is {interface:?}"));
        }
        let state = State::from_u8(r.u8()?, interface).ok_or("the serialized state holds a calling-sequence state this interface does not have")?;
        let has_stop = r.u8()? != 0;
        let stop = r.f64()?;
        let mut vector = || -> Result<Vec<f64>, String> {
            let len = r.u32()? as usize;
            (0..len).map(|_| r.f64()).collect()
        };
        let snapshot = Snapshot {
            parameters: vector()?,
            start: vector()?,
            state: vector()?,
            inputs: vector()?,
            input_slopes: vector()?,
            time: r.f64()?,
        };
        if r.at != body_end {
            return Err("the serialized state has trailing bytes".into());
        }
        let sim = Simulator::restore(spec, &snapshot)?;
        Ok(SavedState::new(interface, state, has_stop.then_some(stop), sim))
    }
}

/// Bounds-checked little-endian reads.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self.at.checked_add(n).filter(|&e| e <= self.bytes.len()).ok_or_else(|| {
            format!("the serialized state is truncated: {} bytes, more than {} needed", self.bytes.len(), self.at)
        })?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.take(1)?[0])
    }

    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.take(4)?.try_into().expect("4 bytes")))
    }

    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }

    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")))
    }
}
