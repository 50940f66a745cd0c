// With the `libtorch` feature (of this crate, or of the `drape` package that includes this
// file as its build script): checks that libtorch is where the build looks for it, with the
// fix when it is not, and gives the linked binaries an rpath to it, so they run with no
// exported `LD_LIBRARY_PATH`. Without the feature this does nothing.

fn main() {
    println!("cargo:rerun-if-env-changed=LIBTORCH");
    if std::env::var_os("CARGO_FEATURE_LIBTORCH").is_none() {
        return;
    }
    // .cargo/config.toml sets LIBTORCH to the project's .venv/libtorch
    let dir = std::path::PathBuf::from(
        std::env::var("LIBTORCH").unwrap_or_else(|_| ".venv/libtorch".into()),
    );
    let lib = dir.join("lib");
    let so = lib.join("libtorch_cpu.so");
    println!("cargo:rerun-if-changed={}", so.display());
    if !so.exists() {
        panic!(
            "the `libtorch` feature links against libtorch, and {} is missing: run \
             `bash scripts/setup.sh --torch` (it installs the torch 2.9.0 wheel into .venv and \
             points .venv/libtorch at it), then build again",
            so.display()
        );
    }
    println!("cargo:rustc-link-arg=-Wl,-rpath,{}", lib.display());
}
