//! The `suspension` command line: argument parsing and the subcommands. Errors are
//! one line on stderr and exit status 2.

#![forbid(unsafe_code)]

mod analyze;
mod analyze_plant;
mod pack;

use std::fmt;

/// A command-line failure: the message for stderr and the exit status.
#[derive(Debug)]
pub struct CliError {
    pub message: String,
    pub status: i32,
}

impl CliError {
    pub fn usage(message: impl Into<String>) -> Self {
        CliError {
            message: message.into(),
            status: 2,
        }
    }
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

pub const USAGE: &str = "usage: suspension <command> [options]

commands:
  pack [--lib FILE] [--out DIR]   write target/fmu/<Model>.fmu for every model
  analyze [--model MODEL] [--param NAME=VALUE]... [--json] [--bode FILE.csv [--fmin HZ] [--fmax HZ] [--points N]]
                                  seed 1's analyses of a linear model: QuarterCar (the default;
                                  NAME: Ms Mu Ks Bs Kt Bt), HalfCar or FullCar (NAME: any of its
                                  real parameters)
  describe [--out DIR]            write modelDescription/<Model>.xml for every model
  variables [MODEL]               print the variable table as Markdown
  help                            print this text";

/// Run the command line; returns what to print on stdout.
pub fn run(args: &[String]) -> Result<String, CliError> {
    let Some((command, rest)) = args.split_first() else {
        return Err(CliError::usage(USAGE));
    };
    match command.as_str() {
        "pack" => pack::pack(rest),
        "analyze" => analyze::analyze(rest),
        "describe" => pack::describe(rest),
        "variables" => pack::variables(rest),
        "help" | "--help" | "-h" => Ok(format!("{USAGE}\n")),
        other => Err(CliError::usage(format!(
            "unknown command \"{other}\"; try `suspension help`"
        ))),
    }
}

/// Split `--name VALUE` options; every option takes one value.
pub fn options<'a>(
    args: &'a [String],
    known: &[&str],
) -> Result<Vec<(&'a str, &'a str)>, CliError> {
    let mut parsed = Vec::new();
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        if !known.contains(&arg.as_str()) {
            return Err(CliError::usage(format!(
                "unknown argument \"{arg}\" (expected one of: {})",
                known.join(", ")
            )));
        }
        let Some(value) = iter.next() else {
            return Err(CliError::usage(format!("{arg} needs a value")));
        };
        parsed.push((arg.as_str(), value.as_str()));
    }
    Ok(parsed)
}
