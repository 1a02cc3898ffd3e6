//! Safe unpacking of FMU and SSP archives into a temporary directory that the master owns.

use std::fs;
use std::io::{self, Read};
use std::path::{Component, Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};

use crate::error::{Error, Result};

/// Default cap on the bytes an archive may unpack to (a zip bomb guard).
pub(crate) const DEFAULT_MAX_UNPACKED: u64 = 2 << 30;
const MAX_ENTRIES: usize = 100_000;

fn max_unpacked() -> u64 {
    std::env::var("AAB_MAX_UNPACKED_BYTES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_MAX_UNPACKED)
}

/// A directory removed with everything in it when dropped.
#[derive(Debug)]
pub struct TempDir {
    path: PathBuf,
}

static COUNTER: AtomicU64 = AtomicU64::new(0);

impl TempDir {
    pub fn new(prefix: &str) -> Result<Self> {
        let base = std::env::temp_dir();
        let nanos = std::time::SystemTime::now()
            .duration_since(std::time::UNIX_EPOCH)
            .map(|d| d.subsec_nanos())
            .unwrap_or(0);
        for _ in 0..100 {
            let n = COUNTER.fetch_add(1, Ordering::Relaxed);
            let p = base.join(format!("{prefix}-{}-{n}-{nanos:x}", std::process::id()));
            match fs::create_dir(&p) {
                Ok(()) => return Ok(TempDir { path: p }),
                Err(e) if e.kind() == io::ErrorKind::AlreadyExists => continue,
                Err(e) => return Err(Error::write(p, e)),
            }
        }
        Err(Error::system("cannot create a temporary directory"))
    }
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = fs::remove_dir_all(&self.path);
    }
}

/// Check that an entry name is a plain relative path inside the archive.
fn safe_relative(name: &str) -> Option<PathBuf> {
    if name.is_empty() || name.starts_with('/') || name.starts_with('\\') || name.contains('\0') {
        return None;
    }
    let p = Path::new(name);
    let mut out = PathBuf::new();
    for c in p.components() {
        match c {
            Component::Normal(s) => {
                let s = s.to_string_lossy();
                // a Windows drive letter or separator smuggled into a name
                if s.contains(':') || s.contains('\\') {
                    return None;
                }
                out.push(c.as_os_str());
            }
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    Some(out)
}

/// Unpack the zip archive at `archive` into `dest`, refusing path traversal, absolute
/// entries, symbolic links and more than `AAB_MAX_UNPACKED_BYTES` bytes.
pub fn unzip_into(archive: &Path, dest: &Path) -> Result<()> {
    let file = fs::File::open(archive).map_err(|e| Error::io(archive, e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| Error::NotAZip {
        path: archive.to_path_buf(),
        reason: e.to_string(),
    })?;
    if zip.len() > MAX_ENTRIES {
        return Err(Error::TooLarge {
            path: archive.to_path_buf(),
            limit: max_unpacked(),
        });
    }
    let limit = max_unpacked();
    let mut total: u64 = 0;
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).map_err(|e| Error::NotAZip {
            path: archive.to_path_buf(),
            reason: e.to_string(),
        })?;
        let name = entry.name().to_string();
        let rel = match (safe_relative(&name), entry.enclosed_name()) {
            (Some(r), Some(_)) if !entry.is_symlink() => r,
            _ => {
                return Err(Error::UnsafeEntry {
                    path: archive.to_path_buf(),
                    entry: name,
                })
            }
        };
        let out = dest.join(&rel);
        if entry.is_dir() {
            fs::create_dir_all(&out).map_err(|e| Error::write(&out, e))?;
            continue;
        }
        total = total.saturating_add(entry.size());
        if total > limit {
            return Err(Error::TooLarge {
                path: archive.to_path_buf(),
                limit,
            });
        }
        if let Some(parent) = out.parent() {
            fs::create_dir_all(parent).map_err(|e| Error::write(parent, e))?;
        }
        let mut f = fs::File::create(&out).map_err(|e| Error::write(&out, e))?;
        // The declared size may lie: copy at most what is left of the budget, plus one byte.
        let budget = limit - (total - entry.size());
        let copied =
            io::copy(&mut (&mut entry).take(budget + 1), &mut f).map_err(|e| Error::NotAZip {
                path: archive.to_path_buf(),
                reason: format!("entry `{name}`: {e}"),
            })?;
        if copied > budget {
            return Err(Error::TooLarge {
                path: archive.to_path_buf(),
                limit,
            });
        }
        total = total - entry.size() + copied;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn refuses_traversal_and_absolute_names() {
        assert!(safe_relative("../x").is_none());
        assert!(safe_relative("a/../../x").is_none());
        assert!(safe_relative("/etc/passwd").is_none());
        assert!(safe_relative("C:\\x").is_none());
        assert_eq!(
            safe_relative("binaries/x86_64-linux/M.so").unwrap(),
            PathBuf::from("binaries/x86_64-linux/M.so")
        );
        assert_eq!(safe_relative("./a").unwrap(), PathBuf::from("a"));
    }
}
