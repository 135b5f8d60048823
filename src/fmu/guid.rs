//! The GUID (FMI 2.0) and instantiation token (FMI 3.0) of a model: a hash of every
//! attribute of its interface, computed by the compiler, so that the library knows its
//! own token without rendering its description. Owns the canonical byte stream of a
//! [`ModelSpec`] and the hash over it.
//!
//! The hash is 128-bit FNV-1a (collisions only need to be unlikely between versions of
//! one interface, not hard to forge); the GUID is written as an RFC 9562 version 8
//! (custom) UUID in braces.

#![forbid(unsafe_code)]

use super::units::ALL;
use super::variable::{Initial, Role, Statistic};
use super::{ModelSpec, Variable};

/// Length of a GUID in braces: `{` 36 characters `}`.
pub const GUID_LENGTH: usize = 38;

const OFFSET: u128 = 0x6c62_272e_07bb_0142_62b8_2175_6295_c58d;
const PRIME: u128 = 0x0000_0000_0100_0000_0000_0000_0000_013b;

/// The hash state: FNV-1a over a stream of tagged, length-prefixed fields.
struct Fnv(u128);

impl Fnv {
    const fn byte(self, b: u8) -> Self {
        Fnv((self.0 ^ b as u128).wrapping_mul(PRIME))
    }

    const fn word(mut self, w: u64) -> Self {
        let bytes = w.to_le_bytes();
        let mut i = 0;
        while i < 8 {
            self = self.byte(bytes[i]);
            i += 1;
        }
        self
    }

    const fn text(mut self, s: &str) -> Self {
        let bytes = s.as_bytes();
        self = self.word(bytes.len() as u64);
        let mut i = 0;
        while i < bytes.len() {
            self = self.byte(bytes[i]);
            i += 1;
        }
        self
    }

    /// An optional field: a presence byte, then the field.
    const fn optional_text(self, s: Option<&str>) -> Self {
        match s {
            Some(s) => self.byte(1).text(s),
            None => self.byte(0),
        }
    }

    const fn optional_word(self, w: Option<u64>) -> Self {
        match w {
            Some(w) => self.byte(1).word(w),
            None => self.byte(0),
        }
    }

    const fn variable(mut self, v: &Variable) -> Self {
        self = self
            .text(v.name)
            .byte(v.var_type as u8)
            .byte(v.causality as u8)
            .byte(v.variability as u8);
        self = match v.initial {
            Some(Initial::Exact) => self.byte(1),
            Some(Initial::Approx) => self.byte(2),
            Some(Initial::Calculated) => self.byte(3),
            None => self.byte(0),
        };
        self = match v.start {
            Some(start) => self.byte(1).word(start.to_bits()),
            None => self.byte(0),
        };
        self = self.optional_text(v.unit).text(v.description);
        self = self.word(v.depends_on_inputs.len() as u64);
        let mut i = 0;
        while i < v.depends_on_inputs.len() {
            self = self.word(v.depends_on_inputs[i] as u64);
            i += 1;
        }
        self = match v.derivative_of {
            Some(state) => self.optional_word(Some(state as u64)),
            None => self.optional_word(None),
        };
        match v.role {
            Role::Plain => self.byte(0),
            Role::Statistic(Statistic::Rms, of) => self.byte(1).word(of as u64),
            Role::Statistic(Statistic::Max, of) => self.byte(2).word(of as u64),
            Role::Switch(capability) => self.byte(3).text(capability.label()),
            // The wiring of a corner is inside the plant: an importer sees the same
            // interface as for a plain row, so the GUID hashes it as one.
            Role::Corner(..) | Role::CornerParameter(..) | Role::Modal(..) => self.byte(0),
        }
    }
}

/// The GUID of `spec` as ASCII bytes, `{xxxxxxxx-xxxx-8xxx-yxxx-xxxxxxxxxxxx}`.
pub const fn interface_guid(spec: &ModelSpec) -> [u8; GUID_LENGTH] {
    let mut h = Fnv(OFFSET)
        .text(spec.model_name)
        .text(spec.model_identifier)
        .text(spec.description)
        .byte(spec.model_exchange as u8)
        .word(spec.default_experiment.start_time.to_bits())
        .word(spec.default_experiment.stop_time.to_bits())
        .word(spec.default_experiment.step_size.to_bits())
        .word(spec.variables.len() as u64);
    let mut i = 0;
    while i < spec.variables.len() {
        h = h.variable(&spec.variables[i]);
        i += 1;
    }
    // Every unit's definition (the model lists those its variables name).
    h = h.word(ALL.len() as u64);
    let mut i = 0;
    while i < ALL.len() {
        let u = &ALL[i];
        h = h
            .text(u.name)
            .word(u.kg as u64)
            .word(u.m as u64)
            .word(u.s as u64)
            .word(u.rad as u64);
        i += 1;
    }
    let mut bytes = h.0.to_be_bytes();
    bytes[6] = (bytes[6] & 0x0f) | 0x80; // version 8: custom
    bytes[8] = (bytes[8] & 0x3f) | 0x80; // RFC 9562 variant
    let hex = b"0123456789abcdef";
    let mut out = [0u8; GUID_LENGTH];
    out[0] = b'{';
    out[GUID_LENGTH - 1] = b'}';
    let mut at = 1;
    let mut i = 0;
    while i < 16 {
        if i == 4 || i == 6 || i == 8 || i == 10 {
            out[at] = b'-';
            at += 1;
        }
        out[at] = hex[(bytes[i] >> 4) as usize];
        out[at + 1] = hex[(bytes[i] & 0x0f) as usize];
        at += 2;
        i += 1;
    }
    out
}

/// The GUID bytes as text (they are ASCII by construction).
pub fn as_text(guid: &[u8; GUID_LENGTH]) -> &str {
    std::str::from_utf8(guid).unwrap_or("")
}
