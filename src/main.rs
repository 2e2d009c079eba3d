use clap::Parser;

fn main() {
    let cli = radcol::cli::Cli::parse();
    std::process::exit(radcol::cli::run(cli));
}
