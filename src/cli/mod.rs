//! The `radcol` command line: argument parsing (clap) and the subcommands' drivers.
//!
//! Output contracts that scripts rely on are documented on each subcommand and kept stable.

pub mod eval;
pub mod verify;

use crate::kernels::Form;
use clap::{Args, Parser, Subcommand};
use std::path::PathBuf;

#[derive(Parser, Debug)]
#[command(
    name = "radcol",
    version,
    about = "Analytic collocation integrals of the radiosity equation (Seol & Atkinson), each number checked by an independent route",
    long_about = None
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Evaluate H_{m,n,p} on the standard triangle (0,0), (a,0), (a,b): one value from flags
    /// (`radcol eval h ...`) or JSON lines on stdin (`radcol eval --batch`).
    #[command(args_conflicts_with_subcommands = true)]
    Eval(EvalArgs),
    /// Check radcol against its reference table and run a quick accuracy sweep: f64 stable
    /// and paper forms against 256-bit values, 256-bit closed form against quadrature.
    Verify {
        /// Random points per region in the sweep.
        #[arg(long, default_value_t = 2000)]
        points: usize,
        /// Print the summary as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Regenerate the accuracy pages in docs/ (Markdown + SVG plots).
    Report {
        /// Directory to write into.
        #[arg(long, default_value = "docs")]
        out: PathBuf,
        /// Random points per region in the sweep.
        #[arg(long, default_value_t = 20000)]
        points: usize,
    },
    /// Regenerate the reference table (512-bit closed form, confirmed by 512-bit quadrature).
    Reference {
        /// Where to write the table.
        #[arg(long, default_value = "reference/h4.tsv")]
        out: PathBuf,
        /// Working precision in bits.
        #[arg(long, default_value_t = 512)]
        prec: u32,
    },
}

#[derive(Args, Debug)]
pub struct EvalArgs {
    /// Read JSON lines {"m":0,"n":0,"p":4,"a":2,"b":1,"x":0.5,"y":0.2,"z":1e-6} from stdin and
    /// write one line per input, in order: {"value": <number>} (f64), {"value": "<digits>"}
    /// (with --prec), or {"error": "<message>"}.
    #[arg(long)]
    pub batch: bool,
    /// Working precision in bits (MPFR); without it, f64.
    #[arg(long, global = true, value_name = "BITS", value_parser = clap::value_parser!(u32).range(16..=1_000_000))]
    pub prec: Option<u32>,
    /// Formula: stable (default) or paper (the textbook route, for comparison).
    #[arg(long, global = true, default_value = "stable", value_parser = parse_form)]
    pub form: Form,
    #[command(subcommand)]
    pub what: Option<EvalWhat>,
}

fn parse_form(s: &str) -> Result<Form, String> {
    s.parse()
}

#[derive(Subcommand, Debug)]
pub enum EvalWhat {
    /// H_{m,n,p}(x, y, z) = ∫∫ ξ^m η^n / ((x−ξ)²+(y−η)²+z²)^{p/2} over the standard triangle.
    H {
        #[arg(long)]
        m: u32,
        #[arg(long)]
        n: u32,
        #[arg(long, default_value_t = 4)]
        p: u32,
        /// Leg along ξ (> 0).
        #[arg(long, allow_hyphen_values = true)]
        a: String,
        /// Leg along η (> 0).
        #[arg(long, allow_hyphen_values = true)]
        b: String,
        #[arg(long, allow_hyphen_values = true)]
        x: String,
        #[arg(long, allow_hyphen_values = true)]
        y: String,
        /// Height above the plane (≥ 0).
        #[arg(long, allow_hyphen_values = true)]
        z: String,
        /// Print {"value": ...} instead of the bare number.
        #[arg(long)]
        json: bool,
    },
    /// The complex dilogarithm Li₂(re + i·im) (principal branch), printed as
    /// {"re": ..., "im": ...} (numbers in f64, strings with all digits under --prec).
    Li2 {
        #[arg(long, allow_hyphen_values = true)]
        re: String,
        #[arg(long, allow_hyphen_values = true)]
        im: String,
    },
}

/// Run the command line; returns the process exit code.
pub fn run(cli: Cli) -> i32 {
    match cli.command {
        Command::Eval(args) => run_eval(args),
        Command::Verify { points, json } => verify::run(points, json),
        Command::Reference { out, prec } => verify::write_reference(&out, prec),
        Command::Report { out, points } => verify::write_report(&out, points),
    }
}

fn run_eval(args: EvalArgs) -> i32 {
    if args.batch {
        let stdin = std::io::stdin();
        let stdout = std::io::stdout();
        return match eval::run_batch(stdin.lock(), stdout.lock(), args.prec, args.form) {
            Ok(_) => 0,
            Err(e) => {
                eprintln!("radcol: {e}");
                1
            }
        };
    }
    if let Some(EvalWhat::Li2 { re, im }) = &args.what {
        return match eval::eval_li2_json(
            &eval::Num::Text(re.clone()),
            &eval::Num::Text(im.clone()),
            args.prec,
        ) {
            Ok(v) => {
                println!("{v}");
                0
            }
            Err(e) => {
                eprintln!("radcol: {e}");
                1
            }
        };
    }
    let Some(EvalWhat::H {
        m,
        n,
        p,
        a,
        b,
        x,
        y,
        z,
        json,
    }) = args.what
    else {
        eprintln!("radcol eval: give a function (`radcol eval h --help`) or --batch");
        return 2;
    };
    let nums = [a, b, x, y, z].map(|s| match s.trim().parse::<f64>() {
        Ok(v) if args.prec.is_none() => eval::Num::F64(v),
        _ => eval::Num::Text(s),
    });
    if args.prec.is_none() {
        for (name, v) in ["a", "b", "x", "y", "z"].iter().zip(&nums) {
            if let eval::Num::Text(t) = v {
                eprintln!("radcol: --{name} '{t}' is not a number");
                return 2;
            }
        }
    }
    match eval::eval_h_json(m, n, p, nums, args.prec, args.form) {
        Ok(v) => {
            if json {
                println!("{}", serde_json::json!({ "value": v }));
            } else {
                match v {
                    serde_json::Value::String(s) => println!("{s}"),
                    other => println!("{other}"),
                }
            }
            0
        }
        Err(e) => {
            eprintln!("radcol: {e}");
            1
        }
    }
}
