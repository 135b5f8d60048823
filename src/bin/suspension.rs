//! The `suspension` command: packs FMUs and writes derived files (see `suspension help`).

#![forbid(unsafe_code)]

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    match suspension_fmu::cli::run(&args) {
        Ok(text) => {
            print!("{text}");
            ExitCode::SUCCESS
        }
        Err(error) => {
            eprintln!("suspension: {error}");
            ExitCode::from(u8::try_from(error.status).unwrap_or(2))
        }
    }
}
