//! Packs target/fmu/MarineDiesel.fmu (issue 3).
fn main() {
    eprintln!("package-fmu: not yet written");
    std::process::exit(1);
}
