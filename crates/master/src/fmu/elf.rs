//! Just enough ELF reading to tell whether a shared object expects the host to provide
//! libpython (pythonfmu-style FMUs leave `Py*` symbols undefined and link no libpython).

use std::fs::File;
use std::io::{Read, Seek, SeekFrom};
use std::path::Path;

/// Byte ranges of an ELF image, from memory or from a file: only the header, the section
/// headers and the dynamic symbol and string tables are read (a few KiB of a library of MiB).
trait Image {
    /// `len` bytes at `off`, or None past the end.
    fn bytes(&mut self, off: usize, len: usize) -> Option<Vec<u8>>;
}

impl Image for &[u8] {
    fn bytes(&mut self, off: usize, len: usize) -> Option<Vec<u8>> {
        self.get(off..off.checked_add(len)?).map(<[u8]>::to_vec)
    }
}

struct FileImage {
    file: File,
    len: u64,
}

impl Image for FileImage {
    fn bytes(&mut self, off: usize, len: usize) -> Option<Vec<u8>> {
        // A corrupted header may claim any size: nothing beyond the file is allocated.
        if (off as u64).checked_add(len as u64)? > self.len {
            return None;
        }
        self.file.seek(SeekFrom::Start(off as u64)).ok()?;
        let mut v = vec![0; len];
        self.file.read_exact(&mut v).ok()?;
        Some(v)
    }
}

/// Names of the undefined dynamic symbols of a 64-bit little-endian ELF image in memory: the
/// form the tests feed their synthetic images to.
#[cfg(test)]
fn undefined_dynamic_symbols(mut bytes: &[u8]) -> Vec<String> {
    parse(&mut bytes).unwrap_or_default()
}

/// Names of the undefined dynamic symbols of the 64-bit little-endian ELF file at `path`,
/// reading only the tables it needs.
pub(crate) fn undefined_dynamic_symbols_of_file(path: &Path) -> std::io::Result<Vec<String>> {
    let file = File::open(path)?;
    let len = file.metadata()?.len();
    Ok(parse(&mut FileImage { file, len }).unwrap_or_default())
}

fn u16_at(b: &[u8], o: usize) -> Option<u16> {
    Some(u16::from_le_bytes(b.get(o..o + 2)?.try_into().ok()?))
}
fn u32_at(b: &[u8], o: usize) -> Option<u32> {
    Some(u32::from_le_bytes(b.get(o..o + 4)?.try_into().ok()?))
}
fn u64_at(b: &[u8], o: usize) -> Option<u64> {
    Some(u64::from_le_bytes(b.get(o..o + 8)?.try_into().ok()?))
}

fn parse(img: &mut dyn Image) -> Option<Vec<String>> {
    // ELF64, little endian
    let h = img.bytes(0, 0x40)?;
    if h.get(0..4)? != b"\x7fELF" || *h.get(4)? != 2 || *h.get(5)? != 1 {
        return None;
    }
    let shoff = u64_at(&h, 0x28)? as usize;
    let shentsize = u16_at(&h, 0x3a)? as usize;
    let shnum = u16_at(&h, 0x3c)? as usize;
    if shentsize < 0x40 {
        return None;
    }
    let sh = img.bytes(shoff, shnum.checked_mul(shentsize)?)?;
    let section = |i: usize| -> Option<(u32, usize, usize, u32, usize)> {
        let o = i.checked_mul(shentsize)?;
        Some((
            u32_at(&sh, o + 4)?,             // sh_type
            u64_at(&sh, o + 0x18)? as usize, // sh_offset
            u64_at(&sh, o + 0x20)? as usize, // sh_size
            u32_at(&sh, o + 0x28)?,          // sh_link
            u64_at(&sh, o + 0x38)? as usize, // sh_entsize
        ))
    };
    const SHT_DYNSYM: u32 = 11;
    let mut out = Vec::new();
    for i in 0..shnum {
        let (ty, off, size, link, entsize) = section(i)?;
        if ty != SHT_DYNSYM || entsize < 24 {
            continue;
        }
        let (_, stroff, strsize, _, _) = section(link as usize)?;
        let strtab = img.bytes(stroff, strsize)?;
        let syms = img.bytes(off, size)?;
        for s in 0..size / entsize {
            let o = s * entsize;
            let name_off = u32_at(&syms, o)? as usize;
            let shndx = u16_at(&syms, o + 6)?;
            if shndx != 0 || name_off == 0 {
                continue;
            }
            let rest = strtab.get(name_off..)?;
            let end = rest.iter().position(|&c| c == 0)?;
            out.push(String::from_utf8_lossy(&rest[..end]).into_owned());
        }
    }
    Some(out)
}

/// Whether a library with these undefined dynamic symbols needs the Python C API from the
/// host process.
pub(crate) fn needs_host_libpython(undefined: &[String]) -> bool {
    undefined
        .iter()
        .any(|s| s == "Py_Initialize" || s == "Py_InitializeEx" || s == "PyGILState_Ensure")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_own_executable() {
        let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let und = undefined_dynamic_symbols(&exe);
        // every Rust test binary calls into libc dynamically
        assert!(
            und.iter().any(|s| s == "malloc"
                || s == "write"
                || s == "open64"
                || s.starts_with("pthread")),
            "{und:?}"
        );
        assert!(!needs_host_libpython(&und));
        assert!(undefined_dynamic_symbols(b"not an elf").is_empty());
        // The file reader reads the same tables as the reader of the whole image.
        let from_file = undefined_dynamic_symbols_of_file(&std::env::current_exe().unwrap());
        assert_eq!(from_file.unwrap(), und);
    }

    /// A truncated library, or one whose header points past its end, has no symbols to read:
    /// an empty answer, no allocation of the claimed size, no panic.
    #[test]
    fn truncated_or_lying_headers_read_nothing() {
        let exe = std::fs::read(std::env::current_exe().unwrap()).unwrap();
        let dir = std::env::temp_dir().join(format!("aab-elf-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut lying = exe[..0x40].to_vec();
        lying[0x28..0x30].copy_from_slice(&u64::MAX.to_le_bytes());
        for (name, bytes) in [("short", exe[..200].to_vec()), ("lying", lying)] {
            assert!(undefined_dynamic_symbols(&bytes).is_empty(), "{name}");
            let p = dir.join(name);
            std::fs::write(&p, &bytes).unwrap();
            assert!(
                undefined_dynamic_symbols_of_file(&p).unwrap().is_empty(),
                "{name}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
