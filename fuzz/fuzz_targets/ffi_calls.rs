#![no_main]
//! cargo +nightly fuzz run ffi_calls   (the logic lives in fuzz/src/lib.rs, shared with tests/fuzz_smoke.rs)
libfuzzer_sys::fuzz_target!(|data: &[u8]| cinecam_fuzz::ffi_calls(data));
