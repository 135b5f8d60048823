//! FMU state snapshots (fmi2GetFMUstate / fmi2SetFMUstate) and their serialised form:
//! a versioned little-endian byte format, never a raw memory copy.
//!
//! ```text
//! offset  size  field
//! 0       8     magic "SFMUSTAT"
//! 8       4     format version (u32)
//! 12      8     total length in bytes, checksum included (u64)
//! 20      4     GUID length G (u32), then G bytes of GUID (UTF-8)
//! ..      1     instance state (0 instantiated, 1 initialization mode, 2 step
//!               complete, 3 step failed, 4 terminated, 5 error)
//! ..      8     time (f64)
//! ..      1+8   stop time defined (u8), stop time (f64)
//! ..      1     outputs current (u8)
//! ..      4+8n  values: count (u32), then f64 each (value-reference order)
//! ..      4+8n  input derivatives: count, f64 each
//! ..      4+8n  model state: count, f64 each
//! end-4   4     CRC-32 (IEEE) of every byte before it
//! ```

use super::state::InstanceState;

pub const MAGIC: [u8; 8] = *b"SFMUSTAT";
pub const FORMAT_VERSION: u32 = 1;

/// Everything needed to continue an instance bit-exactly.
#[derive(Debug, Clone, PartialEq)]
pub struct Snapshot {
    pub guid: String,
    pub state: InstanceState,
    pub time: f64,
    pub stop_time: Option<f64>,
    pub outputs_current: bool,
    pub values: Vec<f64>,
    pub input_slopes: Vec<f64>,
    pub model_state: Vec<f64>,
}

fn state_code(state: InstanceState) -> u8 {
    match state {
        InstanceState::Instantiated => 0,
        InstanceState::InitializationMode => 1,
        InstanceState::StepComplete => 2,
        InstanceState::StepFailed => 3,
        InstanceState::Terminated => 4,
        InstanceState::Error | InstanceState::Fatal => 5,
        InstanceState::EventMode => 6,
        InstanceState::ContinuousTimeMode => 7,
    }
}

fn state_from_code(code: u8) -> Option<InstanceState> {
    Some(match code {
        0 => InstanceState::Instantiated,
        1 => InstanceState::InitializationMode,
        2 => InstanceState::StepComplete,
        3 => InstanceState::StepFailed,
        4 => InstanceState::Terminated,
        5 => InstanceState::Error,
        6 => InstanceState::EventMode,
        7 => InstanceState::ContinuousTimeMode,
        _ => return None,
    })
}

fn put_numbers(out: &mut Vec<u8>, numbers: &[f64]) {
    out.extend_from_slice(&(numbers.len() as u32).to_le_bytes());
    for v in numbers {
        out.extend_from_slice(&v.to_le_bytes());
    }
}

impl Snapshot {
    /// The serialised bytes.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.serialized_size());
        out.extend_from_slice(&MAGIC);
        out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
        out.extend_from_slice(&(self.serialized_size() as u64).to_le_bytes());
        out.extend_from_slice(&(self.guid.len() as u32).to_le_bytes());
        out.extend_from_slice(self.guid.as_bytes());
        out.push(state_code(self.state));
        out.extend_from_slice(&self.time.to_le_bytes());
        out.push(u8::from(self.stop_time.is_some()));
        out.extend_from_slice(&self.stop_time.unwrap_or(0.0).to_le_bytes());
        out.push(u8::from(self.outputs_current));
        put_numbers(&mut out, &self.values);
        put_numbers(&mut out, &self.input_slopes);
        put_numbers(&mut out, &self.model_state);
        let checksum = crc32fast::hash(&out);
        out.extend_from_slice(&checksum.to_le_bytes());
        out
    }

    pub fn serialized_size(&self) -> usize {
        let numbers = self.values.len() + self.input_slopes.len() + self.model_state.len();
        8 + 4 + 8 + 4 + self.guid.len() + 1 + 8 + 1 + 8 + 1 + 3 * 4 + 8 * numbers + 4
    }

    /// Parse and check serialised bytes for the model with this GUID.
    pub fn from_bytes(bytes: &[u8], expected_guid: &str) -> Result<Snapshot, String> {
        const HEADER: usize = 8 + 4 + 8;
        if bytes.len() < HEADER + 4 {
            return Err(format!(
                "the serialized state is truncated ({} bytes)",
                bytes.len()
            ));
        }
        let mut reader = Reader { bytes, at: 0 };
        if reader.take(8)? != MAGIC {
            return Err(
                "the bytes are not a serialized FMU state of this library (bad magic number)"
                    .into(),
            );
        }
        let version = reader.u32()?;
        if version != FORMAT_VERSION {
            return Err(format!(
                "the serialized state has format version {version}; this FMU reads version {FORMAT_VERSION}"
            ));
        }
        let length = reader.u64()?;
        if length != bytes.len() as u64 {
            return Err(format!(
                "the serialized state is {} bytes but says it is {length} (truncated or padded)",
                bytes.len()
            ));
        }
        let (body, tail) = bytes.split_at(bytes.len() - 4);
        let stored = u32::from_le_bytes([tail[0], tail[1], tail[2], tail[3]]);
        if crc32fast::hash(body) != stored {
            return Err("the serialized state is corrupted (checksum mismatch)".into());
        }
        reader.bytes = body;
        let guid_length = reader.u32()? as usize;
        let guid = String::from_utf8(reader.take(guid_length)?.to_vec())
            .map_err(|_| "the serialized state's GUID is not UTF-8".to_string())?;
        if guid != expected_guid {
            return Err(format!(
                "the serialized state belongs to the model with GUID {guid}, not {expected_guid}"
            ));
        }
        let state = state_from_code(reader.u8()?)
            .ok_or_else(|| "the serialized state has an unknown instance state".to_string())?;
        let time = reader.f64()?;
        let stop_defined = reader.flag("stop time defined")?;
        let stop = reader.f64()?;
        let outputs_current = reader.flag("outputs current")?;
        let values = reader.numbers()?;
        let input_slopes = reader.numbers()?;
        let model_state = reader.numbers()?;
        if reader.at != body.len() {
            return Err("the serialized state has trailing bytes".into());
        }
        Ok(Snapshot {
            guid,
            state,
            time,
            stop_time: stop_defined.then_some(stop),
            outputs_current,
            values,
            input_slopes,
            model_state,
        })
    }
}

