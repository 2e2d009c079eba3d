//! The `radcol` binary: parses the command line ([`radcol::cli::Cli`]) and runs it; every
//! computation is in the library.

use clap::Parser;

fn main() {
    // `radcol tables | head`: a closed stdout is the reader's choice, not an error. println!
    // panics on EPIPE (Rust ignores SIGPIPE); end quietly as a SIGPIPE-killed tool would.
    let default_hook = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let p = info.payload();
        let msg = p
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| p.downcast_ref::<&str>().copied())
            .unwrap_or("");
        if msg.contains("Broken pipe") {
            std::process::exit(141);
        }
        default_hook(info)
    }));
    let cli = radcol::cli::Cli::parse();
    std::process::exit(radcol::cli::run(cli));
}
