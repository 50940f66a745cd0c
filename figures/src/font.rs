//! The one font of the figures: DejaVu Sans, embedded, registered with plotters as
//! `sans-serif` before the first drawing. plotters lays out every label with it (both
//! backends) and draws the PNG text with it; SVG text keeps the family name, and the browser
//! renders it with its own sans-serif face.

use std::sync::OnceLock;

use plotters::style::FontStyle;

/// The family name the charts ask for.
pub const FAMILY: &str = "sans-serif";

/// Registers the embedded font once per process.
pub fn ensure_registered() {
    static DONE: OnceLock<()> = OnceLock::new();
    DONE.get_or_init(|| {
        if plotters::style::register_font(FAMILY, FontStyle::Normal, dejavu::sans::regular())
            .is_err()
        {
            // The bytes are the DejaVu Sans file shipped in the dejavu crate, so this cannot
            // fail unless that crate is broken.
            panic!("the embedded DejaVu Sans font is not a valid font file");
        }
    });
}
