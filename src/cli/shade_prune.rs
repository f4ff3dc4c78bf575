//! Keeps the shade-program cache bounded: every edit of a shader makes a new program, so after
//! each run only the most recently used programs are kept, with their build outputs.

use std::fs::File;
use std::path::Path;
use std::time::{Duration, SystemTime};

/// How many shade programs the cache keeps.
pub(crate) const KEEP: usize = 16;

/// The prefix of every shade program's folder (and package) name.
pub(crate) const PREFIX: &str = "rslc-shade-";

/// Programs used more recently than this are kept whatever their number, so that runs going
/// on at the same time (a test suite) never lose the program they just built.
pub(crate) const GRACE: Duration = Duration::from_secs(600);

const STAMP: &str = "last-used";

/// Marks the program in `dir` as used now.
pub(crate) fn touch(dir: &Path) {
    if let Ok(f) = File::create(dir.join(STAMP)) {
        let _ = f.set_modified(SystemTime::now());
    }
}

fn last_used(dir: &Path) -> SystemTime {
    let stamp = std::fs::metadata(dir.join(STAMP)).or_else(|_| std::fs::metadata(dir));
    stamp.and_then(|m| m.modified()).unwrap_or(SystemTime::UNIX_EPOCH)
}

/// Removes all but the `keep` most recently used programs of `cache` (never `current`, nor one
/// used within `grace`), with their binaries and intermediate files in the shared target
/// folder. Errors are ignored: a
/// file that cannot be removed now is tried again next time.
pub(crate) fn prune(cache: &Path, keep: usize, grace: Duration, current: &str) {
    let Ok(entries) = std::fs::read_dir(cache) else {
        return;
    };
    let mut programs: Vec<(SystemTime, String)> = entries
        .filter_map(|e| e.ok())
        .filter(|e| e.path().is_dir())
        .filter_map(|e| e.file_name().to_str().map(String::from))
        .filter(|n| n.starts_with(PREFIX))
        .map(|n| (last_used(&cache.join(&n)), n))
        .collect();
    programs.sort_by(|a, b| b.cmp(a));
    let debug = cache.join("target").join("debug");
    let recent = SystemTime::now().checked_sub(grace).unwrap_or(SystemTime::UNIX_EPOCH);
    let old = programs.into_iter().skip(keep).filter(|(used, n)| n != current && *used < recent);
    for (_, name) in old {
        let _ = std::fs::remove_dir_all(cache.join(&name));
        let crate_name = name.replace('-', "_");
        for (dir, prefixes) in [
            (debug.clone(), vec![name.clone()]),
            (debug.join("deps"), vec![format!("{crate_name}-")]),
            (debug.join(".fingerprint"), vec![format!("{name}-")]),
        ] {
            remove_matching(&dir, &prefixes);
        }
    }
}

fn remove_matching(dir: &Path, prefixes: &[String]) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for e in entries.filter_map(|e| e.ok()) {
        let name = e.file_name();
        let Some(name) = name.to_str() else { continue };
        if prefixes.iter().any(|p| name.starts_with(p.as_str())) {
            let path = e.path();
            let _ = if path.is_dir() {
                std::fs::remove_dir_all(&path)
            } else {
                std::fs::remove_file(&path)
            };
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_most_recently_used_programs() {
        let cache = std::env::temp_dir().join(format!("rslc-prune-test-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&cache);
        let debug = cache.join("target/debug");
        std::fs::create_dir_all(debug.join("deps")).unwrap();
        let names = ["rslc-shade-aa", "rslc-shade-bb", "rslc-shade-cc", "rslc-shade-dd"];
        for (age, name) in names.iter().enumerate() {
            let dir = cache.join(name);
            std::fs::create_dir_all(&dir).unwrap();
            let f = File::create(dir.join(STAMP)).unwrap();
            // aa is the newest, dd the oldest.
            f.set_modified(SystemTime::now() - Duration::from_secs(100 * age as u64)).unwrap();
            std::fs::write(debug.join(name), "bin").unwrap();
            std::fs::write(debug.join("deps").join(format!("{}-123", name.replace('-', "_"))), "o")
                .unwrap();
        }
        std::fs::create_dir_all(cache.join("unrelated")).unwrap();
        // Keep 2, but never the program being run (dd, the oldest). With a grace of 250 s,
        // cc (200 s old) stays too; with 50 s it goes.
        prune(&cache, 2, Duration::from_secs(250), "rslc-shade-dd");
        assert!(cache.join("rslc-shade-cc").exists());
        prune(&cache, 2, Duration::from_secs(50), "rslc-shade-dd");
        for (name, kept) in [("aa", true), ("bb", true), ("cc", false), ("dd", true)] {
            let n = format!("rslc-shade-{name}");
            assert_eq!(cache.join(&n).exists(), kept, "{n}");
            assert_eq!(debug.join(&n).exists(), kept, "{n} binary");
            let dep = debug.join("deps").join(format!("rslc_shade_{name}-123"));
            assert_eq!(dep.exists(), kept, "{n} deps");
        }
        assert!(cache.join("unrelated").exists());
        std::fs::remove_dir_all(&cache).unwrap();
    }
}
