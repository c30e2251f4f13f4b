//! Static checks of the C ABI sources (`src/ffi/*.rs`): every exported function is
//! `#[no_mangle] pub unsafe extern "C" fn octoslam_…`, its whole body is one call of the panic
//! boundary (`status_boundary(…)` or `value_boundary(…)`), its doc has a `# Safety` section and
//! one of the canonical ownership and thread-safety sentences listed in `src/ffi/mod.rs`, and
//! it is declared in the committed `include/octoslam.h`.

use std::path::PathBuf;

const BOUNDARIES: [&str; 2] = ["status_boundary(", "value_boundary("];

struct Exported {
    file: String,
    name: String,
    doc: Vec<String>,
    attrs: Vec<String>,
    signature: String,
    body: String,
}

fn ffi_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src/ffi")
}

/// Byte index just past the delimiter closing the one opened at `open` (`{` or `(`), skipping
/// string and char literals and `//` comments.
fn matching(src: &str, open: usize) -> usize {
    let b = src.as_bytes();
    let (o, c) = (b[open], if b[open] == b'{' { b'}' } else { b')' });
    let (mut depth, mut i) = (0usize, open);
    while i < b.len() {
        match b[i] {
            b'/' if b.get(i + 1) == Some(&b'/') => {
                i = src[i..].find('\n').map_or(b.len(), |n| i + n)
            }
            b'"' => {
                i += 1;
                while b[i] != b'"' {
                    i += if b[i] == b'\\' { 2 } else { 1 };
                }
            }
            b'\'' if b.get(i + 2) == Some(&b'\'') => i += 2,
            b'\'' if b.get(i + 1) == Some(&b'\\') => i += src[i + 2..].find('\'').unwrap() + 2,
            x if x == o => depth += 1,
            x if x == c => {
                depth -= 1;
                if depth == 0 {
                    return i + 1;
                }
            }
            _ => {}
        }
        i += 1;
    }
    panic!("unbalanced delimiter at byte {open}");
}

/// The attribute and doc lines directly above line `idx`.
fn preamble(lines: &[&str], idx: usize) -> (Vec<String>, Vec<String>) {
    let (mut doc, mut attrs) = (Vec::new(), Vec::new());
    for l in lines[..idx].iter().rev().map(|l| l.trim()) {
        if let Some(d) = l.strip_prefix("///") {
            doc.push(d.trim().to_string());
        } else if l.starts_with("#[") {
            attrs.push(l.to_string());
        } else {
            break;
        }
    }
    doc.reverse();
    (doc, attrs)
}

fn exported_in(file: &str, src: &str) -> Vec<Exported> {
    let lines: Vec<&str> = src.lines().collect();
    let mut out = Vec::new();
    let mut offset = 0;
    for (idx, line) in lines.iter().enumerate() {
        let start = offset;
        offset += line.len() + 1;
        let Some(pos) = line.find("extern \"C\" fn ") else {
            continue;
        };
        let name: String = line[pos + 14..]
            .chars()
            .take_while(|c| c.is_alphanumeric() || *c == '_')
            .collect();
        if name.is_empty() {
            continue; // a function-pointer type (callback typedef), not a definition
        }
        let open = start + src[start..].find('{').expect("body");
        let close = matching(src, open);
        let (doc, attrs) = preamble(&lines, idx);
        out.push(Exported {
            file: file.to_string(),
            name,
            doc,
            attrs,
            signature: line.trim().to_string(),
            body: src[open + 1..close - 1].trim().to_string(),
        });
    }
    out
}

fn all_exported() -> Vec<Exported> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(ffi_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    files.sort();
    let mut all = Vec::new();
    for f in files
        .iter()
        .filter(|f| f.extension().is_some_and(|e| e == "rs"))
    {
        let src = std::fs::read_to_string(f).unwrap();
        all.extend(exported_in(&f.file_name().unwrap().to_string_lossy(), &src));
    }
    all
}

/// The canonical sentences: `//!   - Ownership: …` / `//!   - Thread safety: …` in mod.rs.
fn canonical(kind: &str) -> Vec<String> {
    let src = std::fs::read_to_string(ffi_dir().join("mod.rs")).unwrap();
    src.lines()
        .filter_map(|l| l.strip_prefix("//!   - "))
        .filter(|l| l.starts_with(kind))
        .map(str::to_string)
        .collect()
}

