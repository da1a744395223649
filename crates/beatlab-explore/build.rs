//! Embeds every file of `src/assets/` in the binary: writes
//! `$OUT_DIR/assets.rs`, the table `ASSETS` of (file name, bytes), one
//! `include_bytes!` per file, sorted by name. The page's files can change
//! without touching the server (the route table, src/routes.rs, serves
//! `/assets/<name>` from this table).

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/assets");
    println!("cargo:rerun-if-changed={}", dir.display());
    let mut names: Vec<(String, std::path::PathBuf)> = std::fs::read_dir(&dir)
        .expect("src/assets/ is readable")
        .filter_map(Result::ok)
        .filter(|e| e.file_type().is_ok_and(|t| t.is_file()))
        .filter_map(|e| {
            let name = e.file_name().into_string().ok()?;
            // Hidden files (editor swap files, .gitkeep) are not served.
            (!name.starts_with('.')).then(|| (name, e.path()))
        })
        .collect();
    names.sort();
    let mut out = String::from("/// The embedded files of src/assets/, by name (build.rs).\n");
    out.push_str("pub static ASSETS: &[(&str, &[u8])] = &[\n");
    for (name, path) in &names {
        println!("cargo:rerun-if-changed={}", path.display());
        let _ = writeln!(
            out,
            "    ({name:?}, include_bytes!({:?})),",
            path.display().to_string()
        );
    }
    out.push_str("];\n");
    let target = Path::new(&std::env::var("OUT_DIR").expect("OUT_DIR")).join("assets.rs");
    std::fs::write(target, out).expect("OUT_DIR is writable");
}
