//! `octoslam view`: a small map rendered to a PNG of the requested size that shows something
//! (enough non-background pixels, the height colours), with a trajectory overlay; bad cameras
//! and an output that is the input are refused.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn octoslam(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_octoslam"))
        .args(args)
        .output()
        .expect("run octoslam")
}

fn scratch(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("cli_view")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn data(name: &str) -> String {
    format!("{}/../tests/data/{name}", env!("CARGO_MANIFEST_DIR"))
}

/// Width, height and the RGB(A) pixels of a PNG.
fn decode(path: &Path) -> (u32, u32, Vec<[u8; 3]>) {
    let decoder = png::Decoder::new(std::fs::File::open(path).unwrap());
    let mut reader = decoder.read_info().unwrap();
    let mut buf = vec![0; reader.output_buffer_size()];
    let info = reader.next_frame(&mut buf).unwrap();
    let channels = info.color_type.samples();
    assert_eq!(info.bit_depth, png::BitDepth::Eight);
    let pixels = buf[..info.buffer_size()]
        .chunks(channels)
        .map(|c| [c[0], c[1], c[2]])
        .collect();
    (info.width, info.height, pixels)
}

fn render(dir: &Path, name: &str, extra: &[&str]) -> (u32, u32, Vec<[u8; 3]>) {
    let out = dir.join(name);
    let tree = data("sphere500.bt");
    let mut args = vec!["view", &tree, "--out", out.to_str().unwrap()];
    args.extend_from_slice(&["--width", "320", "--height", "240"]);
    args.extend_from_slice(extra);
    let run = octoslam(&args);
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    assert!(stdout.contains("occupied voxels"), "{stdout}");
    decode(&out)
}

#[test]
fn renders_a_map_to_a_non_trivial_png() {
    let dir = scratch("map");
    let (w, h, pixels) = render(&dir, "iso.png", &[]);
    assert_eq!((w, h), (320, 240));
    let painted = pixels.iter().filter(|p| **p != [255, 255, 255]).count();
    let colours: std::collections::HashSet<_> = pixels.iter().collect();
    // The sphere fills about half of the picture: far more than the text lines.
    assert!(
        painted * 5 > pixels.len(),
        "{painted} of {} pixels painted",
        pixels.len()
    );
    assert!(colours.len() > 50, "only {} colours", colours.len());
    // Low voxels blue, high ones red: both hues are present.
    let reddish = pixels.iter().filter(|p| p[0] > 150 && p[2] < 80).count();
    let bluish = pixels.iter().filter(|p| p[2] > 150 && p[0] < 80).count();
    assert!(
        reddish > 100 && bluish > 100,
        "red {reddish}, blue {bluish}"
    );
    // Another camera gives another picture.
    let (_, _, top) = render(&dir, "top.png", &["--azimuth", "-90", "--elevation", "90"]);
    assert_ne!(top, pixels);
}

#[test]
fn draws_a_trajectory_over_the_voxels() {
    let dir = scratch("trajectory");
    let tum = dir.join("line.tum");
    std::fs::write(&tum, "0 -3 -3 3 0 0 0 1\n1 3 3 3 0 0 0 1\n").unwrap();
    let (_, _, plain) = render(&dir, "plain.png", &[]);
    let (_, _, with) = render(&dir, "with.png", &["--trajectory", tum.to_str().unwrap()]);
    let black = |px: &[[u8; 3]]| px.iter().filter(|p| **p == [0, 0, 0]).count();
    assert!(
        black(&with) > black(&plain) + 50,
        "{} vs {}",
        black(&with),
        black(&plain)
    );
}

#[test]
fn refuses_bad_cameras_and_overwriting_the_input() {
    let dir = scratch("bad");
    let copy = dir.join("map.bt");
    std::fs::copy(data("sphere500.bt"), &copy).unwrap();
    let out = dir.join("v.png");
    for extra in [["--elevation", "91"], ["--azimuth", "nan"]] {
        let mut args = vec![
            "view",
            copy.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ];
        args.extend_from_slice(&extra);
        let run = octoslam(&args);
        assert!(!run.status.success(), "{extra:?} accepted");
    }
    let run = octoslam(&[
        "view",
        copy.to_str().unwrap(),
        "--out",
        copy.to_str().unwrap(),
    ]);
    assert!(!run.status.success());
    assert_eq!(
        std::fs::read(&copy).unwrap(),
        std::fs::read(data("sphere500.bt")).unwrap()
    );
}
