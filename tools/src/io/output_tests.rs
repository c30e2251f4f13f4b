//! Unit tests of `output`: inputs are refused under any spelling or hard link, extensions and
//! directories are checked, and a failed write leaves the old file and no temporary file.

use super::*;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("octoslam-output-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn entries(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn inputs_are_refused_under_any_name() {
    let d = dir("inputs");
    let input = d.join("a.bag");
    std::fs::write(&input, b"data").unwrap();
    std::fs::create_dir(d.join("sub")).unwrap();
    std::fs::hard_link(&input, d.join("link.bag")).unwrap();
    let mut out = Outputs::new(&[&input]);
    for same in [
        input.clone(),
        d.join("sub/../a.bag"),
        d.join("./a.bag"),
        d.join("link.bag"),
    ] {
        let e = out.add(&same, &[]).unwrap_err().to_string();
        assert!(e.contains("refusing to write over an input"), "{e}");
    }
    out.add(&d.join("b.tum"), &[]).unwrap();
    let e = out
        .add(&d.join("sub/../b.tum"), &[])
        .unwrap_err()
        .to_string();
    assert!(e.contains("is also output"), "{e}");
    assert_eq!(std::fs::read(&input).unwrap(), b"data");
}

#[test]
fn extensions_and_directories_are_checked_before_writing() {
    let d = dir("checks");
    let mut out = Outputs::new::<&Path>(&[]);
    let e = out.add(&d.join("map.png"), &["bt", "ot"]).unwrap_err();
    assert!(e.to_string().contains("expected .bt or .ot"), "{e}");
    out.add(&d.join("map.BT"), &["bt", "ot"]).unwrap();
    assert!(matches!(
        out.add(&d.join("nodir/x.tum"), &[]),
        Err(Error::Io(_))
    ));
    assert!(out.add(&d, &[]).is_err());
    assert!(entries(&d).is_empty(), "the checks leave nothing behind");
}

#[test]
fn writes_are_atomic() {
    let d = dir("atomic");
    let path = d.join("t.tum");
    write_atomic(&path, |w| Ok(w.write_all(b"old\n")?)).unwrap();
    let e = write_atomic(&path, |w| {
        w.write_all(b"half")?;
        Err(Error::invalid("writer failed"))
    });
    assert!(e.is_err());
    assert_eq!(std::fs::read(&path).unwrap(), b"old\n");
    assert_eq!(entries(&d), vec!["t.tum"]);
    replace_with(&d.join("m.bt"), |tmp| {
        assert!(tmp.to_string_lossy().ends_with(".bt"));
        Ok(std::fs::write(tmp, b"tree")?)
    })
    .unwrap();
    assert_eq!(entries(&d), vec!["m.bt", "t.tum"]);
}
