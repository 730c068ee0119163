//! FMU state framing: an explicit, versioned byte format, so that bytes written by one process
//! restore in another (same binary and GUID) and anything else is refused before it can
//! change an instance. FMI 2.0 and FMI 3.0 share it; the mode code says which state machine
//! (and which state of it) the bytes come from, so an instance refuses the bytes of another
//! FMI version.
//!
//! Layout (all integers little-endian):
//! ```text
//! magic            8 bytes  b"SRFMUST\0"
//! format version   u32      FORMAT_VERSION
//! GUID length      u32, then the GUID bytes (UTF-8)
//! payload length   u64, then the payload:
//!     layer length u64, then the layer part (LayerState::encode: mode code u8, time f64,
//!                  start time f64, stop time and tolerance as flag u8 + f64)
//!     model length u64, then the model part (Model::save_state)
//! crc32            u32      of every byte before it
//! ```

pub const MAGIC: &[u8; 8] = b"SRFMUST\0";
pub const FORMAT_VERSION: u32 = 1;

/// What the layer itself must restore: the state-machine mode, time and experiment settings.
#[derive(Clone, Debug, PartialEq)]
pub struct LayerState {
    /// The mode of the state machine (`Mode::code` of the FMI version).
    pub mode: u8,
    pub time: f64,
    pub start_time: f64,
    pub stop_time: Option<f64>,
    pub tolerance: Option<f64>,
}

const LAYER_LEN: usize = 1 + 8 + 8 + 9 + 9;

fn put_option(out: &mut Vec<u8>, value: Option<f64>) {
    out.push(value.is_some() as u8);
    out.extend_from_slice(&value.unwrap_or(0.0).to_le_bytes());
}

impl LayerState {
    fn encode(&self, out: &mut Vec<u8>) {
        out.push(self.mode);
        out.extend_from_slice(&self.time.to_le_bytes());
        out.extend_from_slice(&self.start_time.to_le_bytes());
        put_option(out, self.stop_time);
        put_option(out, self.tolerance);
    }

    fn decode(bytes: &[u8]) -> Result<LayerState, String> {
        if bytes.len() != LAYER_LEN {
            return Err(format!(
                "layer part has {} bytes, expected {LAYER_LEN}",
                bytes.len()
            ));
        }
        let mut r = Reader::new(bytes);
        let mode = r.bytes(1)?[0];
        let time = r.f64()?;
        let start_time = r.f64()?;
        let stop_time = r.option_f64()?;
        let tolerance = r.option_f64()?;
        Ok(LayerState {
            mode,
            time,
            start_time,
            stop_time,
            tolerance,
        })
    }
}

/// Frame a state: see the module documentation for the layout.
pub fn encode(guid: &str, layer: &LayerState, model: &[u8]) -> Vec<u8> {
    let mut payload = Vec::with_capacity(16 + LAYER_LEN + model.len());
    payload.extend_from_slice(&(LAYER_LEN as u64).to_le_bytes());
    layer.encode(&mut payload);
    payload.extend_from_slice(&(model.len() as u64).to_le_bytes());
    payload.extend_from_slice(model);

    let mut out = Vec::with_capacity(8 + 4 + 4 + guid.len() + 8 + payload.len() + 4);
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(guid.len() as u32).to_le_bytes());
    out.extend_from_slice(guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&payload);
    let crc = crc32fast::hash(&out);
    out.extend_from_slice(&crc.to_le_bytes());
    out
}

