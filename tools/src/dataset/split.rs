//! Stable hashing and the train/val/test splits. Splits depend only on a
//! sample's index (ψ) or its source clip's name (G), never on the seed or the
//! requested size, so a sample never changes side when the set is regenerated
//! bigger or with another seed.

use serde::{Deserialize, Serialize};

/// Which part of a dataset a shard belongs to.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Split {
    Train,
    Val,
    Test,
    /// Real-motion screenplays for the spatial and emotion studies (evaluation only).
    EvalSpatialEmotion,
    /// Real-motion screenplays for the aesthetic study (evaluation only).
    EvalAesthetic,
}

impl Split {
    pub fn name(self) -> &'static str {
        match self {
            Split::Train => "train",
            Split::Val => "val",
            Split::Test => "test",
            Split::EvalSpatialEmotion => "eval_spatial_emotion",
            Split::EvalAesthetic => "eval_aesthetic",
        }
    }

    /// Whether a trainer may fit weights on this split.
    pub fn is_training(self) -> bool {
        self == Split::Train
    }
}

/// SplitMix64's finaliser over two words: a cheap, well-mixed, platform-independent hash.
pub fn mix(a: u64, b: u64) -> u64 {
    let mut z = a ^ b.wrapping_mul(0x9e37_79b9_7f4a_7c15).rotate_left(29);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

/// FNV-1a of a name, mixed: the key of a source clip.
pub fn name_hash(name: &str) -> u64 {
    let h = name.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3));
    mix(h, 0)
}

const PSI_SALT: u64 = 0x7073_695f_7465_7374;
const CLIP_SALT: u64 = 0x636c_6970_5f73_706c;

/// ψ: a fixed 20 % of candidate indices are test, by hash of the index.
pub fn psi_split(index: u64) -> Split {
    if mix(index, PSI_SALT) % 5 == 0 { Split::Test } else { Split::Train }
}

/// G: 70 % train, 10 % val, 20 % test by hash of the source clip's name, so
/// every window (and every augmented copy) of a clip lands on the same side.
pub fn clip_split(clip_name: &str) -> Split {
    match mix(name_hash(clip_name), CLIP_SALT) % 10 {
        0 | 1 => Split::Test,
        2 => Split::Val,
        _ => Split::Train,
    }
}