/// Bounds-checked little-endian reading.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&end| end <= self.bytes.len())
            .ok_or_else(|| "the serialized state is truncated".to_string())?;
        let slice = &self.bytes[self.at..end];
        self.at = end;
        Ok(slice)
    }

    fn array<const N: usize>(&mut self) -> Result<[u8; N], String> {
        let mut out = [0u8; N];
        out.copy_from_slice(self.take(N)?);
        Ok(out)
    }

    fn u8(&mut self) -> Result<u8, String> {
        Ok(self.array::<1>()?[0])
    }

    /// A byte that must be 0 or 1.
    fn flag(&mut self, field: &str) -> Result<bool, String> {
        match self.u8()? {
            0 => Ok(false),
            1 => Ok(true),
            other => Err(format!(
                "the serialized state's flag \"{field}\" is {other}, not 0 or 1"
            )),
        }
    }

    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.array()?))
    }

    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(self.array()?))
    }

    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.array()?))
    }

    fn numbers(&mut self) -> Result<Vec<f64>, String> {
        let n = self.u32()? as usize;
        if n > self.bytes.len() / 8 {
            return Err("the serialized state is truncated".into());
        }
        (0..n).map(|_| self.f64()).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> Snapshot {
        Snapshot {
            guid: "{guid}".into(),
            state: InstanceState::StepComplete,
            time: 1.25,
            stop_time: Some(5.0),
            outputs_current: true,
            values: vec![1.0, -2.5, f64::MIN_POSITIVE],
            input_slopes: vec![0.0, 0.1, 0.0],
            model_state: vec![1.0, 0.5, 0.25],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let s = sample();
        let bytes = s.to_bytes();
        assert_eq!(bytes.len(), s.serialized_size());
        assert_eq!(Snapshot::from_bytes(&bytes, "{guid}"), Ok(s));
    }

    #[test]
    fn damaged_blobs_are_refused_with_reasons() {
        let bytes = sample().to_bytes();
        let refuse = |b: &[u8], guid: &str, why: &str| {
            let err = Snapshot::from_bytes(b, guid).expect_err("must be refused");
            assert!(err.contains(why), "{err}");
        };
        refuse(&bytes[..bytes.len() - 9], "{guid}", "truncated");
        refuse(&bytes[..10], "{guid}", "truncated");
        let mut flipped = bytes.clone();
        flipped[40] ^= 0x10;
        refuse(&flipped, "{guid}", "checksum");
        let mut future = bytes.clone();
        future[8] = 2;
        refuse(&future, "{guid}", "format version 2");
        let mut foreign = bytes.clone();
        foreign[0] = b'X';
        refuse(&foreign, "{guid}", "magic");
        refuse(&bytes, "{other}", "belongs to the model with GUID {guid}");
        for cut in 0..bytes.len() {
            assert!(Snapshot::from_bytes(&bytes[..cut], "{guid}").is_err());
        }
    }
}
