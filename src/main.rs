//! The `flycrane` program: [`flycrane::cli::main`] (docs/usage.md).

fn main() -> std::process::ExitCode {
    flycrane::cli::main()
}
