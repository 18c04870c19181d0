//! The repository's own structure, as tests (issue 10):
//!
//! - every citation `NAME.md §n` in the code and in `docs/model/*.md` points at a section
//!   that exists in the repository (`docs/model/NAME.md`, or
//!   `docs/model/reconstruction/NAME.md` when the citation says `reconstruction/`), so
//!   the documentation stands alone for someone who has only the clone;
//! - no code or model document refers to `shared/` outside the repository;
//! - the core's layers depend one way: a module imports only modules below it.
//! - every integration test file of a crate with `autotests = false` is compiled: declared
//!   as a module of its `tests/suite.rs` or as its own `[[test]]` in its Cargo.toml.

use std::path::{Path, PathBuf};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn files_under(dir: &Path, exts: &[&str], out: &mut Vec<PathBuf>) {
    let Ok(rd) = std::fs::read_dir(dir) else {
        return;
    };
    for e in rd.flatten() {
        let p = e.path();
        if p.is_dir() {
            if p.file_name()
                .is_some_and(|n| n == "target" || n == ".venv-test")
            {
                continue;
            }
            files_under(&p, exts, out);
        } else if p
            .extension()
            .and_then(|x| x.to_str())
            .is_some_and(|x| exts.contains(&x))
        {
            out.push(p);
        }
    }
}

/// Section numbers of a markdown file's headings, `## 2.3 Title` or `### 2.3–2.5 Title`,
/// as (first, last) of the range they cover.
fn sections(text: &str) -> Vec<(Vec<u32>, Vec<u32>)> {
    let mut out = Vec::new();
    for line in text.lines() {
        let t = line.trim_start_matches('#');
        if t.len() == line.len() || !t.starts_with(' ') {
            continue;
        }
        let t = t.trim_start().trim_start_matches('§');
        let (a, rest) = number(t);
        if a.is_empty() {
            continue;
        }
        let rest = rest.trim_start();
        let b = rest
            .strip_prefix('–')
            .or_else(|| rest.strip_prefix('-'))
            .map(|r| number(r.trim_start()).0)
            .filter(|b| !b.is_empty())
            .unwrap_or_else(|| a.clone());
        out.push((a, b));
    }
    out
}

/// A leading section number `2.3.1` (a trailing dot allowed) and the rest of the text.
fn number(t: &str) -> (Vec<u32>, &str) {
    let end = t
        .char_indices()
        .find(|(_, c)| !(c.is_ascii_digit() || *c == '.'))
        .map_or(t.len(), |(i, _)| i);
    let parts: Vec<u32> = t[..end]
        .split('.')
        .filter(|s| !s.is_empty())
        .filter_map(|s| s.parse().ok())
        .collect();
    (parts, &t[end..])
}

fn covers(secs: &[(Vec<u32>, Vec<u32>)], n: &[u32]) -> bool {
    secs.iter()
        .any(|(a, b)| a.len() == n.len() && a.as_slice() <= n && n <= b.as_slice())
}

/// Every `NAME.md §n` (or `§§n–m`) in `text`: (path prefix, NAME, numbers cited).
fn citations(text: &str) -> Vec<(String, String, Vec<Vec<u32>>)> {
    let mut out = Vec::new();
    let bytes = text.as_bytes();
    let mut i = 0;
    while let Some(k) = text[i..].find(".md") {
        let at = i + k;
        i = at + 3;
        // NAME: [a-z_]+ before ".md"; the prefix (docs/model/, reconstruction/) before it
        let start = text[..at]
            .rfind(|c: char| !(c.is_ascii_lowercase() || c == '_'))
            .map_or(0, |s| s + 1);
        let name = &text[start..at];
        if name.is_empty() {
            continue;
        }
        let before = &text[..start];
        let prefix = if before.ends_with("reconstruction/") {
            "reconstruction/"
        } else {
            ""
        };
        let mut rest = &text[i..];
        rest = rest.strip_prefix('`').unwrap_or(rest);
        let rest = rest.trim_start_matches(' ');
        let Some(rest) = rest.strip_prefix("§§").or_else(|| rest.strip_prefix('§')) else {
            continue;
        };
        let (a, tail) = number(rest.trim_start());
        if a.is_empty() {
            continue;
        }
        let mut nums = vec![a];
        let tail = tail.trim_start();
        if let Some(r) = tail.strip_prefix('–') {
            let (b, _) = number(r.trim_start());
            if !b.is_empty() {
                nums.push(b);
            }
        }
        let _ = bytes;
        out.push((prefix.to_string(), name.to_string(), nums));
    }
    out
}

