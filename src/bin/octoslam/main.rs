//! The `octoslam` command-line program.
fn main() {}
