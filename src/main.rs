use clap::Parser;

fn main() {
    let cli = aab::cli::Cli::parse();
    if let Err(e) = aab::cli::run(cli) {
        let msg = e.to_string().replace('\n', " ");
        eprintln!("aab: error: {msg}");
        std::process::exit(1);
    }
}
