//! Which instruction-set path the kernels run on, detected once and cached.
//!
//! [`Isa`] is a token: a value naming a SIMD path exists only after the CPU
//! was checked to have it, which is what makes the `unsafe` calls into
//! `#[target_feature]` functions sound.

use std::fmt;
use std::sync::OnceLock;

/// The environment variable that forces a path: `scalar|portable|avx2|avx512`.
pub const ISA_ENV: &str = "CINECAM_ISA";

/// A kernel implementation family.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Path {
    /// Plain sequential loops: the reference every other path is tested against.
    Scalar,
    /// Lane-structured safe Rust that LLVM autovectorises for the build target
    /// (SSE2 on x86-64, NEON on aarch64).
    Portable,
    /// x86-64 AVX2 + FMA (+ F16C for f16 weights) intrinsics (8 lanes).
    Avx2,
    /// x86-64 AVX-512F intrinsics (16 lanes).
    Avx512,
}

impl Path {
    /// All paths, slowest first.
    pub const ALL: [Path; 4] = [Path::Scalar, Path::Portable, Path::Avx2, Path::Avx512];

    /// The name used by `CINECAM_ISA`.
    pub fn name(self) -> &'static str {
        match self {
            Path::Scalar => "scalar",
            Path::Portable => "portable",
            Path::Avx2 => "avx2",
            Path::Avx512 => "avx512",
        }
    }

    /// Parses a `CINECAM_ISA` value (case-insensitive, surrounding spaces ignored).
    pub fn parse(name: &str) -> Option<Path> {
        let name = name.trim();
        Path::ALL.into_iter().find(|p| p.name().eq_ignore_ascii_case(name))
    }

    /// Whether this CPU can run the path.
    pub fn supported(self) -> bool {
        match self {
            Path::Scalar | Path::Portable => true,
            #[cfg(target_arch = "x86_64")]
            Path::Avx2 => is_x86_feature_detected!("avx2") && is_x86_feature_detected!("fma") && is_x86_feature_detected!("f16c"),
            // The AVX-512 path also runs some AVX2 kernels (f16 weights, the GEMM); every
            // AVX-512 CPU has those features, and checking them keeps the token honest.
            #[cfg(target_arch = "x86_64")]
            Path::Avx512 => is_x86_feature_detected!("avx512f") && Path::Avx2.supported(),
            #[cfg(not(target_arch = "x86_64"))]
            Path::Avx2 | Path::Avx512 => false,
        }
    }
}

impl fmt::Display for Path {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A path this CPU is known to support. Pass it to every kernel.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Isa(Path);

impl Isa {
    /// The scalar reference path (always available).
    pub const SCALAR: Isa = Isa(Path::Scalar);
    /// The autovectorised portable path (always available).
    pub const PORTABLE: Isa = Isa(Path::Portable);

    /// The token for `path`, or `None` if this CPU lacks it.
    pub fn new(path: Path) -> Option<Isa> {
        path.supported().then_some(Isa(path))
    }

    /// The fastest path this CPU supports.
    pub fn best() -> Isa {
        Path::ALL.into_iter().rev().find_map(Isa::new).unwrap_or(Isa::PORTABLE)
    }

    /// Every path this CPU supports, slowest first (what the tests sweep).
    pub fn available() -> Vec<Isa> {
        Path::ALL.into_iter().filter_map(Isa::new).collect()
    }

    /// Resolves a `CINECAM_ISA` value: `None` means "fastest"; an unknown name
    /// or a path this CPU lacks is an error whose message says why.
    pub fn from_env_value(value: Option<&str>) -> Result<Isa, String> {
        let Some(value) = value else { return Ok(Isa::best()) };
        let path = Path::parse(value).ok_or_else(|| {
            format!("{ISA_ENV}={value:?} is not one of scalar, portable, avx2, avx512")
        })?;
        Isa::new(path).ok_or_else(|| format!("{ISA_ENV}={path} but this CPU lacks {path}"))
    }

    /// The process-wide path: `CINECAM_ISA` if set and usable, else the fastest.
    /// Resolved once; a bad override is reported on stderr and falls back to
    /// the fastest path rather than failing the host application.
    pub fn active() -> Isa {
        static ACTIVE: OnceLock<Isa> = OnceLock::new();
        *ACTIVE.get_or_init(|| {
            let value = std::env::var(ISA_ENV).ok();
            Isa::from_env_value(value.as_deref()).unwrap_or_else(|why| {
                let best = Isa::best();
                eprintln!("cinecam: {why}; using {}", best.path());
                best
            })
        })
    }

    /// The path this token names.
    pub fn path(self) -> Path {
        self.0
    }
}
