//! Compiles tests/c/test_abi.c with `cc -std=c11 -Wall -Wextra -Werror`
//! against include/cinecam.h, links it to the cdylib and runs it.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// The directory holding the cdylib built with this test: `cargo test` leaves it in
/// target/<profile>/deps (only `cargo build` copies it up to target/<profile>).
fn library_dir() -> PathBuf {
    let deps = std::env::current_exe().unwrap().parent().unwrap().to_path_buf();
    let candidates = [deps.clone(), deps.parent().unwrap().to_path_buf()];
    candidates
        .into_iter()
        .find(|d| d.join("libcinecam.so").exists() || d.join("libcinecam.dylib").exists())
        .unwrap_or_else(|| panic!("libcinecam.so is missing from {} and its parent", deps.display()))
}

#[test]
fn c_program_passes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib_dir = library_dir();
    let exe = std::env::temp_dir().join(format!("cinecam-test-abi-{}", std::process::id()));
    let status = Command::new("cc")
        .args(["-std=c11", "-Wall", "-Wextra", "-Werror", "-pedantic", "-O1"])
        .arg(root.join("tests/c/test_abi.c"))
        .arg("-I")
        .arg(root.join("include"))
        .arg("-L")
        .arg(&lib_dir)
        .args(["-lcinecam", "-lpthread", "-lm", "-o"])
        .arg(&exe)
        .status()
        .expect("cc runs");
    assert!(status.success(), "the C test program must compile cleanly");
    let weights = std::env::temp_dir().join(format!("cinecam-c-abi-weights-{}", std::process::id()));
    std::fs::create_dir_all(&weights).unwrap();
    std::fs::write(weights.join("g.safetensors"), common::random_g(0.05, 11)).unwrap();
    std::fs::write(weights.join("psi.safetensors"), common::random_psi(12)).unwrap();
    // The program records the library's SONAME, libcinecam.so.0, which cargo does not create.
    let soname_dir = weights.join("lib");
    std::fs::create_dir_all(&soname_dir).unwrap();
    let link = soname_dir.join("libcinecam.so.0");
    let _ = std::fs::remove_file(&link);
    #[cfg(unix)]
    std::os::unix::fs::symlink(lib_dir.join("libcinecam.so"), &link).unwrap();
    let output = Command::new(&exe)
        .arg(root.join("examples/standing_talk.json"))
        .arg(weights.join("g.safetensors"))
        .arg(weights.join("psi.safetensors"))
        .env("LD_LIBRARY_PATH", std::env::join_paths([&soname_dir, &lib_dir]).unwrap())
        .output()
        .unwrap();
    print!("{}", String::from_utf8_lossy(&output.stdout));
    eprint!("{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.status.success(), "the C test program reported failures");
}
