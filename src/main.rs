use clap::Parser;

fn main() {
    // `aab info FMU | head` closes the pipe early: die quietly of SIGPIPE like any Unix filter,
    // instead of Rust's default (ignore the signal, then panic in println! on EPIPE).
    // Windows has no SIGPIPE (a closed pipe is an error there, not a signal).
    // SAFETY: restoring the default disposition of one signal before any thread starts.
    #[cfg(unix)]
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
    // A Python FMU's embedded interpreter finds its packages through PYTHONPATH; the library
    // never changes the environment (see aab_master::pythonpath_with_site), so it is set here, once.
    // Sound: no other thread exists yet that could read the environment meanwhile.
    if let Some(path) = aab_master::pythonpath_with_site() {
        std::env::set_var("PYTHONPATH", path);
    }
    let cli = aab::cli::Cli::parse();
    if let Err(e) = aab::cli::run(cli) {
        let msg = e.to_string().replace('\n', " ");
        eprintln!("aab: error: {msg}");
        std::process::exit(1);
    }
}
