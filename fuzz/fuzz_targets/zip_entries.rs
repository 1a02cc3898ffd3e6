//! Archives built from fuzzer-chosen entries (names from traversal-prone pieces, files,
//! folders, symbolic links, a deflated zip bomb), read by the master's unpacker and its FMU
//! reader: every `..`, absolute, drive-letter or symlink entry is refused or lands inside the
//! unpack folder, no symlink is created, and the size cap holds.
#![no_main]

use std::io::{Cursor, Write};
use std::sync::OnceLock;

use libfuzzer_sys::arbitrary::Unstructured;
use libfuzzer_sys::fuzz_target;
use zip::write::SimpleFileOptions;

const PIECES: &[&str] = &[
    "..",
    ".",
    "a",
    "b",
    "",
    "/",
    "\\",
    "..\\..",
    "C:",
    "c:\\x",
    "%2e%2e",
    "modelDescription.xml",
    "binaries",
    "x86_64-linux",
    "M.so",
    "SystemStructure.ssd",
    "resources",
    "...",
    "..a",
    " ..",
    "\u{2024}\u{2024}",
    "//",
    "~",
];

fn name(u: &mut Unstructured<'_>) -> String {
    let n = u.int_in_range(1..=5).unwrap_or(1);
    let mut s = String::new();
    if u.ratio(1, 6).unwrap_or(false) {
        s.push('/');
    }
    for i in 0..n {
        if i > 0 {
            s.push(if u.ratio(1, 5).unwrap_or(false) {
                '\\'
            } else {
                '/'
            });
        }
        s.push_str(PIECES[u.choose_index(PIECES.len()).unwrap_or(0)]);
    }
    if u.ratio(1, 8).unwrap_or(false) {
        s.push('/');
    }
    s
}

fuzz_target!(|data: &[u8]| {
    static SANDBOX: OnceLock<aab_fuzz::Sandbox> = OnceLock::new();
    let sb = SANDBOX.get_or_init(|| aab_fuzz::Sandbox::new("zip"));
    let mut u = Unstructured::new(data);
    let mut w = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let n = u.int_in_range(1..=6).unwrap_or(1);
    for _ in 0..n {
        let nm = name(&mut u);
        let deflate = u.arbitrary::<bool>().unwrap_or(false);
        let opts = SimpleFileOptions::default().compression_method(if deflate {
            zip::CompressionMethod::Deflated
        } else {
            zip::CompressionMethod::Stored
        });
        let r = match u.arbitrary::<u8>().unwrap_or(0) % 8 {
            0 => w.add_directory(nm, opts),
            1 => w.add_symlink(nm, name(&mut u), opts),
            2 => {
                // A bomb: 2 MiB of zeros, deflated to a few kB, twice the unpack cap.
                w.start_file(
                    nm,
                    opts.compression_method(zip::CompressionMethod::Deflated),
                )
                .and_then(|()| {
                    w.write_all(&vec![0u8; 2 << 20])
                        .map_err(zip::result::ZipError::Io)
                })
            }
            _ => {
                let body: Vec<u8> = u.arbitrary().unwrap_or_default();
                w.start_file(nm, opts)
                    .and_then(|()| w.write_all(&body).map_err(zip::result::ZipError::Io))
            }
        };
        if r.is_err() {
            return;
        }
    }
    let Ok(bytes) = w.finish() else { return };
    std::fs::write(&sb.archive, bytes.into_inner()).unwrap();
    let out = sb.deep.join("out");
    std::fs::create_dir_all(&out).unwrap();
    let _ = aab_master::unzip_into(&sb.archive, &out);
    aab_fuzz::Sandbox::check_unpacked(&out);
    std::fs::remove_dir_all(&out).unwrap();
    sb.check_nothing_escaped();
    if let Ok(fmu) = aab_master::Unpacked::open_private(&sb.archive) {
        aab_fuzz::Sandbox::check_unpacked(&fmu.root);
    }
    sb.check_nothing_escaped();
});
