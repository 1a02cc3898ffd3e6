//! Just enough ELF reading to tell whether a shared object expects the host to provide
//! libpython (pythonfmu-style FMUs leave `Py*` symbols undefined and link no libpython).

/// Names of the undefined dynamic symbols of a 64-bit little-endian ELF file.
pub fn undefined_dynamic_symbols(bytes: &[u8]) -> Vec<String> {
    parse(bytes).unwrap_or_default()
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

fn parse(b: &[u8]) -> Option<Vec<String>> {
    // ELF64, little endian
    if b.get(0..4)? != b"\x7fELF" || *b.get(4)? != 2 || *b.get(5)? != 1 {
        return None;
    }
    let shoff = u64_at(b, 0x28)? as usize;
    let shentsize = u16_at(b, 0x3a)? as usize;
    let shnum = u16_at(b, 0x3c)? as usize;
    let section = |i: usize| -> Option<(u32, usize, usize, u32, usize)> {
        let o = shoff.checked_add(i.checked_mul(shentsize)?)?;
        Some((
            u32_at(b, o + 4)?,             // sh_type
            u64_at(b, o + 0x18)? as usize, // sh_offset
            u64_at(b, o + 0x20)? as usize, // sh_size
            u32_at(b, o + 0x28)?,          // sh_link
            u64_at(b, o + 0x38)? as usize, // sh_entsize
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
        let strtab = b.get(stroff..stroff.checked_add(strsize)?)?;
        for s in 0..size / entsize {
            let o = off + s * entsize;
            let name_off = u32_at(b, o)? as usize;
            let shndx = u16_at(b, o + 6)?;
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

/// Whether the library needs the Python C API from the host process.
pub fn needs_host_libpython(bytes: &[u8]) -> bool {
    undefined_dynamic_symbols(bytes)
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
        assert!(!needs_host_libpython(&exe));
        assert!(undefined_dynamic_symbols(b"not an elf").is_empty());
    }
}
