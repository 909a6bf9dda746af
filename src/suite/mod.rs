//! The problem suite (docs/suite.md): seeded generators for families of problems, each
//! problem written out as a scene file, and the suite's manifest (`suite.json`), which
//! `bench --suite` reads to group its runs by family.

pub mod manifest;

pub use manifest::{MANIFEST_FILE, Manifest, ManifestError, SuiteProblem};