#[test]
fn every_cited_model_section_exists_in_the_repository() {
    let root = workspace();
    let mut files = Vec::new();
    files_under(&root.join("crates"), &["rs", "py", "pyi"], &mut files);
    for f in ["docs/model", "README.md", "ARCHITECTURE.md"] {
        let p = root.join(f);
        if p.is_dir() {
            if let Ok(rd) = std::fs::read_dir(&p) {
                files.extend(
                    rd.flatten()
                        .map(|e| e.path())
                        .filter(|p| p.extension().is_some_and(|x| x == "md")),
                );
            }
        } else {
            files.push(p);
        }
    }
    let mut bad = Vec::new();
    let mut n_cited = 0;
    for f in &files {
        let Ok(text) = std::fs::read_to_string(f) else {
            continue;
        };
        for (lineno, line) in text.lines().enumerate() {
            for (prefix, name, nums) in citations(line) {
                let doc = root.join("docs/model").join(format!("{prefix}{name}.md"));
                let Ok(dt) = std::fs::read_to_string(&doc) else {
                    bad.push(format!(
                        "{}:{}: no file {}",
                        f.display(),
                        lineno + 1,
                        doc.display()
                    ));
                    continue;
                };
                let secs = sections(&dt);
                for n in &nums {
                    n_cited += 1;
                    if !covers(&secs, n) {
                        bad.push(format!(
                            "{}:{}: {prefix}{name}.md §{:?} does not exist",
                            f.display(),
                            lineno + 1,
                            n
                        ));
                    }
                }
            }
        }
    }
    assert!(
        n_cited > 100,
        "only {n_cited} citations found: the scanner is broken"
    );
    assert!(
        bad.is_empty(),
        "{} broken citations:\n{}",
        bad.len(),
        bad.join("\n")
    );
}

#[test]
fn the_scanner_finds_and_resolves_citations() {
    let c = citations("see `docs/model/coupling.md` §2.2–2.3 and reconstruction/track.md §§5.4");
    assert_eq!(c.len(), 2);
    assert_eq!(c[0].1, "coupling");
    assert_eq!(c[0].2, vec![vec![2, 2], vec![2, 3]]);
    assert_eq!(c[1].0, "reconstruction/");
    let s = sections("# T\n## 2. A\n### 2.3–2.5 B\n#### 7.1 C\n");
    assert!(covers(&s, &[2]) && covers(&s, &[2, 4]) && covers(&s, &[7, 1]));
    assert!(!covers(&s, &[2, 6]) && !covers(&s, &[3]));
}

#[test]
fn nothing_refers_outside_the_repository() {
    let root = workspace();
    let mut files = Vec::new();
    files_under(
        &root.join("crates"),
        &["rs", "py", "pyi", "toml"],
        &mut files,
    );
    files_under(&root.join("docs"), &["md"], &mut files);
    let mut bad = Vec::new();
    for f in files {
        if f.components().any(|c| c.as_os_str() == "reconstruction") {
            continue;
        }
        let Ok(text) = std::fs::read_to_string(&f) else {
            continue;
        };
        for (i, line) in text.lines().enumerate() {
            let needles = [
                concat!("shared", "/model"),
                concat!("shared", "/paper"),
                concat!("../", "shared"),
            ];
            if needles.iter().any(|n| line.contains(n)) {
                bad.push(format!("{}:{}: {}", f.display(), i + 1, line.trim()));
            }
        }
    }
    assert!(
        bad.is_empty(),
        "references outside the repository:\n{}",
        bad.join("\n")
    );
}

/// The layers of the core, lowest first. A module may import (`crate::X`) only modules of
/// a lower rank (or itself).
const LAYERS: &[(&str, u32)] = &[
    ("error", 0),
    ("numerics", 1),
    ("params", 2),
    ("wear", 2),
    ("geometry", 3),
    ("contact", 4),
    ("track", 4),
    ("wheel", 4),
    ("coupling", 5),
    ("case", 6),
    ("study", 7),
    ("stability", 7),
];

fn rank(m: &str) -> Option<u32> {
    LAYERS.iter().find(|(n, _)| *n == m).map(|(_, r)| *r)
}

