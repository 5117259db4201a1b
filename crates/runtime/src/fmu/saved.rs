//! FMU states of any FMI layer: a complete copy of an instance (the unit's run, the layer's
//! calling-sequence state and the stop time), the states an instance made (their addresses are
//! the handles its importer holds), and their serialized form, sealed by [`super::state`].

use std::ffi::c_void;

pub use super::Edition;
use super::state::{self, Writer};
use super::{AnyUnit, Interface};
use ridefmu_core::error::{Error, Result};

/// The calling-sequence state of one FMI layer, as an FMU state records it.
pub trait Sequence: Copy {
    const EDITION: Edition;
    fn code(self) -> u8;
    /// The state with `code` if an FMU state of an `interface` instance may carry it back.
    fn from_code(code: u8, interface: Interface) -> Option<Self>;
}

pub struct Saved<S> {
    pub interface: Interface,
    pub state: S,
    pub stop_time: Option<f64>,
    pub unit: AnyUnit,
}

impl<S: Sequence> Saved<S> {
    /// The payload opens with one byte for edition and interface: FMI 2.0 wrote the interface
    /// alone (0, 1), FMI 3.0 adds 2, so neither edition mistakes the other's states for its own.
    pub fn serialize(&self) -> Vec<u8> {
        let mut w = Writer::default();
        w.u8(2 * S::EDITION as u8 + self.interface as u8);
        w.u8(self.state.code());
        w.u8(self.stop_time.is_some() as u8);
        w.f64(self.stop_time.unwrap_or(0.0));
        self.unit.save(&mut w);
        state::seal(&self.unit.table().guid, &w.bytes)
    }

    /// Reads a serialized state of the unit `like` runs, for an instance of `interface`.
    pub fn deserialize(bytes: &[u8], like: &AnyUnit, interface: Interface) -> Result<Saved<S>> {
        let table = like.table();
        let mut r = state::open(bytes, &table.guid, &table.name)?;
        let owner = r.u8()?;
        let edition = match owner / 2 {
            0 => Edition::Fmi2,
            1 => Edition::Fmi3,
            _ => return Err(Error::Invalid(format!("unknown interface {owner} in the serialized state"))),
        };
        if edition != S::EDITION {
            return Err(Error::Invalid(format!(
                "the state was saved by an {} instance, this one is {}",
                edition.name(),
                S::EDITION.name()
            )));
        }
        let saved_interface = if owner % 2 == 0 { Interface::ModelExchange } else { Interface::CoSimulation };
        if saved_interface != interface {
            return Err(Error::Invalid(format!("the state was saved by a {saved_interface:?} instance, this one is {interface:?}")));
        }
        let state = S::from_code(r.u8()?, interface)
            .ok_or_else(|| Error::Invalid("the serialized state holds a calling-sequence state this interface does not have".into()))?;
        let has_stop = r.u8()? != 0;
        let stop = r.f64()?;
        let unit = like.load(&mut r)?;
        r.finish()?;
        Ok(Saved { interface, state, stop_time: has_stop.then_some(stop), unit })
    }
}

/// The FMU states an instance made and has not freed; each is boxed so that its address, the
/// handle, stays put while the list grows.
pub struct Registry<S> {
    #[allow(clippy::vec_box)]
    kept: Vec<Box<Saved<S>>>,
}

impl<S> Default for Registry<S> {
    fn default() -> Registry<S> {
        Registry { kept: Vec::new() }
    }
}

impl<S> Registry<S> {
    fn index(&self, handle: *mut c_void) -> Result<usize> {
        if handle.is_null() {
            return Err("the FMU state is NULL".into());
        }
        self.kept
            .iter()
            .position(|s| std::ptr::eq(&**s, handle as *const Saved<S>))
            .ok_or_else(|| "the FMU state is not one this FMU made for this instance (or it was freed)".into())
    }

    /// A state this registry holds.
    pub fn get(&self, handle: *mut c_void) -> Result<&Saved<S>> {
        Ok(&self.kept[self.index(handle)?])
    }

    /// Puts `saved` into a new state, or over the one `slot` holds (the standard lets the
    /// importer pass a state to overwrite).
    pub fn store(&mut self, saved: Saved<S>, slot: &mut *mut c_void) -> Result<()> {
        if slot.is_null() {
            let boxed = Box::new(saved);
            *slot = &*boxed as *const Saved<S> as *mut c_void;
            self.kept.push(boxed);
        } else {
            let k = self.index(*slot)?;
            *self.kept[k] = saved;
        }
        Ok(())
    }

    /// Frees the state `slot` holds (NULL is a no-op) and sets the slot to NULL.
    pub fn free(&mut self, slot: &mut *mut c_void) -> Result<()> {
        if !slot.is_null() {
            let k = self.index(*slot)?;
            self.kept.swap_remove(k);
            *slot = std::ptr::null_mut();
        }
        Ok(())
    }
}
