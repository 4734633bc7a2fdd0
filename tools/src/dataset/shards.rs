//! Safetensors shards: tensors whose first axis is the sample, written a
//! fixed number of samples at a time per split, and read back by name.
//!
//! Files are written byte-for-byte deterministically: tensors are ordered by
//! the safetensors crate (dtype, then name), and the only `__metadata__` entry
//! is one key, so no hash-map order can leak into the header.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use safetensors::tensor::{Dtype as StDtype, SafeTensors, View};
use serde::{Deserialize, Serialize};

use super::split::Split;
use cinecam::error::{Error, Result};

/// Element types the datasets use (little-endian on disk).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Dtype {
    F32,
    I32,
}

impl Dtype {
    fn to_safetensors(self) -> StDtype {
        match self {
            Dtype::F32 => StDtype::F32,
            Dtype::I32 => StDtype::I32,
        }
    }
}

/// One tensor in a shard: its type, its full shape (samples first) and bytes.
#[derive(Clone, Debug, PartialEq)]
pub struct Tensor {
    pub dtype: Dtype,
    pub shape: Vec<usize>,
    bytes: Vec<u8>,
}

impl Tensor {
    pub fn f32(shape: Vec<usize>, values: impl IntoIterator<Item = f32>) -> Tensor {
        Tensor { dtype: Dtype::F32, shape, bytes: values.into_iter().flat_map(f32::to_le_bytes).collect() }
    }

    pub fn i32(shape: Vec<usize>, values: impl IntoIterator<Item = i32>) -> Tensor {
        Tensor { dtype: Dtype::I32, shape, bytes: values.into_iter().flat_map(i32::to_le_bytes).collect() }
    }

    pub fn as_f32(&self) -> Result<Vec<f32>> {
        self.expect(Dtype::F32)?;
        Ok(self.bytes.chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect())
    }

    pub fn as_i32(&self) -> Result<Vec<i32>> {
        self.expect(Dtype::I32)?;
        Ok(self.bytes.chunks_exact(4).map(|b| i32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect())
    }

    fn expect(&self, dtype: Dtype) -> Result<()> {
        if self.dtype == dtype { Ok(()) } else { Err(Error::parse(format!("tensor is {:?}, not {dtype:?}", self.dtype))) }
    }
}

impl View for &Tensor {
    fn dtype(&self) -> StDtype {
        self.dtype.to_safetensors()
    }
    fn shape(&self) -> &[usize] {
        &self.shape
    }
    fn data(&self) -> std::borrow::Cow<'_, [u8]> {
        std::borrow::Cow::Borrowed(&self.bytes)
    }
    fn data_len(&self) -> usize {
        self.bytes.len()
    }
}

/// A shard as the manifest lists it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ShardEntry {
    /// File name, relative to the dataset directory.
    pub file: String,
    pub split: Split,
    pub samples: usize,
    pub bytes: u64,
}

/// A shard read back: its tensors by name.
#[derive(Clone, Debug, PartialEq)]
pub struct Shard {
    pub samples: usize,
    pub tensors: BTreeMap<String, Tensor>,
}

impl Shard {
    pub fn tensor(&self, name: &str) -> Result<&Tensor> {
        self.tensors.get(name).ok_or_else(|| Error::parse(format!("shard has no tensor '{name}'")))
    }
    pub fn f32(&self, name: &str) -> Result<Vec<f32>> {
        self.tensor(name)?.as_f32().map_err(|e| e.context(name))
    }
    pub fn i32(&self, name: &str) -> Result<Vec<i32>> {
        self.tensor(name)?.as_i32().map_err(|e| e.context(name))
    }
}

/// Writes one shard; `tag` is the single `__metadata__` value (set and split).
pub fn write_shard(path: &Path, tensors: &[(&str, Tensor)], tag: &str) -> Result<u64> {
    let metadata = std::collections::HashMap::from([("cinecam".to_string(), tag.to_string())]);
    let bytes = safetensors::tensor::serialize(tensors.iter().map(|(n, t)| (*n, t)), Some(metadata))
        .map_err(|e| Error::invalid(format!("{}: cannot encode shard: {e}", path.display())))?;
    std::fs::write(path, &bytes).map_err(|e| Error::invalid(format!("{}: cannot write: {e}", path.display())))?;
    Ok(bytes.len() as u64)
}

/// Reads every tensor of a shard file.
pub fn read_shard(path: &Path) -> Result<Shard> {
    let place = path.display();
    let buffer = std::fs::read(path).map_err(|e| Error::invalid(format!("{place}: cannot read: {e}")))?;
    let st = SafeTensors::deserialize(&buffer).map_err(|e| Error::parse(format!("{place}: not a safetensors file: {e}")))?;
    let mut tensors = BTreeMap::new();
    let mut samples = None;
    for (name, view) in st.iter() {
        let dtype = match view.dtype() {
            StDtype::F32 => Dtype::F32,
            StDtype::I32 => Dtype::I32,
            other => return Err(Error::parse(format!("{place}: tensor '{name}' has unsupported dtype {other:?}"))),
        };
        let n = view.shape().first().copied().unwrap_or(0);
        if *samples.get_or_insert(n) != n {
            return Err(Error::parse(format!("{place}: tensor '{name}' has {n} samples, others {}", samples.unwrap_or(0))));
        }
        tensors.insert(name.to_string(), Tensor { dtype, shape: view.shape().to_vec(), bytes: view.data().to_vec() });
    }
    Ok(Shard { samples: samples.unwrap_or(0), tensors })
}

/// Buffers samples of one split and writes a shard every `shard_samples`.
pub struct ShardWriter<S> {
    dir: PathBuf,
    set: &'static str,
    split: Split,
    shard_samples: usize,
    pending: Vec<S>,
    encode: fn(&[S]) -> Vec<(&'static str, Tensor)>,
    pub entries: Vec<ShardEntry>,
}

impl<S> ShardWriter<S> {
    pub fn new(dir: &Path, set: &'static str, split: Split, shard_samples: usize, encode: fn(&[S]) -> Vec<(&'static str, Tensor)>) -> Self {
        ShardWriter {
            dir: dir.to_path_buf(),
            set,
            split,
            shard_samples: shard_samples.max(1),
            pending: Vec::new(),
            encode,
            entries: Vec::new(),
        }
    }

    pub fn push(&mut self, sample: S) -> Result<()> {
        self.pending.push(sample);
        if self.pending.len() >= self.shard_samples { self.flush() } else { Ok(()) }
    }

    /// Writes what is buffered (if anything) and returns the shards written.
    pub fn finish(mut self) -> Result<Vec<ShardEntry>> {
        self.flush()?;
        Ok(self.entries)
    }

    fn flush(&mut self) -> Result<()> {
        if self.pending.is_empty() {
            return Ok(());
        }
        let file = format!("{}-{:05}.safetensors", self.split.name(), self.entries.len());
        let tensors = (self.encode)(&self.pending);
        let tag = format!("{} {}", self.set, self.split.name());
        let bytes = write_shard(&self.dir.join(&file), &tensors, &tag)?;
        self.entries.push(ShardEntry { file, split: self.split, samples: self.pending.len(), bytes });
        self.pending.clear();
        Ok(())
    }
}