#[test]
fn core_layers_depend_one_way() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    files_under(&src, &["rs"], &mut files);
    let mut bad = Vec::new();
    let mut checked = 0;
    for f in files {
        let rel = f.strip_prefix(&src).unwrap_or(&f);
        let top = rel
            .components()
            .next()
            .and_then(|c| c.as_os_str().to_str())
            .map(|s| s.trim_end_matches(".rs").to_string())
            .unwrap_or_default();
        if top == "lib" {
            continue;
        }
        let Some(r) = rank(&top) else {
            bad.push(format!(
                "{}: module `{top}` has no layer in LAYERS",
                f.display()
            ));
            continue;
        };
        let text = std::fs::read_to_string(&f).unwrap_or_default();
        // outside the unit tests, which may use anything
        let code = text.split("#[cfg(test)]").next().unwrap_or("");
        for (i, line) in code.lines().enumerate() {
            if line.trim_start().starts_with("//") {
                continue; // doc links do not create dependencies
            }
            let mut rest = line;
            while let Some(k) = rest.find("crate::") {
                rest = &rest[k + 7..];
                let m: String = rest
                    .chars()
                    .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                    .collect();
                if m.is_empty() || m == top || m == "Result" || m == "Error" || m == "Model" {
                    continue;
                }
                checked += 1;
                match rank(&m) {
                    Some(q) if q < r => {}
                    Some(q) => bad.push(format!(
                        "{}:{}: `{top}` (layer {r}) uses `crate::{m}` (layer {q})",
                        f.display(),
                        i + 1
                    )),
                    None => bad.push(format!(
                        "{}:{}: unknown module crate::{m}",
                        f.display(),
                        i + 1
                    )),
                }
            }
        }
    }
    assert!(
        checked > 50,
        "only {checked} imports checked: the scanner is broken"
    );
    assert!(bad.is_empty(), "layering violations:\n{}", bad.join("\n"));
}

/// The crates that gather their integration tests in `tests/suite.rs` (`autotests = false`)
/// compile a test file only if it is declared: a new file left out would silently not run.
#[test]
fn every_integration_test_file_is_compiled() {
    let crates = workspace().join("crates");
    let mut checked = 0;
    for e in std::fs::read_dir(&crates).expect("crates/").flatten() {
        let dir = e.path();
        let Ok(manifest) = std::fs::read_to_string(dir.join("Cargo.toml")) else {
            continue;
        };
        if !manifest.lines().any(|l| l.trim() == "autotests = false") {
            continue;
        }
        let suite = std::fs::read_to_string(dir.join("tests/suite.rs")).unwrap_or_default();
        let Ok(rd) = std::fs::read_dir(dir.join("tests")) else {
            continue;
        };
        for t in rd.flatten() {
            let p = t.path();
            if p.extension().is_none_or(|x| x != "rs") {
                continue;
            }
            let stem = p.file_stem().and_then(|s| s.to_str()).unwrap_or_default();
            let as_module = suite.lines().any(|l| l.trim() == format!("mod {stem};"));
            let as_target = manifest.contains(&format!("path = \"tests/{stem}.rs\""));
            assert!(
                as_module || as_target,
                "{}: declare it in tests/suite.rs (`mod {stem};`) or as a [[test]] in Cargo.toml",
                p.display()
            );
            checked += 1;
        }
    }
    assert!(checked >= 40, "only {checked} test files found");
}

/// No `.unwrap()` or `.expect(…)` on a user-reachable path (README "Standards"): the library
/// and binary sources of every crate, outside `#[cfg(test)]` modules and comments. A test
/// module is either `#[cfg(test)] mod name;` (a file `tests.rs`, skipped) or an inline
/// `#[cfg(test)] mod name { … }` at the end of its file (the rest of the file is skipped).
#[test]
fn no_unwrap_or_expect_outside_tests() {
    let crates = workspace().join("crates");
    let mut files = Vec::new();
    for e in std::fs::read_dir(&crates).expect("crates/").flatten() {
        files_under(&e.path().join("src"), &["rs"], &mut files);
    }
    let mut bad = Vec::new();
    let mut lines_checked = 0;
    for f in &files {
        let rel = f.strip_prefix(&crates).unwrap_or(f);
        if rel.file_name().is_some_and(|n| n == "tests.rs")
            || rel.components().any(|c| c.as_os_str() == "tests")
        {
            continue;
        }
        let text = std::fs::read_to_string(f).unwrap_or_default();
        let mut it = text.lines().enumerate().peekable();
        while let Some((i, line)) = it.next() {
            let t = line.trim_start();
            if t.starts_with("#[cfg(test)]") {
                let next = it.peek().map(|(_, l)| l.trim()).unwrap_or("");
                if next.starts_with("mod ") && next.ends_with(';') {
                    it.next();
                    continue;
                }
                break;
            }
            if t.starts_with("//") {
                continue;
            }
            lines_checked += 1;
            if t.contains(".unwrap()") || t.contains(".expect(") {
                bad.push(format!("{}:{}: {}", f.display(), i + 1, t));
            }
        }
    }
    assert!(
        lines_checked > 20_000,
        "only {lines_checked} lines checked: the scanner is broken"
    );
    assert!(
        bad.is_empty(),
        "unwrap/expect outside tests (return a typed error instead):\n{}",
        bad.join("\n")
    );
}
