//! The train-surrogate command: trains on the synthetic source and writes a readable file;
//! the cylinder source, not yet wired, is a clear error.

use marine_diesel::surrogate::format::load;
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_train-surrogate");

#[test]
fn trains_and_writes_a_weights_file() {
    let out = std::env::temp_dir().join(format!("mdnn-cmd-{}.mdnn", std::process::id()));
    let r = Command::new(BIN)
        .args([
            "--source",
            "synthetic",
            "--skip-baseline",
            "--hidden",
            "4,6",
        ])
        .args(["--epochs", "5", "--samples", "36", "--seed", "3", "--out"])
        .arg(&out)
        .output()
        .unwrap();
    let text = String::from_utf8_lossy(&r.stdout);
    assert!(
        r.status.success(),
        "{text}{}",
        String::from_utf8_lossy(&r.stderr)
    );
    assert!(text.contains("NOT the cylinder model"));
    assert!(text.contains("held-out test loads") && text.contains("total time"));
    let net = load(&out).unwrap();
    assert!(net.n_hidden == 4 || net.n_hidden == 6);
    let _ = std::fs::remove_file(&out);
}

#[test]
fn cylinder_source_and_bad_flags_are_errors() {
    let r = Command::new(BIN)
        .args(["--source", "cylinder"])
        .output()
        .unwrap();
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("not wired"));
    let r = Command::new(BIN).args(["--bogus"]).output().unwrap();
    assert_eq!(r.status.code(), Some(2));
}
