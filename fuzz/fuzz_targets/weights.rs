#![no_main]
//! cargo +nightly fuzz run weights   (ψ and G weight loaders; the logic lives in fuzz/src/lib.rs)
libfuzzer_sys::fuzz_target!(|data: &[u8]| cinecam_fuzz::weights(data));
