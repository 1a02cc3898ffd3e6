use clap::Parser;

fn main() {
    // `aab info FMU | head` closes the pipe early: die quietly of SIGPIPE like any Unix filter,
    // instead of Rust's default (ignore the signal, then panic in println! on EPIPE).
    // SAFETY: restoring the default disposition of one signal before any thread starts.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    let cli = aab::cli::Cli::parse();
    if let Err(e) = aab::cli::run(cli) {
        let msg = e.to_string().replace('\n', " ");
        eprintln!("aab: error: {msg}");
        std::process::exit(1);
    }
}
