//! Prints the steady-state table on the propeller law (issue 2).
fn main() {
    eprintln!("steady-table: not yet written");
    std::process::exit(1);
}
