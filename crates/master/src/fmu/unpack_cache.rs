//! Unpacked FMU archives kept between runs and found again by their content.
//!
//! Unpacking writes every entry of the archive to disk (a megabyte of library per FMU for ours)
//! and removes it again at the end of the run: a third of the CPU time of the rotor drop's
//! start-up. A run that loads an archive unpacked before (by itself or by an earlier
//! run, a sweep's thousands of runs of the same FMUs) reads the kept directory instead.
//!
//! An entry is named by a hash of the archive's central directory (each entry's name, CRC-32
//! and size) and holds that directory as its manifest, which is compared in full on every
//! use, together with each file's size on disk: a hash collision or a truncated file unpacks
//! afresh rather than loading the wrong binary. An entry appears by one rename of a completed
//! directory, so concurrent runs never see half of one. At most [`MAX_ENTRIES`] are kept; the
//! least recently used beyond that go, but never one used within [`KEEP_RECENT`].
//!
//! Where: `AAB_FMU_CACHE` (a directory; `off` turns the cache off), else
//! `$XDG_CACHE_HOME/aab/fmu`, else (Windows) `%LOCALAPPDATA%\aab\fmu`, else
//! `$HOME/.cache/aab/fmu`. Where no such directory can be made, archives are unpacked into a
//! private temporary directory as without the cache.
//!
//! No file locks: every step is a rename or a read that another run may race with and lose
//! (then it finds the other's complete entry, or unpacks privately), on every platform. On
//! Windows a loaded library cannot be removed, so evicting an entry that a run still uses
//! (one started more than [`KEEP_RECENT`] ago) stops part-way: that run keeps its library, and
//! the next run finds the entry incomplete and unpacks privately.

use std::fs;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, SystemTime};

use super::archive::unzip_into;
use crate::error::{Error, Result};

/// Entries kept; each is one unpacked FMU (~1 MB for ours).
pub(crate) const MAX_ENTRIES: usize = 32;
/// An entry used more recently than this is never evicted (another run may be loading it).
pub(crate) const KEEP_RECENT: Duration = Duration::from_secs(3600);
const MANIFEST: &str = ".aab-manifest";

static COUNTER: AtomicU64 = AtomicU64::new(0);

/// A directory of unpacked archives.
#[derive(Debug, Clone)]
pub(crate) struct UnpackCache {
    dir: PathBuf,
}

impl UnpackCache {
    /// The cache this process uses (see the module doc), or None where it is off.
    pub(crate) fn from_env() -> Option<UnpackCache> {
        let dir = match std::env::var_os("AAB_FMU_CACHE") {
            Some(v) if v == "off" || v.is_empty() => return None,
            Some(v) => PathBuf::from(v),
            None => {
                let var = |name| std::env::var_os(name).filter(|v| !v.is_empty());
                // Windows has no HOME; its per-user cache is under LOCALAPPDATA.
                let windows = || {
                    var("LOCALAPPDATA")
                        .filter(|_| cfg!(windows))
                        .map(PathBuf::from)
                };
                let base = var("XDG_CACHE_HOME")
                    .map(PathBuf::from)
                    .or_else(windows)
                    .or_else(|| var("HOME").map(|h| Path::new(&h).join(".cache")))?;
                base.join("aab").join("fmu")
            }
        };
        UnpackCache::at(dir)
    }

    /// A cache in `dir` (made if missing), or None where it cannot be made.
    pub(crate) fn at(dir: PathBuf) -> Option<UnpackCache> {
        fs::create_dir_all(&dir).ok()?;
        Some(UnpackCache { dir })
    }

    /// The unpacked tree of `archive`: the kept one, or one unpacked into the cache now.
    /// `Ok(None)` where the cache cannot take it (a full disk, a read-only directory): the
    /// caller unpacks privately. An archive that cannot be unpacked is the error it is.
    pub(crate) fn unpacked(&self, archive: &Path) -> Result<Option<PathBuf>> {
        let manifest = manifest_of(archive)?;
        let entry = self
            .dir
            .join(format!("{:016x}", fnv1a(manifest.as_bytes())));
        if is_complete(&entry, &manifest) {
            touch(&entry);
            return Ok(Some(entry));
        }
        let n = COUNTER.fetch_add(1, Ordering::Relaxed);
        let tmp = self.dir.join(format!(".tmp-{}-{n}", std::process::id()));
        let _ = fs::remove_dir_all(&tmp);
        if fs::create_dir(&tmp).is_err() {
            return Ok(None);
        }
        if let Err(e) = unzip_into(archive, &tmp) {
            let _ = fs::remove_dir_all(&tmp);
            return Err(e);
        }
        if fs::write(tmp.join(MANIFEST), &manifest).is_err() {
            let _ = fs::remove_dir_all(&tmp);
            return Ok(None);
        }
        let placed = match fs::rename(&tmp, &entry) {
            Ok(()) => true,
            // Another run placed it first (then it is complete), or a stale entry is there.
            Err(_) if is_complete(&entry, &manifest) => false,
            Err(_) => {
                let _ = fs::remove_dir_all(&entry);
                fs::rename(&tmp, &entry).is_ok()
            }
        };
        let _ = fs::remove_dir_all(&tmp);
        if !is_complete(&entry, &manifest) {
            return Ok(None);
        }
        if placed {
            self.evict();
        }
        Ok(Some(entry))
    }

