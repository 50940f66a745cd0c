//! Minimal reader and writer of NumPy `.npy` files (format version 1.0, C order), enough for
//! the dataset shards: `uint8` and little-endian `float32` arrays of any rank.
//!
//! `numpy.load(path)` reads every file written here; nothing else is needed on the Python side.

use std::fs::File;
use std::io::{BufReader, BufWriter, Read, Write};
use std::path::Path;

use super::error::DatasetError;

const MAGIC: &[u8] = b"\x93NUMPY";

/// Element types the dataset stores.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum DType {
    /// Unsigned bytes (`|u1`): RGB and mask images.
    Uint8,
    /// Little-endian 32-bit floats (`<f4`): depth images and actions.
    Float32,
}

impl DType {
    /// The NumPy `descr` string.
    pub fn descr(self) -> &'static str {
        match self {
            DType::Uint8 => "|u1",
            DType::Float32 => "<f4",
        }
    }

    /// Bytes per element.
    pub fn size(self) -> usize {
        match self {
            DType::Uint8 => 1,
            DType::Float32 => 4,
        }
    }

    fn from_descr(descr: &str) -> Option<Self> {
        match descr {
            "|u1" | "<u1" | "u1" => Some(DType::Uint8),
            "<f4" => Some(DType::Float32),
            _ => None,
        }
    }
}

/// A dense array read from a `.npy` file: raw little-endian bytes plus dtype and shape.
#[derive(Debug, Clone, PartialEq)]
pub struct NpyArray {
    /// Element type.
    pub dtype: DType,
    /// Shape, outermost axis first.
    pub shape: Vec<usize>,
    /// Element bytes in C order.
    pub data: Vec<u8>,
}

impl NpyArray {
    /// The elements as `u8` (only for [`DType::Uint8`]).
    pub fn as_u8(&self) -> Option<&[u8]> {
        (self.dtype == DType::Uint8).then_some(&self.data[..])
    }

    /// The elements decoded as `f32` (only for [`DType::Float32`]).
    pub fn to_f32(&self) -> Option<Vec<f32>> {
        (self.dtype == DType::Float32).then(|| {
            self.data
                .chunks_exact(4)
                .map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]]))
                .collect()
        })
    }
}

fn header(dtype: DType, shape: &[usize]) -> Vec<u8> {
    let dims = match shape {
        [one] => format!("({one},)"),
        _ => format!(
            "({})",
            shape
                .iter()
                .map(|d| d.to_string())
                .collect::<Vec<_>>()
                .join(", ")
        ),
    };
    let mut dict = format!(
        "{{'descr': '{}', 'fortran_order': False, 'shape': {dims}, }}",
        dtype.descr()
    );
    // Magic (6) + version (2) + length (2) + dict + '\n' is padded to a multiple of 64.
    let unpadded = MAGIC.len() + 4 + dict.len() + 1;
    dict.push_str(&" ".repeat((64 - unpadded % 64) % 64));
    dict.push('\n');
    let mut out = Vec::with_capacity(MAGIC.len() + 4 + dict.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&[1, 0]);
    out.extend_from_slice(&(dict.len() as u16).to_le_bytes());
    out.extend_from_slice(dict.as_bytes());
    out
}

/// Writes `u8` elements of the given shape to `path`.
pub fn write_u8(path: &Path, shape: &[usize], data: &[u8]) -> Result<(), DatasetError> {
    write_raw(path, DType::Uint8, shape, data)
}

/// Writes `f32` elements of the given shape to `path` (little endian).
pub fn write_f32(path: &Path, shape: &[usize], data: &[f32]) -> Result<(), DatasetError> {
    let bytes: Vec<u8> = data.iter().flat_map(|v| v.to_le_bytes()).collect();
    write_raw(path, DType::Float32, shape, &bytes)
}

