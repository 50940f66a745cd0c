//! Lets the installed extension find `libmujoco.so.3.17.0` in the `mujoco` wheel next to it
//! (`site-packages/mujoco/`) through a run path relative to the module itself, so no
//! `LD_LIBRARY_PATH` is needed. `drape/__init__.py` also imports `mujoco` before the extension,
//! which loads the same library by its soname; either alone is enough.
fn main() {
    println!("cargo:rustc-link-arg-cdylib=-Wl,-rpath,$ORIGIN/../mujoco");
}
