//! Gives the shared library a SONAME on Linux, so programs record `libcinecam.so.0` (not the path
//! they were linked against) and an incompatible release can sit beside this one.

/// The SONAME's number. A program linked against `libcinecam.so.0` loads any library with that
/// SONAME, so it changes whenever `CINECAM_ABI_VERSION` does (the two started at 0 and 1).
const SONAME_MAJOR: u32 = 0;

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux") {
        println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libcinecam.so.{SONAME_MAJOR}");
    }
}
