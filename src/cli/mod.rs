//! The `suspension` command line: argument parsing and the subcommands. Errors are
//! one line on stderr and exit status 2.

#![forbid(unsafe_code)]

mod analyze;
mod analyze_lqr;
mod analyze_plant;
mod analyze_road;
mod pack;
mod sweep;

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

pub const USAGE: &str = "usage: suspension <command> [options]   (suspension <command> --help for one)

commands:
  pack [--lib FILE] [--out DIR] [--ssp-out DIR]
                                  write target/fmu/<Model>.fmu for every model and
                                  target/ssp/<System>.ssp for every system (Vehicle, FullCarOnRoad)
  analyze [--model MODEL] [--param NAME=VALUE]... [--json] [--bode FILE.csv [--fmin HZ] [--fmax HZ] [--points N]]
                                  paper 1's analyses of a linear model, MODEL one of
                                  {linear_models}; NAME: any of its real parameters
  analyze --road iso:A..H --speed V [--model MODEL] [--param NAME=VALUE]... [--json]
                                  exact stationary RMS of every output on an ISO 8608 road
                                  and the ISO 2631-1 Wk comfort figure
  analyze --lqr [--q-travel Q] [--q-tire Q] [--r-force R] [--param NAME=VALUE]... [--json]
                                  the LQR gains of the active QuarterCar for Controller.fmu
  sweep --grid NAME=LO:HI:COUNT... --road iso:A..H --speed V [--model MODEL] [--param NAME=VALUE]... [--out FILE.csv]
                                  the comfort, road-holding and travel figures of every
                                  design on a parameter grid, as CSV, on all cores
  describe [--out DIR]            write modelDescription/: every model's XML and the
                                  manifest models.json; docs/models/<Model>.md
  variables [MODEL]               print the variable table as Markdown
  help, --help                    print this text
  --version                       print the version";

/// What each subcommand's `--help` prints.
const HELP_PACK: &str = "usage: suspension pack [--lib FILE] [--out DIR] [--ssp-out DIR]

Write <DIR>/<Model>.fmu for every model (`suspension variables` lists them) from the
built library, then the SSP 1.0 systems with their FMUs inside: <SSP-DIR>/Vehicle.ssp
(VehicleRoad, four Corners and the Body connected as FullCar) and
<SSP-DIR>/FullCarOnRoad.ssp (VehicleRoad driving FullCar).
  --lib FILE   the shared library to pack (default: libsuspension_fmu next to this binary;
               refused when older than the sources)
  --out DIR    where to write the FMUs (default: target/fmu)
  --ssp-out DIR
               where to write the systems (default: target/ssp)";

const HELP_DESCRIBE: &str = "usage: suspension describe [--out DIR]

Write <DIR>/<Model>.xml and <DIR>/fmi3/<Model>.xml, the FMI 2.0 and 3.0
modelDescription.xml of every model, and <DIR>/models.json, the manifest of every
model the tests read; then docs/models/<Model>.md, each model's page.
  --out DIR    where to write (default: modelDescription/ in the source tree)";

const HELP_VARIABLES: &str = "usage: suspension variables [MODEL]

Print the variable table of MODEL (a model identifier, e.g. QuarterCar or VehicleRoad;
default: every model) as the Markdown table docs/models/ show.";

const HELP_ANALYZE: &str =
    "usage: suspension analyze [--model MODEL] [--param NAME=VALUE]... [--json]
                          [--bode FILE.csv|- [--fmin HZ] [--fmax HZ] [--points N]]

Paper 1's analyses of a linear model for one parameter set: state space, eigenvalues,
modes, stability, controllability, observability, transfer functions, static deflections.
  --model MODEL       {linear_models}
  --param NAME=VALUE  set a real parameter of the model (QuarterCar: Ms Mu Ks Bs Kt Bt);
                      each at most once; others keep defaults
  --json              print one JSON object instead of the report
  --bode FILE.csv     also write Bode data (magnitude dB, unwrapped phase) of every transfer
                      function; `-` writes only the CSV, to standard output
  --fmin HZ           lowest frequency (default 0.1)
  --fmax HZ           highest frequency (default 100)
  --points N          number of log-spaced frequencies, at least 2 (default 400)
  --road iso:X --speed V
                      instead: the exact stationary RMS of every output on an ISO 8608 road
                      of class X (A to H, waviness 2) at V m/s, from a Lyapunov equation,
                      and the ISO 2631-1 Wk-weighted seat (or body) acceleration; a car's rear
                      wheels follow the front's track (a + b)/V later, FullCar's left and
                      right tracks are independent; with --param and --json
  --lqr [--q-travel Q] [--q-tire Q] [--r-force R]
                      instead: the LQR state feedback of the active QuarterCar, Fa = -K x with
                      x = (susp_defl, vs, tire_defl, vu), minimising the integral of acc_s^2 +
                      Q susp_defl^2 + Q tire_defl^2 + R Fa^2 (defaults 1e4, 1e5, 1e-8), for
                      Controller.fmu's law 7; with --param and --json";

/// The linear models the analyses take, from the registry: "QuarterCar (the default),
/// HalfCar, ... or Body".
fn linear_models() -> String {
    let names: Vec<String> = crate::models::MODELS
        .iter()
        .filter(|entry| entry.realise.is_some())
        .map(|entry| match entry.spec.model_identifier {
            "QuarterCar" => "QuarterCar (the default)".to_string(),
            other => other.to_string(),
        })
        .collect();
    match names.split_last() {
        Some((last, [])) => last.clone(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    }
}

/// A help text with the registry's lists filled in.
fn filled(text: &str) -> String {
    format!("{}\n", text.replace("{linear_models}", &linear_models()))
}

/// `--help` or `-h` among the arguments.
fn wants_help(args: &[String]) -> bool {
    args.iter().any(|a| a == "--help" || a == "-h")
}

/// Run the command line; returns what to print on stdout.
pub fn run(args: &[String]) -> Result<String, CliError> {
    let Some((command, rest)) = args.split_first() else {
        return Err(CliError::usage(filled(USAGE).trim_end()));
    };
    let help = |text: &str| Ok(filled(text));
    match command.as_str() {
        "pack" if wants_help(rest) => help(HELP_PACK),
        "analyze" if wants_help(rest) => help(HELP_ANALYZE),
        "describe" if wants_help(rest) => help(HELP_DESCRIBE),
        "variables" if wants_help(rest) => help(HELP_VARIABLES),
        "sweep" if wants_help(rest) => help(sweep::HELP),
        "pack" => pack::pack(rest),
        "analyze" => analyze::analyze(rest),
        "describe" => pack::describe(rest),
        "variables" => pack::variables(rest),
        "sweep" => sweep::sweep(rest),
        "help" | "--help" | "-h" => help(USAGE),
        "--version" | "-V" | "version" => Ok(format!("suspension {}\n", env!("CARGO_PKG_VERSION"))),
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
