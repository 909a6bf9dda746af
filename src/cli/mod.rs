//! The subcommands that do more than a few lines of glue: `plan`, `bench` and `view`.

pub mod bench;
pub mod plan;
pub mod tuning;
pub mod view;