    /// Removes the least recently used entries beyond [`MAX_ENTRIES`], except recent ones.
    fn evict(&self) {
        let Ok(rd) = fs::read_dir(&self.dir) else {
            return;
        };
        let now = SystemTime::now();
        let old = |t: SystemTime| now.duration_since(t).is_ok_and(|age| age > KEEP_RECENT);
        let mut entries: Vec<(SystemTime, PathBuf)> = rd
            .filter_map(|e| e.ok())
            .filter(|e| {
                let temporary = e.file_name().to_string_lossy().starts_with(".tmp-");
                // A run that died while unpacking leaves its temporary directory.
                if temporary && e.metadata().and_then(|m| m.modified()).is_ok_and(old) {
                    let _ = fs::remove_dir_all(e.path());
                }
                !temporary
            })
            .filter_map(|e| {
                let used = fs::metadata(e.path().join(MANIFEST))
                    .ok()?
                    .modified()
                    .ok()?;
                Some((used, e.path()))
            })
            .collect();
        if entries.len() <= MAX_ENTRIES {
            return;
        }
        entries.sort();
        let excess = entries.len() - MAX_ENTRIES;
        for (used, path) in entries.into_iter().take(excess) {
            if old(used) {
                let _ = fs::remove_dir_all(path);
            }
        }
    }
}

/// The archive's central directory as text: one line per entry, its name, CRC-32 and size.
fn manifest_of(archive: &Path) -> Result<String> {
    let file = fs::File::open(archive).map_err(|e| Error::io(archive, e))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| Error::NotAZip {
        path: archive.to_path_buf(),
        reason: e.to_string(),
    })?;
    let mut out = String::new();
    for i in 0..zip.len() {
        let e = zip.by_index_raw(i).map_err(|e| Error::NotAZip {
            path: archive.to_path_buf(),
            reason: e.to_string(),
        })?;
        // A name with a line break cannot be told from two lines: such an archive is not
        // kept (an empty manifest never matches a placed entry, whose manifest is non-empty).
        if e.name().contains(['\n', '\r']) {
            return Ok(String::new());
        }
        out.push_str(&format!("{:08x} {} {}\n", e.crc32(), e.size(), e.name()));
    }
    Ok(out)
}

/// Whether `entry` holds exactly `manifest` and every file it lists at its size.
fn is_complete(entry: &Path, manifest: &str) -> bool {
    if manifest.is_empty() {
        return false;
    }
    match fs::read_to_string(entry.join(MANIFEST)) {
        Ok(kept) if kept == manifest => {}
        _ => return false,
    }
    manifest.lines().all(|line| {
        let mut parts = line.splitn(3, ' ');
        let (_, size, name) = (parts.next(), parts.next(), parts.next());
        let (Some(size), Some(name)) = (size.and_then(|s| s.parse::<u64>().ok()), name) else {
            return false;
        };
        match fs::metadata(entry.join(name)) {
            Ok(m) if m.is_dir() => name.ends_with('/'),
            Ok(m) => m.len() == size,
            Err(_) => false,
        }
    })
}

/// Marks `entry` as used now (eviction goes by the manifest's modification time).
fn touch(entry: &Path) {
    if let Ok(f) = fs::File::options().append(true).open(entry.join(MANIFEST)) {
        let _ = f.set_modified(SystemTime::now());
    }
}

