//! Writes untrained weight files for the bindings' tests: `cargo run --example write_test_weights -- DIR`
//! makes DIR/g.safetensors (G, noise 0.05, seed 11) and DIR/psi.safetensors (ψ, seed 12), the same
//! files tests/c_abi.rs gives tests/c/test_abi.c. Marked `"trained": false`; never defaults.

#[path = "../tests/common/mod.rs"]
mod common;

use std::path::PathBuf;

fn main() {
    let dir = PathBuf::from(std::env::args().nth(1).unwrap_or_else(|| {
        eprintln!("usage: write_test_weights DIR");
        std::process::exit(2)
    }));
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    for (name, bytes) in [("g.safetensors", common::random_g(0.05, 11)), ("psi.safetensors", common::random_psi(12))] {
        let path = dir.join(name);
        std::fs::write(&path, bytes).unwrap_or_else(|e| panic!("cannot write {}: {e}", path.display()));
        println!("{}", path.display());
    }
}
