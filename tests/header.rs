//! include/cinecam.h must be exactly what cbindgen makes of src/ffi.rs and src/ffi/*.rs.
//! Regenerate with `scripts/gen-header.sh` (CINECAM_BLESS=1).

use std::path::Path;

#[test]
fn header_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    // The ABI's core, then its parts in name order (live_loop, models, shots). None may share
    // a name with a top-level module: cbindgen resolves `mod` from src/ and would read that one.
    let mut parts: Vec<_> = std::fs::read_dir(root.join("src/ffi")).unwrap().map(|e| e.unwrap().path()).collect();
    parts.sort();
    parts
        .into_iter()
        .fold(cbindgen::Builder::new().with_config(config).with_src(root.join("src/ffi.rs")), |b, p| b.with_src(p))
        .generate()
        .expect("cbindgen parses src/ffi.rs")
        .write(&mut generated);
    let path = root.join("include/cinecam.h");
    if std::env::var_os("CINECAM_BLESS").is_some() {
        std::fs::write(&path, &generated).unwrap();
        return;
    }
    let committed = std::fs::read(&path).unwrap_or_default();
    assert!(
        committed == generated,
        "include/cinecam.h is stale: run scripts/gen-header.sh and commit the result"
    );
}
