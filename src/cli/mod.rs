//! The subcommands that do more than a few lines of glue: `plan` and `bench`.

pub mod bench;
pub mod plan;