fn problems(e: &Exported, ownership: &[String], threads: &[String], header: &str) -> Vec<String> {
    let mut p = Vec::new();
    if !e.attrs.iter().any(|a| a == "#[no_mangle]") {
        p.push("no #[no_mangle]".to_string());
    }
    if !e
        .signature
        .starts_with(&format!("pub unsafe extern \"C\" fn {}(", e.name))
        || !e.name.starts_with("octoslam_")
    {
        p.push(format!(
            "signature is not `pub unsafe extern \"C\" fn octoslam_…(`: {}",
            e.signature
        ));
    }
    let boundary = BOUNDARIES.iter().find(|b| e.body.starts_with(**b));
    match boundary {
        None => p.push("body does not start with a boundary call".into()),
        Some(b) => {
            let open = b.len() - 1;
            if matching(&e.body, open) != e.body.len() {
                p.push("body holds more than the boundary call".into());
            }
        }
    }
    if !e.doc.iter().any(|l| l == "# Safety") {
        p.push("doc has no `# Safety` section".into());
    }
    for (kind, allowed) in [("Ownership:", ownership), ("Thread safety:", threads)] {
        let lines: Vec<&String> = e.doc.iter().filter(|l| l.starts_with(kind)).collect();
        if lines.len() != 1 || !allowed.contains(lines[0]) {
            p.push(format!("doc needs exactly one canonical `{kind}` sentence (see src/ffi/mod.rs), has {lines:?}"));
        }
    }
    let call = format!("{}(", e.name);
    let declared = header
        .match_indices(&call)
        .any(|(i, _)| i > 0 && matches!(header.as_bytes()[i - 1], b' ' | b'*'));
    if !declared {
        p.push("not declared in include/octoslam.h (run scripts/check-header)".into());
    }
    p
}

#[test]
fn every_exported_function_goes_through_the_boundary() {
    let header = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("include/octoslam.h"),
    )
    .unwrap();
    let (ownership, threads) = (canonical("Ownership:"), canonical("Thread safety:"));
    assert!(
        ownership.len() >= 3 && threads.len() >= 3,
        "canonical sentences not found in src/ffi/mod.rs"
    );
    let all = all_exported();
    assert!(
        all.len() >= 15,
        "found only {} exported functions: is the scanner broken?",
        all.len()
    );
    let mut report = String::new();
    for e in &all {
        for p in problems(e, &ownership, &threads, &header) {
            report += &format!("{}: {}: {p}\n", e.file, e.name);
        }
    }
    assert!(report.is_empty(), "C ABI rule violations:\n{report}");
}

#[test]
fn no_mangle_only_on_exported_functions() {
    for f in std::fs::read_dir(ffi_dir())
        .unwrap()
        .map(|e| e.unwrap().path())
    {
        let src = std::fs::read_to_string(&f).unwrap();
        let no_mangle = src.lines().filter(|l| l.trim() == "#[no_mangle]").count();
        let name = f.file_name().unwrap().to_string_lossy().to_string();
        assert_eq!(
            no_mangle,
            exported_in(&name, &src).len(),
            "{name}: #[no_mangle] without an exported fn"
        );
    }
}

#[test]
fn the_scanner_catches_a_body_without_boundary() {
    let bad = "/// Ownership: x\n#[no_mangle]\npub unsafe extern \"C\" fn octoslam_bad() -> i32 {\n    let s = \"}\"; // }\n    status_boundary(|| Ok(()));\n    0\n}\n";
    let e = &exported_in("bad.rs", bad)[0];
    let p = problems(e, &["Ownership: x".into()], &[], "");
    assert!(p.iter().any(|m| m.contains("boundary")), "{p:?}");
    assert!(p.iter().any(|m| m.contains("Safety")), "{p:?}");
    let good = "#[no_mangle]\npub unsafe extern \"C\" fn octoslam_ok() -> i32 {\n    value_boundary(0, || { let c = '}'; 1 })\n}\n";
    let e = &exported_in("ok.rs", good)[0];
    assert!(!problems(e, &[], &[], "")
        .iter()
        .any(|m| m.contains("boundary")));
}