fn write_raw(path: &Path, dtype: DType, shape: &[usize], data: &[u8]) -> Result<(), DatasetError> {
    let expected = shape.iter().product::<usize>() * dtype.size();
    if expected != data.len() {
        return Err(DatasetError::Format {
            path: path.to_path_buf(),
            reason: format!(
                "internal: shape {shape:?} needs {expected} bytes, got {}",
                data.len()
            ),
        });
    }
    let io = |e| DatasetError::io(path, e);
    let mut w = BufWriter::new(File::create(path).map_err(io)?);
    w.write_all(&header(dtype, shape)).map_err(io)?;
    w.write_all(data).map_err(io)?;
    w.flush().map_err(io)
}

/// Reads a `.npy` file written by [`write_u8`] / [`write_f32`] (or by NumPy with the same
/// dtypes, C order, format 1.x).
pub fn read(path: &Path) -> Result<NpyArray, DatasetError> {
    let io = |e| DatasetError::io(path, e);
    let mut r = BufReader::new(File::open(path).map_err(io)?);
    let bad = |reason: String| DatasetError::Format {
        path: path.to_path_buf(),
        reason,
    };
    let mut pre = [0u8; 10];
    r.read_exact(&mut pre)
        .map_err(|_| bad("shorter than a .npy header".into()))?;
    if &pre[..6] != MAGIC || pre[6] != 1 {
        return Err(bad("not a version-1 .npy file".into()));
    }
    let len = u16::from_le_bytes([pre[8], pre[9]]) as usize;
    let mut dict = vec![0u8; len];
    r.read_exact(&mut dict)
        .map_err(|_| bad("truncated header".into()))?;
    let dict = String::from_utf8(dict).map_err(|_| bad("header is not text".into()))?;
    let (dtype, shape) = parse_header(&dict).ok_or_else(|| bad(format!("bad header {dict:?}")))?;
    let expected = shape.iter().product::<usize>() * dtype.size();
    let mut data = Vec::with_capacity(expected);
    r.read_to_end(&mut data).map_err(io)?;
    if data.len() != expected {
        return Err(bad(format!(
            "shape {shape:?} needs {expected} data bytes, the file has {}",
            data.len()
        )));
    }
    Ok(NpyArray { dtype, shape, data })
}

fn field<'a>(dict: &'a str, key: &str) -> Option<&'a str> {
    let start = dict.find(&format!("'{key}'"))? + key.len() + 2;
    let rest = dict[start..].trim_start().strip_prefix(':')?.trim_start();
    Some(rest)
}

fn parse_header(dict: &str) -> Option<(DType, Vec<usize>)> {
    let descr = field(dict, "descr")?.strip_prefix('\'')?;
    let dtype = DType::from_descr(&descr[..descr.find('\'')?])?;
    if !field(dict, "fortran_order")?.starts_with("False") {
        return None;
    }
    let shape = field(dict, "shape")?.strip_prefix('(')?;
    let shape = &shape[..shape.find(')')?];
    let dims = shape
        .split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(|s| s.parse().ok())
        .collect::<Option<Vec<usize>>>()?;
    Some((dtype, dims))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn header_is_padded_to_64_bytes() {
        for shape in [&[3usize][..], &[2, 11, 64, 64, 3], &[]] {
            assert_eq!(header(DType::Float32, shape).len() % 64, 0);
        }
    }

    #[test]
    fn round_trip_u8_and_f32() {
        let dir = std::env::temp_dir().join(format!("drape-npy-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("a.npy");
        write_u8(&p, &[2, 3], &[1, 2, 3, 4, 5, 6]).unwrap();
        let a = read(&p).unwrap();
        assert_eq!(
            (a.shape.clone(), a.as_u8().unwrap()),
            (vec![2, 3], &[1, 2, 3, 4, 5, 6][..])
        );
        write_f32(&p, &[4], &[0.5, -1.0, 2.0, 3.25]).unwrap();
        assert_eq!(
            read(&p).unwrap().to_f32().unwrap(),
            vec![0.5, -1.0, 2.0, 3.25]
        );
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