/// 64-bit FNV-1a: a stable hash for entry names (the manifest, not the hash, decides a match).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0000_0100_0000_01b3)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!(
            "aab-unpack-cache-{name}-{}-{}",
            std::process::id(),
            COUNTER.fetch_add(1, Ordering::Relaxed)
        ));
        let _ = fs::remove_dir_all(&d);
        fs::create_dir_all(&d).unwrap();
        d
    }

    fn archive(path: &Path, files: &[(&str, &[u8])]) {
        let mut z = zip::ZipWriter::new(fs::File::create(path).unwrap());
        for (name, data) in files {
            z.start_file(*name, zip::write::SimpleFileOptions::default())
                .unwrap();
            z.write_all(data).unwrap();
        }
        z.finish().unwrap();
    }

    #[test]
    fn a_kept_tree_is_found_again_and_not_rewritten() {
        let d = scratch("again");
        let a = d.join("a.fmu");
        archive(
            &a,
            &[
                ("modelDescription.xml", b"<x/>"),
                ("binaries/l/m.so", b"lib"),
            ],
        );
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        let first = cache.unpacked(&a).unwrap().unwrap();
        assert_eq!(fs::read(first.join("binaries/l/m.so")).unwrap(), b"lib");
        let written = fs::metadata(first.join("binaries/l/m.so"))
            .unwrap()
            .modified()
            .unwrap();
        let second = cache.unpacked(&a).unwrap().unwrap();
        assert_eq!(first, second);
        let again = fs::metadata(second.join("binaries/l/m.so"))
            .unwrap()
            .modified()
            .unwrap();
        assert_eq!(written, again, "a kept file is not written again");
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn other_content_gets_its_own_tree() {
        let d = scratch("other");
        let (a, b) = (d.join("a.fmu"), d.join("b.fmu"));
        archive(&a, &[("modelDescription.xml", b"<a/>")]);
        archive(&b, &[("modelDescription.xml", b"<b/>")]);
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        let ta = cache.unpacked(&a).unwrap().unwrap();
        let tb = cache.unpacked(&b).unwrap().unwrap();
        assert_ne!(ta, tb);
        assert_eq!(fs::read(tb.join("modelDescription.xml")).unwrap(), b"<b/>");
        fs::remove_dir_all(&d).unwrap();
    }

    /// A kept tree whose file was truncated (or an entry left half-written by a crash) is
    /// unpacked afresh, not loaded.
    #[test]
    fn a_damaged_tree_is_unpacked_again() {
        let d = scratch("damaged");
        let a = d.join("a.fmu");
        archive(&a, &[("binaries/l/m.so", b"library")]);
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        let t = cache.unpacked(&a).unwrap().unwrap();
        fs::write(t.join("binaries/l/m.so"), b"lib").unwrap();
        let t2 = cache.unpacked(&a).unwrap().unwrap();
        assert_eq!(fs::read(t2.join("binaries/l/m.so")).unwrap(), b"library");
        fs::remove_dir_all(&d).unwrap();
    }

    #[test]
    fn a_bad_archive_is_its_error_and_leaves_nothing() {
        let d = scratch("bad");
        let a = d.join("a.fmu");
        archive(&a, &[("../escape", b"x")]);
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        assert!(matches!(cache.unpacked(&a), Err(Error::UnsafeEntry { .. })));
        assert_eq!(fs::read_dir(d.join("cache")).unwrap().count(), 0);
        fs::write(&a, b"not a zip").unwrap();
        assert!(matches!(cache.unpacked(&a), Err(Error::NotAZip { .. })));
        fs::remove_dir_all(&d).unwrap();
    }

    /// Runs unpacking the same archive at once all get the one complete tree.
    #[test]
    fn concurrent_runs_agree_on_one_tree() {
        let d = scratch("concurrent");
        let a = d.join("a.fmu");
        let big = vec![7u8; 1 << 20];
        archive(
            &a,
            &[("modelDescription.xml", b"<x/>"), ("binaries/l/m.so", &big)],
        );
        let cache = UnpackCache::at(d.join("cache")).unwrap();
        let trees: Vec<PathBuf> = std::thread::scope(|s| {
            let hs: Vec<_> = (0..6)
                .map(|_| s.spawn(|| cache.unpacked(&a).unwrap().unwrap()))
                .collect();
            hs.into_iter().map(|h| h.join().unwrap()).collect()
        });
        assert!(trees.iter().all(|t| *t == trees[0]));
        assert_eq!(fs::read(trees[0].join("binaries/l/m.so")).unwrap(), big);
        let left: Vec<_> = fs::read_dir(d.join("cache")).unwrap().collect();
        assert_eq!(left.len(), 1, "no temporary directory is left behind");
        fs::remove_dir_all(&d).unwrap();
    }
}
