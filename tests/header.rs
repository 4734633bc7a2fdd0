//! include/cinecam.h must be exactly what cbindgen makes of src/ffi.rs.
//! Regenerate with `scripts/gen-header.sh` (CINECAM_BLESS=1).

use std::path::Path;

#[test]
fn header_is_fresh() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let config = cbindgen::Config::from_file(root.join("cbindgen.toml")).expect("cbindgen.toml");
    let mut generated = Vec::new();
    cbindgen::Builder::new()
        .with_config(config)
        .with_src(root.join("src/ffi.rs"))
        .with_src(root.join("src/ffi/models.rs"))
        .with_src(root.join("src/ffi/shots.rs"))
        .with_src(root.join("src/ffi/live_generator.rs"))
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
