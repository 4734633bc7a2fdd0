//! Compiles tests/c/test_abi.c with `cc -std=c11 -Wall -Wextra -Werror`
//! against include/cinecam.h, links it to the cdylib and runs it.

use std::path::{Path, PathBuf};
use std::process::Command;

/// target/<profile>, where cargo put libcinecam.so next to this test's deps/.
fn profile_dir() -> PathBuf {
    let exe = std::env::current_exe().unwrap();
    exe.parent().and_then(Path::parent).unwrap().to_path_buf()
}

#[test]
fn c_program_passes() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lib_dir = profile_dir();
    assert!(
        lib_dir.join("libcinecam.so").exists() || lib_dir.join("libcinecam.dylib").exists(),
        "the cdylib is missing from {}",
        lib_dir.display()
    );
    let exe = lib_dir.join("test_abi_c");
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
    let output = Command::new(&exe)
        .arg(root.join("examples/standing_talk.json"))
        .env("LD_LIBRARY_PATH", &lib_dir)
        .output()
        .unwrap();
    print!("{}", String::from_utf8_lossy(&output.stdout));
    eprint!("{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.status.success(), "the C test program reported failures");
}
