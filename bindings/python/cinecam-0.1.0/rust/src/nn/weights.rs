//! Weight files: safetensors (f32) with a JSON metadata block, validated
//! strictly so a truncated, corrupted or mismatched file fails with a message
//! that names the tensor, never a panic or silently wrong output.

use std::collections::{BTreeMap, BTreeSet};

use safetensors::{Dtype, SafeTensors};
use serde_json::Value;

use crate::error::{Error, ErrorKind, Result};

pub const WEIGHTS_FORMAT: &str = "cinecam-weights";

/// A parsed weight file whose tensors are taken one by one; `finish` refuses leftovers.
pub struct WeightFile {
    pub metadata: Value,
    tensors: BTreeMap<String, (Vec<usize>, Vec<f32>)>,
    taken: BTreeSet<String>,
}

fn weights_error(message: impl Into<String>) -> Error {
    Error::new(ErrorKind::Parse, message)
}

impl WeightFile {
    /// Parses `bytes` and checks the metadata says `model`.
    pub fn parse(bytes: &[u8], model: &str) -> Result<WeightFile> {
        let (_, header) = SafeTensors::read_metadata(bytes).map_err(|e| weights_error(format!("weights: not a valid safetensors file, or truncated ({e})")))?;
        let raw = header
            .metadata()
            .as_ref()
            .and_then(|m| m.get("cinecam"))
            .ok_or_else(|| weights_error("weights: the safetensors metadata has no \"cinecam\" entry; is this a cinecam weight file?"))?;
        let metadata: Value = serde_json::from_str(raw).map_err(|e| weights_error(format!("weights: metadata \"cinecam\" is not JSON ({e})")))?;
        if metadata["format"].as_str() != Some(WEIGHTS_FORMAT) || metadata["version"].as_u64() != Some(1) {
            return Err(weights_error(format!("weights: expected format \"{WEIGHTS_FORMAT}\" version 1, got {} {}", metadata["format"], metadata["version"])));
        }
        if metadata["model"].as_str() != Some(model) {
            return Err(weights_error(format!("weights: this file holds model {}, expected \"{model}\"", metadata["model"])));
        }
        let st = SafeTensors::deserialize(bytes).map_err(|e| weights_error(format!("weights: corrupted or truncated ({e})")))?;
        let mut tensors = BTreeMap::new();
        for (name, view) in st.tensors() {
            if view.dtype() != Dtype::F32 {
                return Err(weights_error(format!("weights: tensor {name} is {:?}, expected F32", view.dtype())));
            }
            let data: Vec<f32> = view.data().chunks_exact(4).map(|b| f32::from_le_bytes([b[0], b[1], b[2], b[3]])).collect();
            if let Some(i) = data.iter().position(|x| !x.is_finite()) {
                return Err(Error::new(ErrorKind::NonFinite, format!("weights: tensor {name} holds a non-finite value at index {i}")));
            }
            tensors.insert(name, (view.shape().to_vec(), data));
        }
        Ok(WeightFile { metadata, tensors, taken: BTreeSet::new() })
    }

    /// The tensor `name`, which must have exactly `shape`.
    pub fn take(&mut self, name: &str, shape: &[usize]) -> Result<Vec<f32>> {
        let (actual, data) = self.tensors.get(name).ok_or_else(|| weights_error(format!("weights: tensor {name} is missing")))?;
        if actual != shape {
            return Err(weights_error(format!("weights: tensor {name} has shape {actual:?}, expected {shape:?}")));
        }
        self.taken.insert(name.to_string());
        Ok(data.clone())
    }

    /// A size from `metadata.sizes`.
    pub fn size(&self, key: &str) -> Result<usize> {
        self.metadata["sizes"][key]
            .as_u64()
            .filter(|v| (1..=4096).contains(v))
            .map(|v| v as usize)
            .ok_or_else(|| weights_error(format!("weights: metadata sizes.{key} is missing or out of range")))
    }

    /// A number from the metadata (`default` when absent), refused unless within `lo..=hi`:
    /// a value outside the range a model can run with fails here, at load, not at every call.
    pub fn number_in(&self, key: &str, default: f32, lo: f32, hi: f32) -> Result<f32> {
        let v = &self.metadata[key];
        let x = if v.is_null() { default } else { v.as_f64().map(|x| x as f32).ok_or_else(|| weights_error(format!("weights: metadata {key} is {v}; expected a number")))? };
        if (lo..=hi).contains(&x) {
            Ok(x)
        } else {
            Err(weights_error(format!("weights: metadata {key} is {x}; expected {lo} to {hi}")))
        }
    }

    /// Fails if the file holds tensors the model did not use (a mismatched architecture).
    pub fn finish(self) -> Result<Value> {
        let extra: Vec<&String> = self.tensors.keys().filter(|k| !self.taken.contains(*k)).collect();
        if let Some(name) = extra.first() {
            return Err(weights_error(format!("weights: unexpected tensor {name} ({} unused); the file does not match this architecture", extra.len())));
        }
        Ok(self.metadata)
    }
}
