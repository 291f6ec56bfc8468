//! Cross-crate integration tests of xlvin-rs; the tests are in `compose.rs`. This library
//! is empty: the package exists so that `cargo test --workspace` runs tests that compose
//! several crates the way a user of the project would.
#![deny(missing_docs)]