/// Check a frame completely (magic, version, checksum, GUID, every length, no trailing
/// bytes) and return the layer state and the model's bytes. Changes nothing.
pub fn decode<'a>(guid: &str, bytes: &'a [u8]) -> Result<(LayerState, &'a [u8]), String> {
    if bytes.len() < MAGIC.len() + 4 + 4 + 8 + 4 {
        return Err(format!("FMU state too short ({} bytes)", bytes.len()));
    }
    if &bytes[..8] != MAGIC {
        return Err("not an FMU state of this library (wrong magic bytes)".into());
    }
    let (body, crc_bytes) = bytes.split_at(bytes.len() - 4);
    let mut r = Reader::new(body);
    r.bytes(8)?;
    let version = r.u32()?;
    if version != FORMAT_VERSION {
        return Err(format!(
            "FMU state format version {version}, this binary reads version {FORMAT_VERSION}"
        ));
    }
    let stored_crc = u32::from_le_bytes(crc_bytes.try_into().expect("4 bytes"));
    if crc32fast::hash(body) != stored_crc {
        return Err("FMU state checksum mismatch (corrupted or truncated bytes)".into());
    }
    let guid_len = r.u32()? as usize;
    let stored_guid = r.bytes(guid_len)?;
    if stored_guid != guid.as_bytes() {
        return Err(format!(
            "FMU state belongs to GUID {}, this instance is {guid}",
            String::from_utf8_lossy(stored_guid)
        ));
    }
    let payload_len = r.len_u64()?;
    let payload = r.bytes(payload_len)?;
    if !r.rest().is_empty() {
        return Err(format!(
            "{} trailing bytes after the FMU state",
            r.rest().len()
        ));
    }
    let mut p = Reader::new(payload);
    let layer_len = p.len_u64()?;
    let layer = LayerState::decode(p.bytes(layer_len)?)?;
    let model_len = p.len_u64()?;
    let model = p.bytes(model_len)?;
    if !p.rest().is_empty() {
        return Err(format!("{} trailing bytes in the payload", p.rest().len()));
    }
    Ok((layer, model))
}

struct Reader<'a> {
    bytes: &'a [u8],
}

impl<'a> Reader<'a> {
    fn new(bytes: &'a [u8]) -> Self {
        Reader { bytes }
    }
    fn bytes(&mut self, n: usize) -> Result<&'a [u8], String> {
        if n > self.bytes.len() {
            return Err(format!(
                "FMU state truncated (needs {n} more bytes, has {})",
                self.bytes.len()
            ));
        }
        let (head, tail) = self.bytes.split_at(n);
        self.bytes = tail;
        Ok(head)
    }
    fn rest(&self) -> &'a [u8] {
        self.bytes
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(self.bytes(4)?.try_into().expect("4")))
    }
    fn len_u64(&mut self) -> Result<usize, String> {
        let n = u64::from_le_bytes(self.bytes(8)?.try_into().expect("8"));
        usize::try_from(n).map_err(|_| format!("length {n} does not fit in memory"))
    }
    fn f64(&mut self) -> Result<f64, String> {
        Ok(f64::from_le_bytes(self.bytes(8)?.try_into().expect("8")))
    }
    fn option_f64(&mut self) -> Result<Option<f64>, String> {
        let flag = self.bytes(1)?[0];
        let value = self.f64()?;
        match flag {
            0 => Ok(None),
            1 => Ok(Some(value)),
            _ => Err(format!("bad option flag {flag}")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> (LayerState, Vec<u8>) {
        let layer = LayerState {
            mode: 2,
            time: 1.25,
            start_time: 0.5,
            stop_time: Some(10.0),
            tolerance: None,
        };
        (layer, vec![1, 2, 3, 4, 5])
    }

    #[test]
    fn round_trip() {
        let (layer, model) = sample();
        let bytes = encode("{g}", &layer, &model);
        let (l, m) = decode("{g}", &bytes).unwrap();
        assert_eq!(l, layer);
        assert_eq!(m, &model[..]);
    }

    #[test]
    fn every_truncation_and_every_bit_flip_is_refused() {
        let (layer, model) = sample();
        let bytes = encode("{g}", &layer, &model);
        for n in 0..bytes.len() {
            assert!(decode("{g}", &bytes[..n]).is_err(), "truncated to {n}");
        }
        for i in 0..bytes.len() {
            for bit in 0..8 {
                let mut b = bytes.clone();
                b[i] ^= 1 << bit;
                assert!(decode("{g}", &b).is_err(), "flip byte {i} bit {bit}");
            }
        }
    }

    #[test]
    fn foreign_guid_version_and_trailing_bytes_are_refused() {
        let (layer, model) = sample();
        let bytes = encode("{g}", &layer, &model);
        assert!(decode("{h}", &bytes).unwrap_err().contains("GUID"));
        let mut longer = bytes.clone();
        longer.push(0);
        assert!(decode("{g}", &longer).is_err());

        // A well-formed frame of another version (with a valid checksum) is still refused.
        let mut v2 = bytes[..bytes.len() - 4].to_vec();
        v2[8..12].copy_from_slice(&2u32.to_le_bytes());
        let crc = crc32fast::hash(&v2);
        v2.extend_from_slice(&crc.to_le_bytes());
        assert!(decode("{g}", &v2).unwrap_err().contains("version 2"));
    }
}
